#pragma once
// The flight geometry's conventions, stated once (assumptions: the memo gives none, and the
// public Shuttle references name the gimbal order but no sign convention). Every function of
// geometry/ and the oracle's independent chain (oracle/chain.hpp) follow them, and the report
// lists them under Assumptions (kConventions below is that text).
//
// Frames. NB, the navigation base: x, y, z right-handed, the outer roll gimbal's axis along
//   x. CL, the cluster (the IMU platform, attached to the azimuth gimbal).
// Gimbals, outermost to innermost: outer roll (about x), pitch (about y), inner roll (about
//   x), azimuth (about z). All four at zero: CL = NB.
// Rotations are frame transformations (passive): a gimbal angle a about axis k gives the
//   direction-cosine matrix whose rows are the rotated frame's axes in the old one, e.g.
//   Rx(a) = [[1, 0, 0], [0, cos a, sin a], [0, -sin a, cos a]].
// Nonorthogonality: the memo's DP matrix Δ sits between the outer roll and the pitch
//   gimbal, as [[CDP, -SDP, 0], [SDP, CDP, 0], [0, 0, 1]] (exact) or [[1, -δ, 0], [δ, 1, 0],
//   [0, 0, 1]] (small angle): the pitch axis is skewed from the outer roll axis by δ about z.
// TNB_CL = Rz(azimuth) · Rx(inner roll) · Ry(pitch) · Δ · Rx(outer roll);  v_CL = TNB_CL v_NB.
// Only the outer roll acts before Δ, so the stretch of the small-angle form depends on the
//   attitude through the outer roll alone: |Δ w|² = |w|² + δ²(w1² + w2²), w = Rx(outer) v.
// Trackers (geometry/trackers.hpp): boresights exactly along NB −Y and −Z; a 10° × 10°
//   square field (tangent-plane coordinates, ±5° each way).
#include <string_view>

namespace dpcheck::geometry {

inline constexpr std::string_view kConventions =
    "Flight geometry (assumptions; the memo and the public references give no sign "
    "convention): navigation base NB with the outer roll axis along x; gimbals from "
    "outermost to innermost outer roll (about x), pitch (about y), inner roll (about x), "
    "azimuth (about z); each a frame (passive) rotation, Rx(a) = [[1,0,0],[0,cos a,sin a],"
    "[0,-sin a,cos a]]; the DP matrix between outer roll and pitch, TNB_CL = Rz(azimuth) "
    "Rx(inner roll) Ry(pitch) DP Rx(outer roll), v_CL = TNB_CL v_NB; all angles zero: CL = NB.";

inline constexpr std::string_view kTrackerAssumption =
    "Star trackers (assumptions): boresights exactly along the navigation base's -Y and -Z "
    "axes; a 10 deg x 10 deg square field of view, positions in tangent-plane coordinates "
    "(h, v) within +-5 deg; -Y tracker: h along +X, v along +Z; -Z tracker: h along +X, v along "
    "-Y (both right-handed with the boresight).";

}  // namespace dpcheck::geometry
