#include <gtest/gtest.h>

#include "variants/registry.hpp"
#include "variants/thresholds.hpp"

namespace dv = dpcheck::variants;

TEST(Registry, ListsTheMemoVariantsInOrder) {
  std::vector<std::string_view> names;
  for (const auto& e : dv::registry().entries()) names.push_back(e.name);
  ASSERT_GE(names.size(), 4u);
  EXPECT_EQ(names[0], "approx_dp");
  EXPECT_EQ(names[1], "exact_dp");
  EXPECT_EQ(names[2], "unitized_endpoints");
  EXPECT_EQ(names[3], "cross_product");
  EXPECT_EQ(dv::registry().find("nonexistent"), nullptr);
}

template <class T>
void check_approx_stretch() {
  const dv::Entry& e = *dv::registry().find("approx_dp");
  const T d = T(0.002);
  const dv::Vec3<T> x(T(1), T(0), T(0));
  const auto out = dv::run_pair<T>(e, d, x, x, dv::make_thresholds<T>("0.999997378244306"));
  // |Δ_approx x|² = 1 + δ² exactly in real arithmetic; the dot product rounds twice.
  EXPECT_NEAR(static_cast<double>(out.los_value), static_cast<double>(T(1) + d * d),
              4.0 * static_cast<double>(std::numeric_limits<T>::epsilon()));
  EXPECT_TRUE(out.accepted);
}

TEST(Registry, InstantiatesInEveryScalar) {
  check_approx_stretch<float>();
  check_approx_stretch<double>();
  check_approx_stretch<long double>();
  check_approx_stretch<dv::Mp>();
}
