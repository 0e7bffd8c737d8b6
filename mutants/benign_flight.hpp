#pragma once
// Benign candidates that are exact rewrites in the flight arithmetic (issue 20, item 5): a
// different way of writing what the HAL/S compiler emits, bit-identical to the production
// variant in hfp32 and hfp64 (tests/mutants checks that on probes) and inside the rounding
// budgets in the IEEE types. A gate that catches one in hfp blocks a correct change request.
#include <type_traits>

#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::LosKind;
using variants::Mat3;
using variants::Thresholds;
using variants::Vec3;

namespace benign {

/// U1 V1 + U2 V2 + U3 V3 written out. In SCALAR with DOUBLE partial sums, as the run-time
/// routine VV6S3 that HAL/S emits for U*V does: exact (long) products, long sums left to
/// right, the result stored short. In hfp64 and the IEEE types, the sum left to right.
struct ComponentDot {
  template <class T>
  static T dot(const Vec3<T>& u, const Vec3<T>& v) {
    if constexpr (std::is_same_v<T, variants::hfp32>) {
      using flight::exact_product;
      flight::hfp64 acc = exact_product(u(0), v(0));
      acc = acc + exact_product(u(1), v(1));
      acc = acc + exact_product(u(2), v(2));
      return flight::to_short(acc);
    } else {
      return (u(0) * v(0) + u(1) * v(1)) + u(2) * v(2);
    }
  }
};

struct ComponentDotTest {
  static constexpr LosKind kind = LosKind::cosine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return ComponentDot::dot(u, v);
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return ComponentDot::dot(u, v) > th.tol12;
  }
};

/// The matrix product written out by components, row by row, each row summed left to right
/// as HAL/S's M V evaluates it (and as Eigen's product does in hfp, whose sums are folded
/// left to right): the same products and sums in the same order.
struct ComponentProductEndpoints {
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& m, const Vec3<T>& v) {
    Vec3<T> r;
    for (int i = 0; i < 3; ++i) r(i) = (m(i, 0) * v(0) + m(i, 1) * v(1)) + m(i, 2) * v(2);
    return r;
  }
};

}  // namespace benign

struct OkComponentDot : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::ComponentDotTest> {
  static constexpr std::string_view name = "ok_exact_dot_by_components";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp with U.V written out by components (SCALAR: DOUBLE partial sums, as VV6S3): "
      "bit-identical in hfp32 and hfp64";
};
DPCHECK_REGISTER_BENIGN(610, OkComponentDot);

struct OkComponentRotation
    : vb::Assembled<vb::ExactMatrix, benign::ComponentProductEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "ok_exact_rotation_by_components";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp rotating the end points with the matrix product written out by components, "
      "row by row: bit-identical in hfp32 and hfp64";
};
DPCHECK_REGISTER_BENIGN(620, OkComponentRotation);

}  // namespace dpcheck::mutants
