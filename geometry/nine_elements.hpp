#pragma once
// TNB_CL's nine elements in closed form, as the flight module computes them: from SDP and
// CDP (the DP angle's sine and cosine, supplied by ground calibration) and the resolver
// angles' sines and cosines, without forming the four rotation matrices. Derived
// symbolically from the product in chain.hpp (expanded, collected in CDP and SDP), once with
// the exact DP matrix and once with the small-angle one (CDP = 1, SDP = δ), which the memo's
// section 3.0 asks to be "rederived to include the gimbal nonorthogonality sines and
// cosines". tests/geometry checks both against the oracle's own chain (oracle/chain.hpp).
#include "geometry/chain.hpp"

namespace dpcheck::geometry {

/// The nine elements with the exact DP matrix [[CDP, -SDP, 0], [SDP, CDP, 0], [0, 0, 1]].
template <class T>
Mat3<T> nine_elements_exact(const T& sdp, const T& cdp, const Resolvers<T>& r) {
  const T so = r.outer_roll.s, co = r.outer_roll.c, sp = r.pitch.s, cp = r.pitch.c;
  const T si = r.inner_roll.s, ci = r.inner_roll.c, sa = r.azimuth.s, ca = r.azimuth.c;
  const T& S = sdp;
  const T& C = cdp;
  Mat3<T> m;
  m(0, 0) = C * (ca * cp + sa * si * sp) + S * ci * sa;
  m(0, 1) =
      C * ci * co * sa - S * (ca * co * cp + co * sa * si * sp) + ca * so * sp - cp * sa * si * so;
  m(0, 2) =
      C * ci * sa * so - S * (ca * cp * so + sa * si * so * sp) - ca * co * sp + co * cp * sa * si;
  m(1, 0) = C * (ca * si * sp - cp * sa) + S * ca * ci;
  m(1, 1) =
      C * ca * ci * co + S * (co * cp * sa - ca * co * si * sp) - ca * cp * si * so - sa * so * sp;
  m(1, 2) =
      C * ca * ci * so + S * (cp * sa * so - ca * si * so * sp) + ca * co * cp * si + co * sa * sp;
  m(2, 0) = C * ci * sp - S * si;
  m(2, 1) = -C * co * si - S * ci * co * sp - ci * cp * so;
  m(2, 2) = -C * si * so - S * ci * so * sp + ci * co * cp;
  return m;
}

/// The nine elements with the small-angle DP matrix [[1, -δ, 0], [δ, 1, 0], [0, 0, 1]]:
/// the flight software as built (STS-1).
template <class T>
Mat3<T> nine_elements_small_angle(const T& delta, const Resolvers<T>& r) {
  const T so = r.outer_roll.s, co = r.outer_roll.c, sp = r.pitch.s, cp = r.pitch.c;
  const T si = r.inner_roll.s, ci = r.inner_roll.c, sa = r.azimuth.s, ca = r.azimuth.c;
  const T& d = delta;
  Mat3<T> m;
  m(0, 0) = d * ci * sa + ca * cp + sa * si * sp;
  m(0, 1) =
      ca * so * sp + ci * co * sa - cp * sa * si * so - d * (ca * co * cp + co * sa * si * sp);
  m(0, 2) =
      ci * sa * so + co * cp * sa * si - ca * co * sp - d * (ca * cp * so + sa * si * so * sp);
  m(1, 0) = d * ca * ci + ca * si * sp - cp * sa;
  m(1, 1) =
      ca * ci * co - ca * cp * si * so - sa * so * sp + d * (co * cp * sa - ca * co * si * sp);
  m(1, 2) =
      ca * ci * so + ca * co * cp * si + co * sa * sp + d * (cp * sa * so - ca * si * so * sp);
  m(2, 0) = ci * sp - d * si;
  m(2, 1) = -co * si - ci * cp * so - d * ci * co * sp;
  m(2, 2) = ci * co * cp - si * so - d * ci * so * sp;
  return m;
}

/// Closed form for variant entry's DP form, read off its own DP matrix: SDP = dp(1, 0),
/// CDP = dp(0, 0). Only meaningful for a DP matrix of the memo's shape.
template <class T>
Mat3<T> nine_elements_from_dp(const Mat3<T>& dp, const Resolvers<T>& r) {
  return nine_elements_exact(dp(1, 0), dp(0, 0), r);
}

}  // namespace dpcheck::geometry
