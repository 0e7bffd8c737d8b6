// Every property of the catalogue for every registered variant and applicable scalar, as
// one test each (e.g. P_NORM_APPROX__approx_dp__float). Settings from the environment:
// DPCHECK_SEED / DPCHECK_CASES or RC_PARAMS (seed=, max_success=); defaults: seed
// 19791001, 1000 cases. Expectation holds: the run must pass. anomaly-expected / finding:
// a shrunk counterexample must be found; it is printed as EVIDENCE / FINDING with the
// command that replays it.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "properties/driver.hpp"
#include "properties/outcome.hpp"
#include "properties/property.hpp"
#include "variants/registry.hpp"

namespace dp = dpcheck::properties;

namespace {

struct Combo {
  const dp::PropertyDef* def;
  const dpcheck::variants::Entry* entry;
  dp::Scalar scalar;
};

std::vector<Combo> combos() {
  std::vector<Combo> out;
  for (const dp::PropertyDef& def : dp::catalogue())
    for (const auto& e : dpcheck::variants::registry().entries())
      if (!def.applies || def.applies(e))
        for (dp::Scalar s : def.scalars) out.push_back({&def, &e, s});
  return out;
}

std::string identifier(std::string_view text) {
  std::string s(text);
  std::replace_if(
      s.begin(), s.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return s;
}

std::string combo_name(const testing::TestParamInfo<Combo>& info) {
  return identifier(info.param.def->id) + "__" + identifier(info.param.entry->name) + "__" +
         identifier(dp::name(info.param.scalar));
}

void print(const dp::Outcome& o) {
  std::cout << "PROPERTY " << o.property_id << " | " << o.variant << " | " << dp::name(o.scalar)
            << " | expect " << dp::name(o.expectation) << " | " << dp::name(o.status) << " | cases "
            << o.cases_run << "/" << o.cases_requested << " | discards " << o.discards << " | seed "
            << o.seed << "\n";
  // Coverage per component of the region tag "<separation>/<orientation>/<delta class>".
  std::map<std::string, int> parts;
  for (const auto& [region, n] : o.distribution) {
    std::string tag = region;
    tag.erase(std::remove(tag.begin(), tag.end(), '"'), tag.end());
    for (std::size_t pos = 0; pos <= tag.size();) {
      const auto end = std::min(tag.find('/', pos), tag.size());
      parts[tag.substr(pos, end - pos)] += n;
      pos = end + 1;
    }
  }
  std::cout << "  coverage (" << o.distribution.size() << " regions):";
  for (const auto& [part, n] : parts) std::cout << " " << part << "=" << n;
  std::cout << "\n";
  if (o.counterexample) {
    const auto& cx = *o.counterexample;
    const char* tag = o.expectation == dp::Expectation::anomaly_expected ? "EVIDENCE"
                      : o.expectation == dp::Expectation::finding        ? "FINDING"
                                                                         : "COUNTEREXAMPLE";
    // rapidcheck prefixes the message with the RC_FAIL site; keep the message itself.
    const auto cut = cx.message.rfind("\n\n");
    std::cout << "  " << tag << ": "
              << (cut == std::string::npos ? cx.message : cx.message.substr(cut + 2)) << "\n"
              << "  region: " << cx.region << "\n"
              << "  corpus: " << cx.corpus_line << "\n"
              << "  replay: " << cx.replay << "\n"
              << "  reproduce: " << cx.reproduce.substr(0, 64)
              << (cx.reproduce.size() > 64 ? "..." : "") << "\n";
  }
  if (!o.error.empty()) std::cout << "  error: " << o.error << "\n";
}

void PrintTo(const Combo& c, std::ostream* os) {
  *os << c.def->id << " " << c.entry->name << " " << dp::name(c.scalar);
}

class Property : public testing::TestWithParam<Combo> {};

TEST_P(Property, RunsAsExpected) {
  const Combo& c = GetParam();
  const dp::RunSettings settings = dp::settings_from_environment();
  const dp::Outcome o = dp::run_property(*c.def, *c.entry, c.scalar, settings);
  print(o);
  RecordProperty("cases_run", o.cases_run);
  RecordProperty("discards", o.discards);
  RecordProperty("outcome", std::string(dp::name(o.status)));
  if (o.expectation == dp::Expectation::holds) {
    // Where the property cannot resolve what it tests, a run that fails nothing says so
    // (issue 20): never "passed".
    const std::string unresolved = dp::unresolved_reason(*c.def, c.scalar, o.cases_run, o.discards);
    EXPECT_EQ(o.status, unresolved.empty() ? dp::Outcome::Status::passed
                                           : dp::Outcome::Status::not_resolvable)
        << c.def->id << " must hold for " << c.entry->name << " " << unresolved;
    EXPECT_EQ(o.unresolved, unresolved);
    EXPECT_GE(o.cases_run, settings.cases);
  } else {
    ASSERT_EQ(o.status, dp::Outcome::Status::failed)
        << c.def->id << " is " << dp::name(o.expectation) << " for " << c.entry->name
        << ": a counterexample must be found";
    ASSERT_TRUE(o.counterexample.has_value());
    EXPECT_FALSE(o.counterexample->fields.empty());
    // The shrunk case must still fail when replayed from its printed text.
    const auto input = dp::parse_fields(o.counterexample->fields);
    ASSERT_TRUE(input.has_value()) << o.counterexample->fields;
    EXPECT_EQ(dp::check_case(*c.def, *c.entry, c.scalar, *input).kind, dp::Verdict::Kind::fails);
  }
  EXPECT_TRUE(o.as_expected);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, Property, testing::ValuesIn(combos()), combo_name);

TEST(Catalogue, IdsAreUniqueAndEveryPropertyIsDocumented) {
  std::vector<std::string> ids;
  for (const dp::PropertyDef& p : dp::catalogue()) {
    ids.push_back(p.id);
    EXPECT_FALSE(p.title.empty() || p.claim.empty() || p.source.empty() || p.domain.empty() ||
                 p.tolerance.empty())
        << p.id;
    EXPECT_FALSE(p.scalars.empty()) << p.id;
    EXPECT_EQ(dp::find_property(p.id), &p);
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end());
  EXPECT_EQ(dp::find_property("P-NO-SUCH"), nullptr);
}

TEST(Catalogue, EveryVariantIsCoveredByADecisionProperty) {
  for (const auto& e : dpcheck::variants::registry().entries()) {
    int n = 0;
    for (const dp::PropertyDef& p : dp::catalogue())
      if (p.id.rfind("P-DECIDE", 0) == 0 && p.applies(e)) ++n;
    EXPECT_GE(n, 1) << e.name;
  }
}

}  // namespace

namespace {

/// A user-added variant: exact_dp's arithmetic built from pieces that declare no form, so
/// its traits make no design of the memo.
dpcheck::variants::Entry user_variant() {
  namespace vs = dpcheck::variants;
  vs::Entry e = *vs::registry().find("exact_dp");
  e.name = "user_variant";
  e.role = "user_variant";
  e.traits = {vs::MatrixForm::other, vs::EndpointForm::other, vs::LosKind::cosine};
  return e;
}

TEST(Applicability, AnUnknownRoleGetsTheGenericProperties) {
  const auto e = user_variant();
  std::vector<std::string> applied;
  for (const dp::PropertyDef& p : dp::catalogue())
    if (p.applies(e)) applied.push_back(p.id);
  const std::vector<std::string> generic{"P-NORM-UNIT",        "P-COS-LE-1",    "P-DIR-SPHERE",
                                         "P-DECIDE-ORACLE",    "P-DECIDE-RULE", "P-DEGRADATION",
                                         "P-GEO-DECIDE-ORACLE"};
  EXPECT_EQ(applied, generic);
}

TEST(Applicability, AnUnknownRoleWithCorrectArithmeticPassesThem) {
  const auto e = user_variant();
  dp::RunSettings settings;
  settings.cases = 200;
  for (const dp::PropertyDef& p : dp::catalogue()) {
    if (!p.applies(e)) continue;
    for (dp::Scalar s : {dp::Scalar::f32, dp::Scalar::f64}) {
      const auto o = dp::run_property(p, e, s, settings);
      EXPECT_TRUE(o.as_expected) << p.id << " " << dp::name(s) << ": "
                                 << (o.counterexample ? o.counterexample->message : o.error);
    }
  }
}

TEST(Applicability, MutantsAreJudgedByTraitsNotName) {
  // A copy of approx_dp under another name keeps approx_dp's expectations.
  dpcheck::variants::Entry e = *dpcheck::variants::registry().find("approx_dp");
  e.name = "approx_dp_copy";
  const dp::PropertyDef* cos = dp::find_property("P-COS-LE-1");
  ASSERT_NE(cos, nullptr);
  EXPECT_TRUE(cos->applies(e));
  EXPECT_EQ(cos->expectation(e), dp::Expectation::anomaly_expected);
}

}  // namespace
