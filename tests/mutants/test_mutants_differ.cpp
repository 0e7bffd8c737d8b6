// Each mutant, run through variants::run_pair in every scalar type, must differ from
// the production variant it claims to break on at least one fixed probe: a "mutant" that
// computes exactly what its role computes would make the caught-test meaningless.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "mutants/registry.hpp"
#include "tests/mutants/probes.hpp"
#include "variants/thresholds.hpp"

namespace dv = dpcheck::variants;
namespace dm = dpcheck::mutants;

namespace {

template <class T>
bool same(const dv::Vec3<T>& a, const dv::Vec3<T>& b) {
  for (int i = 0; i < 3; ++i)
    if (!(a[i] == b[i])) return false;
  return true;
}

// Bitwise comparison on purpose: both entries get identical inputs, and any difference,
// however small, is a behaviour the mutant does not share with its role.
template <class T>
std::string first_difference(const dv::Entry& mutant, const dv::Entry& role,
                             const std::vector<dm::Probe>& probes) {
  for (const dm::Probe& p : probes) {
    const T delta = static_cast<T>(p.delta);
    const dv::Vec3<T> u(T(p.u[0]), T(p.u[1]), T(p.u[2]));
    const dv::Vec3<T> v(T(p.v[0]), T(p.v[1]), T(p.v[2]));
    const auto th = dv::make_thresholds<T>(p.tol12);
    const auto a = dv::run_pair<T>(mutant, delta, u, v, th);
    const auto b = dv::run_pair<T>(role, delta, u, v, th);
    const auto align_a = mutant.ops<T>().alignment(mutant.ops<T>().dp(delta), u);
    const auto align_b = role.ops<T>().alignment(role.ops<T>().dp(delta), u);
    std::string what;
    if (a.accepted != b.accepted)
      what = "decision";
    else if (!(a.los_value == b.los_value))
      what = "los value";
    else if (!same(a.u, b.u) || !same(a.v, b.v))
      what = "end points";
    else if (!same(align_a, align_b))
      what = "alignment vector";
    if (!what.empty()) return what + " at probe '" + p.label + "'";
  }
  return {};
}

std::string difference_in_any_scalar(const dv::Entry& mutant, const dv::Entry& role) {
  if (mutant.first_sample != role.first_sample || mutant.last_sample != role.last_sample)
    return "end-point samples";
  const auto ps = dm::probes();
  if (auto d = first_difference<float>(mutant, role, ps); !d.empty()) return "float: " + d;
  if (auto d = first_difference<double>(mutant, role, ps); !d.empty()) return "double: " + d;
  if (auto d = first_difference<long double>(mutant, role, ps); !d.empty())
    return "long double: " + d;
  if (auto d = first_difference<dv::Mp>(mutant, role, ps); !d.empty()) return "mp50: " + d;
  if (auto d = first_difference<dv::hfp32>(mutant, role, ps); !d.empty()) return "hfp32: " + d;
  if (auto d = first_difference<dv::hfp64>(mutant, role, ps); !d.empty()) return "hfp64: " + d;
  return {};
}

std::vector<std::string> mutant_names() {
  std::vector<std::string> names;
  for (const dv::Entry& e : dm::registry().entries()) names.emplace_back(e.name);
  return names;
}

}  // namespace

TEST(MutantRegistry, HoldsAtLeastTenMutantsEachBreakingAProductionVariant) {
  const auto entries = dm::registry().entries();
  EXPECT_GE(entries.size(), 10u);
  std::set<std::string_view> seen;
  for (const dv::Entry& e : entries) {
    SCOPED_TRACE(std::string(e.name));
    EXPECT_TRUE(seen.insert(e.name).second) << "duplicate mutant name";
    EXPECT_EQ(dv::registry().find(e.name), nullptr) << "mutant shadows a production name";
    ASSERT_NE(dv::registry().find(e.role), nullptr) << "role is not a production variant";
    EXPECT_EQ(dv::registry().find(e.role)->kind(), e.kind()) << "role's LOS kind differs";
    EXPECT_FALSE(e.summary.empty());
  }
}

TEST(MutantRegistry, ProductionRegistryHoldsNoMutant) {
  for (const dv::Entry& e : dv::registry().entries()) EXPECT_EQ(e.name, e.role) << e.name;
}

class MutantDiffers : public testing::TestWithParam<std::string> {};

TEST_P(MutantDiffers, FromItsRoleOnSomeProbe) {
  const dv::Entry* m = dm::registry().find(GetParam());
  ASSERT_NE(m, nullptr);
  const dv::Entry* role = dv::registry().find(m->role);
  ASSERT_NE(role, nullptr);
  const std::string d = difference_in_any_scalar(*m, *role);
  EXPECT_FALSE(d.empty()) << m->name << " computes exactly what " << m->role << " does";
  std::cout << m->name << " differs from " << m->role << ": " << d << '\n';
}

INSTANTIATE_TEST_SUITE_P(Mutants, MutantDiffers, testing::ValuesIn(mutant_names()),
                         [](const auto& info) { return info.param; });

// The flight-only mutants differ from their role in the AP-101 arithmetic alone: in the
// IEEE types they are the production code, which is why they are judged in hfp only.
TEST(FlightMutants, DifferFromTheirRoleOnlyInTheFlightArithmetic) {
  const auto ps = dm::probes();
  for (const char* name : {"mut_flight_root_estimate", "mut_flight_compare_2_digits_short"}) {
    SCOPED_TRACE(name);
    const dv::Entry* m = dm::registry().find(name);
    ASSERT_NE(m, nullptr);
    const dv::Entry& role = *dv::registry().find(m->role);
    EXPECT_EQ(first_difference<float>(*m, role, ps), "");
    EXPECT_EQ(first_difference<double>(*m, role, ps), "");
    EXPECT_EQ(first_difference<long double>(*m, role, ps), "");
    EXPECT_EQ(first_difference<dv::Mp>(*m, role, ps), "");
    const auto& j = dm::judged_in(name);
    EXPECT_EQ(j.scalars, (std::vector<dpcheck::properties::Scalar>{
                             dpcheck::properties::Scalar::h32, dpcheck::properties::Scalar::h64}));
    EXPECT_FALSE(j.why_not.empty());
  }
}

// The benign flight rewrites are exact in the AP-101 arithmetic: bit for bit what their role
// computes there, on every probe (the end points, the LOS value, the decision).
TEST(BenignFlightRewrites, AreBitIdenticalToTheirRoleInHfp32AndHfp64) {
  const auto ps = dm::probes();
  for (const char* name : {"ok_exact_dot_by_components", "ok_exact_rotation_by_components"}) {
    SCOPED_TRACE(name);
    const dv::Entry* b = dm::benign_registry().find(name);
    ASSERT_NE(b, nullptr);
    const dv::Entry& role = *dv::registry().find(b->role);
    EXPECT_EQ(first_difference<dv::hfp32>(*b, role, ps), "");
    EXPECT_EQ(first_difference<dv::hfp64>(*b, role, ps), "");
  }
}
