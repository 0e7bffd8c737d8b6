#pragma once
// TNB_CL, navigation base to cluster, as the product of the four gimbal rotations with a
// DP matrix between outer roll and pitch (conventions.hpp). A variant enters the chain only
// through its own dp: tnb_cl(entry, δ, gimbals) composes entry's DP matrix, so no variant
// file knows about the chain and a new variant still is one file and one line.
#include <array>

#include "geometry/rotations.hpp"
#include "variants/variant.hpp"

namespace dpcheck::geometry {

/// The four gimbal angles, rad, outermost first. Any finite value is legal (angles wrap).
template <class T>
struct Gimbals {
  T outer_roll, pitch, inner_roll, azimuth;
};

/// The resolvers' sines and cosines of the four angles.
template <class T>
struct Resolvers {
  SinCos<T> outer_roll, pitch, inner_roll, azimuth;
};

template <class T>
Resolvers<T> resolvers(const Gimbals<T>& g) {
  return {sin_cos(g.outer_roll), sin_cos(g.pitch), sin_cos(g.inner_roll), sin_cos(g.azimuth)};
}

/// Gimbals from doubles (a case's angles) rounded into T.
template <class T>
Gimbals<T> gimbals_in(const std::array<double, 4>& a) {
  return {static_cast<T>(a[0]), static_cast<T>(a[1]), static_cast<T>(a[2]), static_cast<T>(a[3])};
}

/// The three inner gimbals, Rz(azimuth) · Rx(inner roll) · Ry(pitch): orthogonal.
template <class T>
Mat3<T> inner_gimbals(const Resolvers<T>& r) {
  return rot_z(r.azimuth) * (rot_x(r.inner_roll) * rot_y(r.pitch));
}

/// TNB_CL = Rz(az) · Rx(ir) · Ry(p) · dp · Rx(or), as the matrix product.
template <class T>
Mat3<T> tnb_cl(const Mat3<T>& dp, const Resolvers<T>& r) {
  const Mat3<T> skewed = dp * rot_x(r.outer_roll);
  return inner_gimbals(r) * skewed;
}

template <class T>
Mat3<T> tnb_cl(const Mat3<T>& dp, const Gimbals<T>& g) {
  return tnb_cl(dp, resolvers(g));
}

/// TNB_CL with variant e's own DP matrix for nonorthogonality δ.
template <class T>
Mat3<T> tnb_cl(const variants::Entry& e, const T& delta, const Gimbals<T>& g) {
  return tnb_cl(e.ops<T>().dp(delta), g);
}

/// End points as variant e's LOS test sees them through the whole chain: its endpoint
/// treatment (raw or unitized) applied with TNB_CL in place of the bare DP matrix.
template <class T>
Vec3<T> endpoint_through_chain(const variants::Entry& e, const Mat3<T>& chain, const Vec3<T>& v) {
  return e.ops<T>().endpoint(chain, v);
}

}  // namespace dpcheck::geometry
