#pragma once
// The AP-101's long arithmetic (hfp64, HAL/S DOUBLE) in the LOS test, decided in binary64 lanes
// with proven enclosures, for the variants' batched decision (Ops::decide,
// variants/building_blocks.hpp).
//
// The long format's 14 digits do not fit binary64, so the lanes do not form its words. They
// form each value the scalar routine would form, H, as a binary64 value F with a radius R such
// that |H - F| <= R, lane by lane: eight lanes a register with AVX-512F and DQ, four with AVX2
// and FMA, chosen at run time (one kernel, flight/hfp_long_lanes_kernel.inc, compiled for each).
// Each operation's rule for R is derived once, beside it, from the format's own error bounds: a
// guard-digit or wide add errs by under (2^-52 + 2^-56)(|a| + |b|), a long multiply or divide
// by under 2^-52 of its result, DSQRT as coded by under kDsqrtRelativeError of the root
// (flight/hfp.hpp), the exact root truncated by 2^-52; binary64 rounds by 2^-53. A decision
// (H > t, H < t) is settled when F and R put H on one side of t; the events are settled when no
// sum can vanish except one whose operands are both true zeros (the significance event the
// scalar routine counts there, counted here too), no value leaves 2^-120 .. 2^120 (so no
// product or sum under- or overflows), and DSQRT's residual x - X2 X2 cannot be zero (its
// argument's enclosure holds no square of a short value). An element where any of this fails
// is open: the caller decides it by the scalar routine, which is the reference, with its
// events and its program interrupt. So the decisions and the events are the scalar loop's,
// element for element (tests/flight/test_hfp_long_lanes.cpp holds them to it, and holds each
// enclosure to contain the scalar value).
//
// Inputs the lanes take: words that are true zeros or normalized with a characteristic in
// X'30'..X'50' (magnitudes 16^-17 .. 16^16); any other word leaves its element open. Without
// AVX2 and FMA, or under a policy the lanes do not model (UnitModel::vv6_dot), every element is
// open. Open by their nature, and so decided by the scalar routines (correct, and slow): a
// threshold within the radius of the value (about 2^-47 of it, 2^-29 with unitized end points);
// unitized end points whose squares may sum to a square of a short value (an exactly unit
// vector under an orthogonal matrix); and, under DSQRT as coded, nearly every pair of unitized
// end points under the cross-product test (their 2^-30 leaves the cross product's sum of
// squares too wide to exclude a zero residual).
#include <cstdint>
#include <span>

#include "flight/hfp.hpp"
#include "flight/hfp_eigen.hpp"
#include "flight/hfp_lanes.hpp"

namespace dpcheck::flight::lanes {

using Vec3d = Eigen::Matrix<hfp64, 3, 1>;
using Mat3d = Eigen::Matrix<hfp64, 3, 3>;

/// The widest long lanes this processor runs under `path`: 8 (AVX-512F and DQ), 4 (AVX2 with
/// FMA), or 0 (none: every element open). Path::avx2 caps it at 4.
int long_lanes_width(Path path = Path::automatic);

/// Long 3-vectors enclosed in binary64, held as columns: element i's components as the scalar
/// routine forms them lie within (rx, ry, rz)[i] of (x, y, z)[i]. events[i] counts the
/// significance events certain in forming them (stages add to it); open[i] != 0 marks an
/// element the enclosure cannot vouch for (stages set it, never clear it). The caller clears
/// events and open before the first stage.
struct Enclosures {
  double *x, *y, *z, *rx, *ry, *rz;
  std::uint8_t* events;
  std::uint8_t* open;
};

/// out[i] encloses m * in[i] (MV6S3 in the long format, row r = (m_r0 v0 + m_r1 v1) + m_r2 v2,
/// flight/hfp_eigen.hpp) for i < n = in.size(), m being m[0] for every element when m holds one
/// matrix, else m[i].
void enclose_matvec(std::span<const Mat3d> m, std::span<const Vec3d> in, Enclosures out,
                    Path path = Path::automatic);

/// v[i] for i < n becomes an enclosure of hal_unit(v[i]) (VV10D3 as coded: the squares summed
/// long in the order z, y, x from a true zero, the thread's square root, the long reciprocal,
/// each component times it). Elements are open under UnitModel::vv6_dot.
void enclose_unit(Enclosures v, std::size_t n, Path path = Path::automatic);

/// out[i] = 1 if u[i].dot(v[i]) > t else 0 (VV6D3, x, y, z left to right, long products and
/// adds), for each element that u, v and the dot product leave settled; an unsettled element is
/// marked in open[i] (out[i] is then 0). The dot product's certain events are added to
/// events[i].
void decide_dot(const Enclosures& u, const Enclosures& v, hfp64 t, std::span<std::uint8_t> out,
                std::uint8_t* events, std::uint8_t* open, Path path = Path::automatic);

/// out[i] = 1 if hal_abval(hal_cross(u[i], v[i])) < sin_tol && u[i].dot(v[i]) > 0 else 0
/// (VX6D3, VV9D3 with the thread's square root, VV6D3), the dot product's events counted only
/// where the sine passed, as && evaluates it; unsettled elements marked in open[i] as above.
void decide_cross(const Enclosures& u, const Enclosures& v, hfp64 sin_tol,
                  std::span<std::uint8_t> out, std::uint8_t* events, std::uint8_t* open,
                  Path path = Path::automatic);

}  // namespace dpcheck::flight::lanes
