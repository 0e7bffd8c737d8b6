#pragma once
// A what-if for the cross_product variant, timed beside it and never registered as a
// variant: the same test, the same operations in the same order, except that |U×V|² is
// summed as three scalars instead of by Eigen's dot(). For double, Eigen 3.4 computes that
// dot with a 2-lane packet load of c[0..1]; c was just written lane by lane, so the load
// cannot be forwarded from the two pending stores and waits for them to retire, on the
// path that decides the accept branch. The scalar sum rounds identically (see
// los_plain.hpp for the order), so this is the change to variants/ the figure argues for.
#include <cmath>

#include "bench/los_plain.hpp"
#include "variants/building_blocks.hpp"

namespace dpcheck::bench::what_if {

struct ScalarNormCrossTest {
  static constexpr variants::LosKind kind = variants::LosKind::sine;
  template <class T>
  static T los_value(const variants::Vec3<T>& u, const variants::Vec3<T>& v) {
    const variants::Vec3<T> c = u.cross(v);
    const plain::Vec<T> p{c(0), c(1), c(2)};
    return std::sqrt(plain::dot(p, p));
  }
  template <class T>
  static bool accepts(const variants::Vec3<T>& u, const variants::Vec3<T>& v,
                      const variants::Thresholds<T>& th) {
    return los_value(u, v) < th.sin_tol && u.dot(v) > T(0);
  }
};

struct CrossProductScalarNorm
    : variants::blocks::Assembled<variants::blocks::SmallAngleMatrix,
                                  variants::blocks::RawEndpoints, ScalarNormCrossTest> {
  static constexpr std::string_view name = "cross_product_scalar_norm";
};

}  // namespace dpcheck::bench::what_if
