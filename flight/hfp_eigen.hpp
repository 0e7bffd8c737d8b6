#pragma once
// hfp32 and hfp64 as Eigen scalars, with the flight code's evaluation order.
//
// Dot products follow the run-time library's VV6S3 (short) and VV6D3 (long): products
// formed exactly and summed in long precision for short operands (ME into an even register
// pair keeps the full product, AEDR adds long), the sum stored short (truncated); long
// operands use long multiply and long add. Matrix-vector products follow MV6S3: each
// product truncated to the operands' format and summed by short adds (AER).
//
// Order. In a truncating base-16 format (a + b) + c and a + (b + c) differ in the last
// digit, so the order of a sum is part of the arithmetic. HAL/S evaluates
// U1 V1 + U2 V2 + U3 V3 left to right, and so does the run-time library's vector code
// (the README, "In the flight computer's arithmetic", and the report name the sources). Eigen's
// fully unrolled fixed-size reductions split a sum in halves (a0 + (a1 + a2) for three terms); the
// specialisations below make every sum of hfp values (dot products, and the coefficients of matrix
// products, which Eigen forms as sums) fold left to right instead.
#include <Eigen/Core>

#include "flight/hfp.hpp"

namespace Eigen {

template <int D>
struct NumTraits<dpcheck::flight::Hfp<D>> : GenericNumTraits<dpcheck::flight::Hfp<D>> {
  using H = dpcheck::flight::Hfp<D>;
  using Real = H;
  using NonInteger = H;
  using Nested = H;
  using Literal = H;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 1,
    AddCost = 4,
    MulCost = 4
  };
  static H epsilon() { return std::numeric_limits<H>::epsilon(); }
  static H dummy_precision() { return epsilon() * H(16); }
  static int digits10() { return std::numeric_limits<H>::digits10; }
  static H highest() { return std::numeric_limits<H>::max(); }
  static H lowest() { return std::numeric_limits<H>::lowest(); }
};

