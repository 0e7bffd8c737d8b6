#pragma once
// Rounding budgets of the variants' arithmetic, counted from variants/building_blocks.hpp.
// Each budget bounds how far a value computed in scalar T can be from the same formula in
// exact arithmetic on the same (already rounded) inputs. Notation:
//   u   unit roundoff of T, ε_T/2 (float 6.0e-8, double 1.1e-16, long double 5.4e-20,
//       Mp = cpp_bin_float<50> ~5e-51): each + − × ÷ is exact times (1 + θ), |θ| ≤ u
//       (round to nearest; no FMA contraction: ISO mode, -ffp-contract=off, x86-64 SSE/x87).
//       For the hexadecimal formats u is the truncation bound (16/15)·16^(1-D) (hfp32
//       1.0e-6, hfp64 2.4e-16; properties/scalar_units.hpp), one-sided, and their sin, cos,
//       asin and acos are the exact value truncated, so lib = u for them. The long sqrt is
//       the HAL/S run-time DSQRT as coded (flight/halsrt.hpp), 34 fraction bits: sq = 2^-30
//       (flight::kDsqrtRelativeError, RT-DSQRT), or u under SqrtModel::exact_truncated.
//       The short sqrt is the HAL/S run-time SQRT as coded (flight/halsrt.hpp), whose result
//       is the exact root truncated or its successor (tests/flight/test_halsrt.cpp, over
//       every argument): within one unit of the last digit either way, so sq = u holds.
//   lib relative error of T's sin, cos, asin, acos. glibc does not round these correctly
//       and documents its known maxima per function and format in its manual; assumption:
//       at most 4 ulp = 8u. For Mp, Boost documents no bound: assumption 1024 ulp (as in
//       tests/memo/lambda_window.hpp).
//   sq  relative error of sqrt: u for IEEE types (correctly rounded), 1024 ulp for Mp,
//       u for hfp32, 2^-30 for hfp64 (DSQRT as coded).
//   γ3  = 3u/(1 − 3u): the relative error of a 3-term dot product (Higham, Accuracy and
//       Stability of Numerical Algorithms, §3.1), here counted as 3u with the rest in (1 + κ).
// Every budget is multiplied by (1 + κ), κ = 32u: the products of two or more rounding
// errors that first-order counting drops (each error ≤ 8u, at most a few factors).
#include <limits>
#include <type_traits>

#include "flight/hfp.hpp"
#include "properties/scalar_units.hpp"
#include "properties/truth.hpp"

