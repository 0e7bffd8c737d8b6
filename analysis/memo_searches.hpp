#pragma once
// The searches that reproduce the memo's constructions on one variant: the largest
// alignment error over elevations (Figure 1) and the largest true angle a computed cosine
// reads as zero (eq. (3), Figure 2). Measurements from a variant and a δ to numbers; the
// figures that draw them are assembled in verify/figures.cpp.
#include <string>

#include "analysis/pair_sampler.hpp"
#include "variants/types.hpp"
#include "variants/variant.hpp"

namespace dpcheck::analysis {

/// The direction error of variant e's alignment vector (memo 2.1) for measured vector v:
/// the angle between e's unitized alignment() of v, computed in mp50, and the oracle's exact
/// DP rotation of the same v at 80 digits, δ taken exactly from its decimal text.
TruthReal alignment_error(const variants::Entry& e, const std::string& delta_decimal,
                          const variants::Vec3<Mp>& v);

/// The largest alignment_error over elevations φ ∈ [0, π/2] of v = (cos φ, 0, sin φ), found
/// by golden-section search on the variant's own error (both DP forms commute with turns
/// about z, so azimuth does not matter). Bracket narrowed below 2^-80 rad.
struct ElevationMax {
  Mp elevation_rad;
  TruthReal error_rad;
};
ElevationMax max_alignment_error(const variants::Entry& e, const std::string& delta_decimal);

/// End-point geometry for the LOS-rate error at a true angle ρ̄ (rad).
enum class LosGeometry {
  memo_plane,  ///< the memo's worst case U3 = V3 = 0: U = (1, 0, 0), V = (cos ρ̄, sin ρ̄, 0)
  /// U and V mirror images across the x-y plane: U = (cos ρ̄/2, 0, sin ρ̄/2), V = (cos ρ̄/2,
  /// 0, −sin ρ̄/2). Then U1V1 + U2V2 exceeds U·V, and the cosine is stretched more than at
  /// U3 = V3 = 0: the true worst case (not in the memo).
  straddle,
};

/// The largest true angle ρ̄ for which variant e's computed cosine, in mp50, is >= 1 (its
/// inferred angle is then 0): the memo's construction of eq. (3), run on the variant.
/// Bisection on [0, π/2] down to Mp's resolution; 0 when δ = 0 or when even ρ̄ = 0 reads
/// below 1. e must be an inner-product variant (else std::invalid_argument).
Mp largest_angle_read_as_zero(const variants::Entry& e, const std::string& delta_decimal,
                              LosGeometry g);
/// The same with e run in the AP-101's short format (hfp32), the end points truncated into
/// it from mp50; 0 when truncation keeps even parallel end points below 1.
Mp largest_angle_read_as_zero_hfp32(const variants::Entry& e, const std::string& delta_decimal,
                                    LosGeometry g);

}  // namespace dpcheck::analysis
