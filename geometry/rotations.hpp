#pragma once
// Elementary gimbal rotations as frame (passive) direction-cosine matrices, built from the
// sines and cosines the resolvers supply (conventions.hpp).
#include <cmath>

#include "variants/types.hpp"

namespace dpcheck::geometry {

using variants::Mat3;
using variants::Vec3;

/// Sine and cosine of one resolver angle, in the scalar the flight code computes in.
template <class T>
struct SinCos {
  T s, c;
};

template <class T>
SinCos<T> sin_cos(const T& angle) {
  using std::cos;
  using std::sin;
  return {T(sin(angle)), T(cos(angle))};
}

template <class T>
Mat3<T> rot_x(const SinCos<T>& a) {
  Mat3<T> m;
  m << T(1), T(0), T(0), T(0), a.c, a.s, T(0), -a.s, a.c;
  return m;
}

template <class T>
Mat3<T> rot_y(const SinCos<T>& a) {
  Mat3<T> m;
  m << a.c, T(0), -a.s, T(0), T(1), T(0), a.s, T(0), a.c;
  return m;
}

template <class T>
Mat3<T> rot_z(const SinCos<T>& a) {
  Mat3<T> m;
  m << a.c, a.s, T(0), -a.s, a.c, T(0), T(0), T(0), T(1);
  return m;
}

}  // namespace dpcheck::geometry