namespace dpcheck::properties::budget {

using truth::Hi;

template <class T>
Hi u() {
  if constexpr (std::is_same_v<T, variants::Mp>)
    return truth::widen(std::numeric_limits<T>::epsilon()) / 2;
  else if constexpr (variants::is_hfp_v<T>)
    return truth::widen(op_error_bound<T>());  // (16/15) 16^(1-D): scalar_units.hpp
  else
    return Hi(std::numeric_limits<T>::epsilon()) / 2;
}

template <class T>
Hi lib() {
  if constexpr (variants::is_hfp_v<T>) return u<T>();
  return std::is_same_v<T, variants::Mp> ? u<T>() * 2048 : u<T>() * 8;
}

/// Backward error of T's acos and asin: the result is f(x(1 + β))(1 + lib), |β| ≤ this.
/// For IEEE types glibc's documented bounds are forward errors (β = 0). Boost's Mp acos is
/// not within 1024 ulp forward near 1 (measured: 2e-39 relative at 1 − 1e-16, where acos's
/// condition number is 1/(2(1 − x)) ≈ 5e15), but it is within 1 ulp backward; assumption:
/// 1024 ulp backward.
template <class T>
Hi lib_backward() {
  return std::is_same_v<T, variants::Mp> ? u<T>() * 2048 : Hi(0);
}

template <class T>
Hi sq() {
  if constexpr (std::is_same_v<T, variants::hfp64>) {
    if (flight::policy().sqrt == flight::SqrtModel::as_coded)
      return Hi(flight::kDsqrtRelativeError);
  }
  return std::is_same_v<T, variants::Mp> ? u<T>() * 2048 : u<T>();
}

/// The relative error of UNIT's per-component step: one division (u), or in hfp64 with
/// VV10D3 as coded the long reciprocal and one product (2u).
template <class T>
Hi unit_scaling() {
  if constexpr (std::is_same_v<T, variants::hfp64>) {
    if (flight::policy().unit == flight::UnitModel::as_coded) return 2 * u<T>();
  }
  return u<T>();
}

template <class T>
Hi second_order() {
  return Hi(1) + u<T>() * 32;
}

/// ‖fl(Δv) − Δv‖ / |Δv| for the small-angle matrix [[1,−δ,0],[δ,1,0],[0,0,1]]: per x-y
/// component one product δ·y (error u|δy|) and one sum (error u|r|); 1·x, 0·z and the z
/// row are exact. So ‖e‖ ≤ u|δ|·|v| + u·|r| ≤ (1 + |δ|)·u·|Δv|, since |v| ≤ |Δv|.
template <class T>
Hi small_angle_vector(const Hi& abs_delta) {
  return (1 + abs_delta) * u<T>() * second_order<T>();
}

/// ‖fl(R̂v) − R̄v‖ / |v| for the exact matrix with ĉ = fl(cos δ), ŝ = fl(sin δ): the
/// rounded entries move R̂v by ≤ lib·|v| (R̂ − R̄ = [[ec, −es],[es, ec]] has norm ≤ lib);
/// then two products (u(|ĉx| + |ŝy|) ≤ u(1 + |δ|)|v|) and one sum (u|r|) per component.
template <class T>
Hi exact_vector(const Hi& abs_delta) {
  return (lib<T>() + (2 + abs_delta) * u<T>()) * second_order<T>();
}

/// |‖â‖ − 1| for â = r̂ / fl(sqrt(fl(r̂·r̂))): the dot γ3 (halved by the root) + sq, then u
/// per component for the division (unit_scaling: 2u for VV10D3's reciprocal and product).
template <class T>
Hi unitized_norm() {
  return (Hi("1.5") * u<T>() + sq<T>() + unit_scaling<T>()) * second_order<T>();
}

/// The angle between the computed alignment vector and the exact-arithmetic one of the
/// same matrix form: the vector error relative to its length (small-angle or exact form,
/// above) plus u for the per-component division (unitizing by a scalar turns nothing).
template <class T>
Hi small_angle_direction(const Hi& abs_delta) {
  return small_angle_vector<T>(abs_delta) + u<T>() * second_order<T>();
}
template <class T>
Hi exact_direction(const Hi& abs_delta) {
  return exact_vector<T>(abs_delta) + u<T>() * second_order<T>();
}

/// |fl(û·v̂) − ΔU·ΔV| / (|ΔU||ΔV|) for raw small-angle end points: both vector errors
/// (small_angle_vector each) and γ3 for the dot.
template <class T>
Hi small_angle_dot(const Hi& abs_delta) {
  return 2 * small_angle_vector<T>(abs_delta) + 3 * u<T>() * second_order<T>();
}

/// |fl(û·v̂) − U·V| / (|U||V|) for raw exact end points (exact_dp): as above with the
/// exact form's vector error, measured against the exact rotation (which keeps U·V).
template <class T>
Hi exact_dot(const Hi& abs_delta) {
  return 2 * exact_vector<T>(abs_delta) + 3 * u<T>() * second_order<T>();
}

/// |fl(â·b̂) − cos ψ| for unitized end points, ψ the exact angle between ΔU and ΔV: each
/// unit vector's length error (unitized_norm) and turn (small_angle_direction; a turn η
/// moves a cosine by ≤ |η|), and γ3 for the dot.
template <class T>
Hi unitized_dot(const Hi& abs_delta) {
  return 2 * unitized_norm<T>() + 2 * small_angle_direction<T>(abs_delta) +
         3 * u<T>() * second_order<T>();
}

/// |fl(|û×v̂|) − |ΔU×ΔV|| for raw small-angle end points, in units of |ΔU||ΔV| (first
/// term) and of the computed sine s (second): the vector errors move the cross product by
/// ≤ 2·small_angle_vector; each component a_j b_k − a_k b_j rounds two products and a
/// difference (≤ u(|a_j b_k| + |a_k b_j|) + u|c_i|, and the first sums to ≤ √2·u|a||b|);
/// then fl(c·c) is γ3, halved by the root, and the root adds sq.
template <class T>
Hi cross_abs(const Hi& abs_delta) {
  return (2 * small_angle_vector<T>(abs_delta) + Hi("1.4143") * u<T>()) * second_order<T>();
}
template <class T>
Hi cross_rel(const Hi&) {
  return (Hi("2.5") * u<T>() + sq<T>()) * second_order<T>();
}

// The flight geometry (issue 10): TNB_CL = Rz Rx Ry · dp · Rx formed in T
// (geometry/chain.hpp), then applied to a vector. Entrywise absolute errors e:
//   an elementary rotation from T's sin and cos: e = lib (its 0 and 1 entries are exact);
//   the DP matrix: lib (exact form, fl(cos δ), fl(sin δ)) or 0 (small angle: 1 and δ exact);
//   a product X·Y of matrices whose rows and columns have length ≤ 1 + |δ|: the exact
//   product of the computed factors errs by ≤ √3(e_X + e_Y)(1 + |δ|) per entry (a column
//   of length ≤ 1 + |δ| has 1-norm ≤ √3(1 + |δ|)), and its rounding adds γ3·(|X||Y|)_ij ≤
//   3u(1 + |δ|) (Cauchy-Schwarz on unit rows and columns).
// In the order chain.hpp forms them: Rx·Ry: √3·2lib + 3u; Rz·(Rx·Ry): √3(lib + 2√3 lib +
// 3u) + 3u ≈ 7.8 lib + 8.2u; dp·Rx: √3·2lib + 3u ≈ 3.5 lib + 3u; the last product:
// √3(11.3 lib + 11.2u) + 3u ≤ 20 lib + 23u, all × (1 + |δ|)².
template <class T>
Hi chain_entry(const Hi& abs_delta) {
  const Hi k = (1 + abs_delta) * (1 + abs_delta);
  return (20 * lib<T>() + 23 * u<T>()) * k * second_order<T>();
}

/// ‖fl(M̂ v) − M v‖ / |v| for the chain: the entry errors (‖E‖_2 ≤ ‖E‖_F ≤ 3 e) and the
/// rounding of M̂ v (γ3 ‖|M|‖_2 ≤ 3u·√3(1 + |δ|)).
template <class T>
Hi chain_vector(const Hi& abs_delta) {
  return (3 * chain_entry<T>(abs_delta) + Hi("5.2") * u<T>() * (1 + abs_delta)) * second_order<T>();
}

/// |fl(Û·V̂) − ΔU·ΔV| / (|ΔU||ΔV|) for raw end points through the chain: both vector
/// errors (relative to |v| ≤ |Δv|) and γ3 for the dot.
template <class T>
Hi chain_dot(const Hi& abs_delta) {
  return (2 * chain_vector<T>(abs_delta) + 3 * u<T>()) * second_order<T>();
}

/// |fl(â·b̂) − cos ψ| for unitized end points through the chain: lengths (unitized_norm),
/// turns (the chain's vector error plus u for the division), and the dot.
template <class T>
Hi chain_unitized_dot(const Hi& abs_delta) {
  return (2 * unitized_norm<T>() + 2 * (chain_vector<T>(abs_delta) + u<T>()) + 3 * u<T>()) *
         second_order<T>();
}

/// |fl(|Û×V̂|) − |ΔU×ΔV|| for raw end points through the chain, as cross_abs/cross_rel
/// with the chain's vector error in place of the bare matrix's.
template <class T>
Hi chain_cross_abs(const Hi& abs_delta) {
  return (2 * chain_vector<T>(abs_delta) + Hi("1.4143") * u<T>()) * second_order<T>();
}

}  // namespace dpcheck::properties::budget
