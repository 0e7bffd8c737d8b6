#pragma once
// Benign candidates of the end-point unitization: the same unit vector computed another
// way, within the unitizing budget (budgets.hpp: 2.5 u + the root's rounding).
#include <cmath>

#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::Mat3;
using variants::Vec3;

namespace benign {

/// Multiplied by the reciprocal root: one more rounding (the reciprocal) than dividing.
struct ReciprocalRootEndpoints {
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    using std::sqrt;
    const Vec3<T> r = dp * v;
    const T inv = T(1) / sqrt(r.dot(r));
    return r * inv;
  }
};

/// Eigen's normalized().
struct NormalizedEndpoints {
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    return (dp * v).normalized();
  }
};

}  // namespace benign

struct OkReciprocalRoot
    : vb::Assembled<vb::SmallAngleMatrix, benign::ReciprocalRootEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "ok_unitized_reciprocal_root";
  using impersonates = ::dpcheck::variants::UnitizedEndpointsDp;
  static constexpr std::string_view summary =
      "unitized_endpoints multiplying by 1/sqrt(r.r) instead of dividing by sqrt(r.r)";
};
DPCHECK_REGISTER_BENIGN(310, OkReciprocalRoot);

struct OkNormalized
    : vb::Assembled<vb::SmallAngleMatrix, benign::NormalizedEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "ok_unitized_normalized";
  using impersonates = ::dpcheck::variants::UnitizedEndpointsDp;
  static constexpr std::string_view summary = "unitized_endpoints using Eigen's normalized()";
};
DPCHECK_REGISTER_BENIGN(320, OkNormalized);

}  // namespace dpcheck::mutants
