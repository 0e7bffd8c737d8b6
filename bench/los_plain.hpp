#pragma once
// The reference for the LOS benchmarks: the variants' arithmetic written by hand on plain
// arrays, one operation for one operation, so a benchmark ratio measures what Eigen and the
// registry add and nothing else. Same operations in the same order make the results
// bit-identical, which main() checks before timing anything.
//
// Sums of three products are associated as Eigen 3.4 associates them with SSE2 (x86-64's
// baseline), which is a property of its reduction kernels, not of the maths:
//  - float: a 3-vector holds no whole 4-float packet, so Eigen's scalar reduction splits
//    3 terms as 1 + 2, giving a0 + (a1 + a2), in dot products and in each row of M*v;
//  - double dot: one 2-double packet then the tail, (a0 + a1) + a2;
//  - double M*v: rows 0-1 are one packet accumulated column by column, (a0 + a1) + a2,
//    row 2 is a scalar coefficient, a0 + (a1 + a2).
// A different Eigen or target changes this; the start-up check then aborts instead of
// reporting ratios of two different computations.
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

namespace dpcheck::bench::plain {

template <class T>
using Vec = std::array<T, 3>;
/// Row-major: m[i][j] is row i, column j.
template <class T>
using Mat = std::array<std::array<T, 3>, 3>;

/// Left-associated sum of three terms, (a + b) + c.
template <class T>
inline T sum_left(T a, T b, T c) {
  return (a + b) + c;
}
/// Right-associated sum of three terms, a + (b + c).
template <class T>
inline T sum_right(T a, T b, T c) {
  return a + (b + c);
}

template <class T>
inline T dot(const Vec<T>& a, const Vec<T>& b) {
  if constexpr (std::is_same_v<T, double>) {
    return sum_left(a[0] * b[0], a[1] * b[1], a[2] * b[2]);
  } else {
    return sum_right(a[0] * b[0], a[1] * b[1], a[2] * b[2]);
  }
}

template <class T>
inline Vec<T> mul(const Mat<T>& m, const Vec<T>& v) {
  Vec<T> r;
  for (int i = 0; i < 3; ++i) {
    const bool left = std::is_same_v<T, double> && i < 2;
    const T a = m[i][0] * v[0];
    const T b = m[i][1] * v[1];
    const T c = m[i][2] * v[2];
    r[i] = left ? sum_left(a, b, c) : sum_right(a, b, c);
  }
  return r;
}

template <class T>
inline Vec<T> cross(const Vec<T>& a, const Vec<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Rotated end points used as they are; cos ρ = U·V > TOL12 (approx_dp, exact_dp).
struct RawInner {
  template <class T>
  static T los(const Mat<T>& m, const Vec<T>& u, const Vec<T>& v) {
    return dot(mul(m, u), mul(m, v));
  }
  template <class T>
  static bool accepts(const Mat<T>& m, const Vec<T>& u, const Vec<T>& v, T tol12, T /*sin_tol*/) {
    return los(m, u, v) > tol12;
  }
};

/// Rotated end points unitized, then cos ρ = U·V > TOL12 (unitized_endpoints).
struct UnitizedInner {
  template <class T>
  static Vec<T> unit(const Vec<T>& r) {
    const T n = std::sqrt(dot(r, r));
    return {r[0] / n, r[1] / n, r[2] / n};
  }
  template <class T>
  static T los(const Mat<T>& m, const Vec<T>& u, const Vec<T>& v) {
    return dot(unit(mul(m, u)), unit(mul(m, v)));
  }
  template <class T>
  static bool accepts(const Mat<T>& m, const Vec<T>& u, const Vec<T>& v, T tol12, T /*sin_tol*/) {
    return los(m, u, v) > tol12;
  }
};

/// Rotated end points used as they are; sin ρ = |U×V| < sin_tol and U·V > 0 (cross_product).
struct RawCross {
  template <class T>
  static T los(const Mat<T>& m, const Vec<T>& u, const Vec<T>& v) {
    const Vec<T> c = cross(mul(m, u), mul(m, v));
    // The variant sums |U×V|² as scalars, left to right, in every type.
    return std::sqrt(sum_left(c[0] * c[0], c[1] * c[1], c[2] * c[2]));
  }
  template <class T>
  static bool accepts(const Mat<T>& m, const Vec<T>& u, const Vec<T>& v, T /*tol12*/, T sin_tol) {
    const Vec<T> ru = mul(m, u);
    const Vec<T> rv = mul(m, v);
    const Vec<T> c = cross(ru, rv);
    return std::sqrt(sum_left(c[0] * c[0], c[1] * c[1], c[2] * c[2])) < sin_tol &&
           dot(ru, rv) > T(0);
  }
};

}  // namespace dpcheck::bench::plain
