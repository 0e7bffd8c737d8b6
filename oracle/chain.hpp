#pragma once
// The oracle's own TNB_CL chain (issue 10), written apart from geometry/ and variants/: no
// Eigen, no shared code. The chain is built as what it does to a vector, gimbal by gimbal
// (a frame rotation about one coordinate axis, then the DP matrix, then the next gimbal), so
// its matrix is the images of the basis vectors, not a product of stored matrices. The
// conventions are the ones geometry/conventions.hpp states (NB outer roll axis along x;
// outer roll about x, pitch about y, inner roll about x, azimuth about z; passive rotations;
// the DP matrix between outer roll and pitch); the two are checked against each other.
#include <array>

#include "oracle/backends.hpp"
#include "oracle/real_vec.hpp"

namespace dpcheck::oracle {

enum class DpForm { exact, small_angle };

/// Inputs of the chain in real type R.
template <class R>
struct ChainAngles {
  R delta, outer_roll, pitch, inner_roll, azimuth;
  DpForm form = DpForm::exact;
};

/// A frame rotation by a about coordinate axis k (0 = x, 1 = y, 2 = z): the components of
/// v in the frame turned by a about that axis.
template <class R>
RVec3<R> frame_turn(const RVec3<R>& v, int k, const R& a) {
  using std::cos;
  using std::sin;
  const R c = cos(a), s = sin(a);
  std::array<R, 3> x{v.x, v.y, v.z};
  const int i = (k + 1) % 3, j = (k + 2) % 3;  // the cyclic pair following axis k
  const R xi = x[i], xj = x[j];
  x[i] = c * xi + s * xj;
  x[j] = c * xj - s * xi;
  return {x[0], x[1], x[2]};
}

/// The DP matrix applied to v: [[c, -s, 0], [s, c, 0], [0, 0, 1]] with c = cos δ, s = sin δ
/// (exact) or c = 1, s = δ (small angle).
template <class R>
RVec3<R> apply_dp(const RVec3<R>& v, const R& delta, DpForm form) {
  using std::cos;
  using std::sin;
  const R c = form == DpForm::exact ? R(cos(delta)) : R(1);
  const R s = form == DpForm::exact ? R(sin(delta)) : delta;
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

/// v after the outer roll alone: the frame the DP matrix acts in.
template <class R>
RVec3<R> after_outer_roll(const ChainAngles<R>& g, const RVec3<R>& v) {
  return frame_turn(v, 0, g.outer_roll);
}

/// v_CL = TNB_CL v_NB, gimbal by gimbal.
template <class R>
RVec3<R> to_cluster(const ChainAngles<R>& g, const RVec3<R>& v) {
  RVec3<R> w = apply_dp(after_outer_roll(g, v), g.delta, g.form);
  w = frame_turn(w, 1, g.pitch);
  w = frame_turn(w, 0, g.inner_roll);
  return frame_turn(w, 2, g.azimuth);
}

/// Element (i, j) of TNB_CL: component i of the image of basis vector j.
template <class R>
R chain_element(const ChainAngles<R>& g, int i, int j) {
  const RVec3<R> e{R(j == 0 ? 1 : 0), R(j == 1 ? 1 : 0), R(j == 2 ? 1 : 0)};
  const RVec3<R> c = to_cluster(g, e);
  return i == 0 ? c.x : (i == 1 ? c.y : c.z);
}

/// approx_dp's accept limit through the chain, as an angle, for the pair symmetric about a
/// boresight b whose Δ-frame image w = Rx(outer roll) b has g = w1² + w2² (and moving
/// perpendicular to Δ's axis's partner, along NB x, which the outer roll keeps): with
/// U, V = b cos(ρ/2) ∓ x sin(ρ/2), the small-angle matrix gives
///   P = cos ρ + δ²(g cos²(ρ/2) − sin²(ρ/2)) = x(1 + δ²(g + 1)/2) + δ²(g − 1)/2, x = cos ρ,
/// so the largest accepted angle is acos((TOL12 − δ²(g − 1)/2)/(1 + δ²(g + 1)/2)). At
/// g = 1 this is eq. (5)'s acos(TOL12/(1 + δ²)): the memo's worst case; at g = 0 it is
/// acos((TOL12 + δ²/2)/(1 + δ²/2)), slightly below λ_ideal's angle.
template <class R>
R symmetric_pair_limit_rad(const R& tol12, const R& delta, const R& g) {
  using std::atan2;
  using std::sqrt;
  const R d2 = delta * delta;
  const R num = tol12 - d2 * (g - 1) / 2;
  const R den = 1 + d2 * (g + 1) / 2;
  // acos(num/den) without cancellation near 1: atan2(sqrt(den² − num²), num).
  return atan2(sqrt((den - num) * (den + num)), num);
}

/// A certified enclosure of one chain element: every real in [lo, hi] is possible, the
/// exact value is inside (Arb ball arithmetic on the exact double inputs).
struct ChainEnclosure {
  CompareReal lo, hi;
};

/// The nine elements of TNB_CL for exact double inputs, each enclosed by an Arb ball at
/// `bits` working precision: rows i, columns j.
std::array<std::array<ChainEnclosure, 3>, 3> certified_tnb_cl(double delta, double outer_roll,
                                                              double pitch, double inner_roll,
                                                              double azimuth, DpForm form,
                                                              long bits = 320);

}  // namespace dpcheck::oracle
