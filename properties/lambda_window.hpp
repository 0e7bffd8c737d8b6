#pragma once
// Where a variant's accept/reject boundary may lie when its decision runs in scalar T:
// the exact-arithmetic boundary (from the oracle) widened by a bound on the rounding of
// the decision. First-order error analysis with u = unit roundoff of T (2^-p, p = mantissa
// bits): a value in [1/2, 1) rounds with absolute error <= u/2, one in [1, 2) with <= u,
// any value with relative error <= u. The roundings are counted in the variants' code
// (variants/building_blocks.hpp) for the geometry of properties/sensitivity.hpp:
// U = Δ·(1,0,0), V = Δ·(c, s, 0) with c = fl(cos θ), s = fl(sin θ), |δ| = 0.002 and
// θ ≈ 2.3 mrad (exact, unitized, cross) or 3.6 mrad (approx). "tiny" below means a term
// carrying a factor δ, θ or their products (<= 0.02 u); all tiny terms of one budget
// together are covered by its 0.05 u allowance.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "flight/hfp.hpp"
#include "oracle/oracle.hpp"
#include "properties/scalar_units.hpp"
#include "variants/types.hpp"
#include "variants/variant.hpp"

namespace dpcheck::properties {

using variants::Mp;

/// Per-operation error unit of T. For Mp the variants' cos, sin and sqrt come from Boost,
/// which documents no error bound for cpp_bin_float: allow them 1024 ulp. This only
/// matters below 1e-42 relative, far under the TOL12 text term that dominates for Mp.
template <class T>
Mp op_unit() {
  if constexpr (variants::is_hfp_v<T>) {
    return op_error_bound<T>();
  } else {
    const Mp u = Mp(std::numeric_limits<T>::epsilon()) / 2;
    return std::is_same_v<T, Mp> ? u * 1024 : u;
  }
}

/// k such that |fl(U·V) − fl(TOL12) − (U·V − TOL12)| <= k·u for an inner-product variant:
/// the computed margin of the decision against the exact margin of the exact geometry.
inline double cosine_budget(variants::Design design) {
  // design is Entry::design(): mutants are judged by the budget of the code they copy.
  if (design == variants::Design::approx_dp) {
    // U = (1, δ, 0) exactly (products with 1 and 0). V1 = fl(c − fl(δs)), V2 tiny-weighted.
    //   c = fl(cos θ) < 1 ............................................. 0.5
    //   V1 subtraction, result < 1 ..................................... 0.5
    //   δ·s product, δ·V2 product, V2 = fl(fl(δc) + s) (all times δ) ... tiny
    //   dot fl(V1 + fl(δ·V2)), result < 1 .............................. 0.5
    //   TOL12 rounded into T, < 1 ...................................... 0.5
    //   δ rounded into T: moves (1+δ²) by 2δ²u ......................... tiny
    return 2.0 + 0.05;
  }
  if (design == variants::Design::exact_dp) {
    // Δ = [[C, −S], [S, C]] with C = cos δ, S = sin δ from T's libm (glibc documents
    // <= 1 ulp for cos and sin in float, double and long double on x86-64). U = (C, S, 0)
    // exactly; exact U·V for the rounded entries is (C² + S²)·c.
    //   c = fl(cos θ) ................................................... 0.5
    //   C² + S² − 1 <= 2·(1 ulp of C < 1) + tiny ......................... 2
    //   V1 = fl(fl(C·c) − fl(S·s)): product 0.5, subtraction 0.5 ......... 1
    //   dot fl(fl(C·V1) + fl(S·V2)): product 0.5, sum 0.5 ................ 1
    //   S·s, S·V2 and V2's errors (times δ or θ) ......................... tiny
    //   TOL12 rounded into T ............................................ 0.5
    return 5.0 + 0.05;
  }
  if (design == variants::Design::unitized_endpoints) {
    // Unitizing makes the input lengths irrelevant; errors of V1 and V2 before unitizing
    // only turn V by <= (error)·θ, which moves the dot by a tiny amount. What counts is
    // how far |Û| and |V̂| are from 1, and the final dot.
    //   Û: r·r = fl(1 + fl(δ²)) in [1, 2): u, halved by sqrt ............ 0.5
    //       sqrt rounding (result in [1, 2)) ............................. 1
    //       1/n rounding (< 1) ........................................... 0.5
    //   V̂: r·r = fl(fl(V1²) + fl(V2²)): V1² < 1 0.5, sum in [1, 2) 1,
    //       relative 1.5 halved by sqrt .................................. 0.75
    //       sqrt rounding ................................................ 1
    //       V1/n rounding (< 1) .......................................... 0.5
    //   dot: Û1·V̂1 0.5, sum 0.5 (Û2·V̂2 tiny) ............................ 1
    //   TOL12 rounded into T ............................................ 0.5
    return 5.75 + 0.05;
  }
  return -1;  // not an inner-product variant of the memo: no budget derived
}

/// k such that fl(|U×V|) and fl(sin_tol) are within relative k·u of the exact values, for
/// cross_product (small-angle Δ, raw end points). U = (1, δ, 0), V = (V1, V2, 0) with
/// V1 = fl(c − fl(δs)), V2 = fl(fl(δc) + s); U×V = (0, 0, z), z = fl(V2 − fl(δ·V1)),
/// which equals (1 + δ²)·s exactly before rounding. Relative to z ≈ s:
///   s = fl(sin θ) ................................................... 1
///   δ·c product: u·|δ| .............................................. |δ|/s
///   V2 sum: u·|V2| <= u·(|δ| + s) ................................... 1 + |δ|/s
///   V1's error (c 0.5, subtraction 0.5) times δ ..................... |δ|/s
///   δ·V1 product: u·|δ| ............................................. |δ|/s
///   z subtraction ................................................... 1
///   |z| = sqrt(fl(z²)): square 1 halved by sqrt, sqrt rounding 1 .... 1.5
///   sin_tol rounded into T .......................................... 1
///   δ rounded into T: cancels in z to order δ² ...................... tiny
inline double sine_budget(double abs_delta_over_sin) {
  return 5.5 + 4.0 * abs_delta_over_sin + 0.05;
}

/// The same counts for the hexadecimal formats (flight/hfp.hpp), in units of U = 16^-D, the
/// largest truncation error of a value in [1/16, 1) (values in [1, 16) lose up to 16 U).
/// Products and sums of the dot are exact and long before one truncation (VV6S3); the
/// matrix product truncates each product and adds short with a guard digit (MV6S3), whose
/// shifted operand loses < U/16 more for a result below 1. Constants and the inputs
/// cos θ, sin θ enter truncated (< U below 1).
inline double hfp_cosine_budget(variants::Design design) {
  if (design == variants::Design::approx_dp) {
    // U = (1, δ, 0) exactly. V1 = c − fl(δs): c truncated 1, the guard-digit subtraction
    // 1 + 1/16; the dot's one truncation (result TOL12 < 1) 1; TOL12 1; δ-weighted tiny.
    return 4.0625 + 0.05;
  }
  if (design == variants::Design::exact_dp) {
    // C, S truncated: C² + S² − 1 moves the dot by 2 (C < 1 errs < U; S's error is
    // δ-weighted); c 1; V1 = fl(fl(C·c) − fl(S·s)): product 1, subtraction 1 + 1/16; the
    // dot's truncation 1; TOL12 1.
    return 7.0625 + 0.05;
  }
  if (design == variants::Design::unitized_endpoints) {
    // Lengths near 1 + δ²/2 sit just above 1, where the spacing is 16 U: for each end point
    // r·r stored short 16 (halved by sqrt: 8), the root (in [1, 16)) 16, the division
    // (result < 1) 1: 25 each; the dot's truncation 1; TOL12 1.
    return 52.0 + 0.05;
  }
  return -1;
}

/// What hfp_cosine_budget(Design::unitized_endpoints) adds in hfp64 when UNIT is VV10D3 with DSQRT
/// as coded (flight/halsrt.hpp), in units U = 16^-14: the budget above counts a root in
/// [1, 16) as 16 U and one division as 1; DSQRT errs by < 2^-30 relative (RT-DSQRT) of a
/// root below 1.01, i.e. < 1.01·2^26 U, and VV10D3's reciprocal and product count 2. For
/// each end point (1.01·2^26 − 16) + 1. Zero in hfp32 and for the idealized forms.
template <class T>
double hfp_unitized_root_excess() {
  if constexpr (std::is_same_v<T, variants::hfp64>) {
    double k = 0;
    if (flight::policy().sqrt == flight::SqrtModel::as_coded)
      k += 2 * (1.01 * flight::kDsqrtRelativeError * std::ldexp(1.0, 56) - 16);
    if (flight::policy().unit == flight::UnitModel::as_coded) k += 2;
    return k;
  }
  return 0;
}

/// What hfp_sine_budget adds in hfp64 with DSQRT as coded, in its unit (16/15)·16^-13: the
/// root counted there as 1 errs by < 2^-30 relative (RT-DSQRT).
template <class T>
double hfp_sine_root_excess() {
  if constexpr (std::is_same_v<T, variants::hfp64>) {
    if (flight::policy().sqrt == flight::SqrtModel::as_coded)
      return flight::kDsqrtRelativeError / std::ldexp(16.0 / 15.0, -52) - 1;
  }
  return 0;
}

/// Relative k (units of (16/15)·16^(1-D), the per-operation bound of scalar_units.hpp)
/// for cross_product in the hexadecimal formats; the operations are those of sine_budget
/// (the cross product's components are short products and short adds, |z|² likewise).
///   s = fl(sin θ) 1; δ·c 1·|δ|/s; V2 sum 1 + |δ|/s; V1's error (c and the subtraction,
///   each < one unit) times δ: 2·|δ|/s; δ·V1 1·|δ|/s; z subtraction 1; square 1 halved by
///   the root 0.5, the root 1; sin_tol 1.
inline double hfp_sine_budget(double abs_delta_over_sin) {
  return 5.5 + 5.0 * abs_delta_over_sin + 0.05;
}

/// Every angle below lo is accepted and every angle above hi rejected (rad).
struct Window {
  Mp centre;  ///< the exact-arithmetic boundary of the variant
  Mp lo;
  Mp hi;
  Mp rel_halfwidth() const { return std::max(centre - lo, hi - centre) / centre; }
  bool contains(const Mp& theta) const { return lo <= theta && theta <= hi; }
};

/// Inner-product test accepting when stretch·cos θ > TOL12 (stretch = 1 + δ² for raw
/// small-angle end points, 1 otherwise), so the boundary is θ0 = acos(TOL12/stretch).
/// theta0 is known to relative rel_theta0; e bounds |computed − exact margin| (absolute).
inline Window cosine_window(const Mp& theta0, const Mp& rel_theta0, const Mp& stretch,
                            const Mp& e) {
  // Certainly accepted when stretch·cos θ > TOL12 + e, i.e. cos θ > cos θ0 + e/stretch.
  const Mp c_lo = cos(theta0 * (1 - rel_theta0)) + e / stretch;
  const Mp c_hi = cos(theta0 * (1 + rel_theta0)) - e / stretch;
  return Window{theta0, c_lo >= 1 ? Mp(0) : Mp(acos(c_lo)), acos(c_hi)};
}

/// Cross-product test accepting when (1 + δ²)·sin θ < sin_tol = sin ρ, so the boundary is
/// asin(sin ρ/(1 + δ²)); ρ = acos TOL12 known to relative rel_rho; e_rel bounds the
/// relative error of the computed comparison.
inline Window sine_window(const Mp& rho, const Mp& rel_rho, const Mp& stretch, const Mp& e_rel) {
  const Mp centre = asin(sin(rho) / stretch);
  return Window{centre, asin(sin(rho * (1 - rel_rho)) / stretch * (1 - e_rel)),
                asin(sin(rho * (1 + rel_rho)) / stretch * (1 + e_rel))};
}

/// Half a unit in the last place of a decimal in scientific notation ("d.ddde±xx"): the
/// largest error of a correctly rounded decimal with that many digits.
Mp half_unit_last_place(const std::string& sci);

/// Relative uncertainty of a certified oracle decimal: one unit in its last certified digit.
Mp oracle_rel(const oracle::Certified& c);

/// The derived window for the λ boundary of a variant of the memo's design `design` in
/// scalar T at delta (decimal), for the oracle answer a at that δ and TOL12, over interval_s
/// seconds. Valid for |δ| ≤ 0.01 (the budgets above treat δ-weighted terms as tiny). Returns
/// nullopt for Design::generic, which has no derived budget.
template <class T>
std::optional<Window> window_for(variants::Design design, const std::string& delta_decimal,
                                 const oracle::MemoAnswer& a, const std::string& interval_s);

}  // namespace dpcheck::properties