namespace internal {

template <class Xpr>
struct is_hfp32_dot : std::false_type {};
template <class L, class R>
struct is_hfp32_dot<
    CwiseBinaryOp<scalar_conj_product_op<dpcheck::flight::hfp32, dpcheck::flight::hfp32>, L, R>>
    : std::true_type {};

/// Left-to-right fold of a sum of hfp values, whatever Eigen's unrolling decision.
/// always_inline: out of line, the call costs as much as one of the emulated adds.
template <class Evaluator, class H, class Xpr>
[[gnu::always_inline]] inline H hfp_sum_left_to_right(const Evaluator& eval, const Xpr& xpr) {
  if constexpr (is_hfp32_dot<Xpr>::value) {
    // VV6S3: exact products (12 digits fit the long format), long sums, stored short.
    using dpcheck::flight::exact_product;
    const auto& a = xpr.lhs();
    const auto& b = xpr.rhs();
    dpcheck::flight::hfp64 acc = exact_product(a.coeff(0), b.coeff(0));
    for (Index i = 1; i < xpr.size(); ++i) acc = acc + exact_product(a.coeff(i), b.coeff(i));
    return dpcheck::flight::to_short(acc);
  }
  H res = eval.coeffByOuterInner(0, 0);
  for (Index i = 1; i < xpr.innerSize(); ++i) res = res + eval.coeffByOuterInner(0, i);
  for (Index i = 1; i < xpr.outerSize(); ++i)
    for (Index j = 0; j < xpr.innerSize(); ++j) res = res + eval.coeffByOuterInner(i, j);
  return res;
}

template <int D, class Evaluator>
struct redux_impl<scalar_sum_op<dpcheck::flight::Hfp<D>, dpcheck::flight::Hfp<D>>, Evaluator,
                  DefaultTraversal, CompleteUnrolling> {
  using Scalar = dpcheck::flight::Hfp<D>;
  template <class Xpr>
  [[gnu::always_inline]] static Scalar run(const Evaluator& eval,
                                           const scalar_sum_op<Scalar, Scalar>&, const Xpr& xpr) {
    return hfp_sum_left_to_right<Evaluator, Scalar>(eval, xpr);
  }
};

template <int D, class Evaluator>
struct redux_impl<scalar_sum_op<dpcheck::flight::Hfp<D>, dpcheck::flight::Hfp<D>>, Evaluator,
                  DefaultTraversal, NoUnrolling> {
  using Scalar = dpcheck::flight::Hfp<D>;
  template <class Xpr>
  [[gnu::always_inline]] static Scalar run(const Evaluator& eval,
                                           const scalar_sum_op<Scalar, Scalar>&, const Xpr& xpr) {
    return hfp_sum_left_to_right<Evaluator, Scalar>(eval, xpr);
  }
};

/// The 3×3 matrix times a 3-vector (every end point of every variant): the same MV6S3 sums
/// as Eigen's coefficient-based product, row i = (m_i0 v0 + m_i1 v1) + m_i2 v2, but the three
/// rows advance together. Eigen forms them one after the other through an out-of-line
/// coefficient call, so each row's chain of dependent emulated adds waits for the previous
/// row's; interleaved, the three independent chains overlap in the pipeline.
template <int D>
struct generic_product_impl<Matrix<dpcheck::flight::Hfp<D>, 3, 3>,
                            Matrix<dpcheck::flight::Hfp<D>, 3, 1>, DenseShape, DenseShape,
                            CoeffBasedProductMode> {
  using H = dpcheck::flight::Hfp<D>;
  using Lhs = Matrix<H, 3, 3>;
  using Rhs = Matrix<H, 3, 1>;

  [[gnu::always_inline]] static void rows(H (&r)[3], const Lhs& m, const Rhs& v) {
    const H v0 = v.coeff(0), v1 = v.coeff(1), v2 = v.coeff(2);
    r[0] = m.coeff(0, 0) * v0;
    r[1] = m.coeff(1, 0) * v0;
    r[2] = m.coeff(2, 0) * v0;
    r[0] = r[0] + m.coeff(0, 1) * v1;
    r[1] = r[1] + m.coeff(1, 1) * v1;
    r[2] = r[2] + m.coeff(2, 1) * v1;
    r[0] = r[0] + m.coeff(0, 2) * v2;
    r[1] = r[1] + m.coeff(1, 2) * v2;
    r[2] = r[2] + m.coeff(2, 2) * v2;
  }
  // The rows are complete before dst is written, so dst may alias v (v = m * v).
  template <class Dst>
  static void evalTo(Dst& dst, const Lhs& m, const Rhs& v) {
    H r[3];
    rows(r, m, v);
    for (int i = 0; i < 3; ++i) dst.coeffRef(i) = r[i];
  }
  template <class Dst>
  static void addTo(Dst& dst, const Lhs& m, const Rhs& v) {
    H r[3];
    rows(r, m, v);
    for (int i = 0; i < 3; ++i) dst.coeffRef(i) = dst.coeff(i) + r[i];
  }
  template <class Dst>
  static void subTo(Dst& dst, const Lhs& m, const Rhs& v) {
    H r[3];
    rows(r, m, v);
    for (int i = 0; i < 3; ++i) dst.coeffRef(i) = dst.coeff(i) - r[i];
  }
};

/// The 3×3 matrix product (the gimbal chain, TNB_CL): coefficient (i, j) is the same MV6S3
/// sum as Eigen's coefficient-based product, (m_i0 n_0j + m_i1 n_1j) + m_i2 n_2j, but the nine
/// coefficients advance together, for the reason the matrix-vector product's rows do: Eigen
/// forms each through an out-of-line reduction, one after the other.
template <int D>
struct generic_product_impl<Matrix<dpcheck::flight::Hfp<D>, 3, 3>,
                            Matrix<dpcheck::flight::Hfp<D>, 3, 3>, DenseShape, DenseShape,
                            CoeffBasedProductMode> {
  using H = dpcheck::flight::Hfp<D>;
  using M = Matrix<H, 3, 3>;

  [[gnu::always_inline]] static void coeffs(H (&r)[3][3], const M& a, const M& b) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] = a.coeff(i, 0) * b.coeff(0, j);
    for (int k = 1; k < 3; ++k)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i][j] = r[i][j] + a.coeff(i, k) * b.coeff(k, j);
  }
  // The coefficients are complete before dst is written, so dst may alias a or b.
  template <class Dst>
  static void evalTo(Dst& dst, const M& a, const M& b) {
    H r[3][3];
    coeffs(r, a, b);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) dst.coeffRef(i, j) = r[i][j];
  }
  template <class Dst>
  static void addTo(Dst& dst, const M& a, const M& b) {
    H r[3][3];
    coeffs(r, a, b);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) dst.coeffRef(i, j) = dst.coeff(i, j) + r[i][j];
  }
  template <class Dst>
  static void subTo(Dst& dst, const M& a, const M& b) {
    H r[3][3];
    coeffs(r, a, b);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) dst.coeffRef(i, j) = dst.coeff(i, j) - r[i][j];
  }
};

}  // namespace internal
}  // namespace Eigen
