#include "properties/outcome_codec.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace dpcheck::properties {

namespace {

using nlohmann::json;

template <class E, std::size_t N>
E enum_named(const std::string& text, const E (&values)[N], const char* what) {
  for (E v : values)
    if (name(v) == text) return v;
  throw std::invalid_argument(std::string("encoded outcome: unknown ") + what + " '" + text + "'");
}

constexpr Expectation kExpectations[] = {Expectation::holds, Expectation::anomaly_expected,
                                         Expectation::finding};
constexpr Outcome::Status kStatuses[] = {Outcome::Status::passed, Outcome::Status::failed,
                                         Outcome::Status::gave_up, Outcome::Status::error,
                                         Outcome::Status::not_resolvable};

}  // namespace

std::string encode(const Outcome& o) {
  json j;
  j["property_id"] = o.property_id;
  j["variant"] = o.variant;
  j["scalar"] = std::string(name(o.scalar));
  j["expectation"] = std::string(name(o.expectation));
  j["status"] = std::string(name(o.status));
  j["as_expected"] = o.as_expected;
  j["seed"] = o.seed;
  j["cases_requested"] = o.cases_requested;
  j["cases_run"] = o.cases_run;
  j["discards"] = o.discards;
  j["distribution"] = o.distribution;
  j["domain"] = o.domain;
  j["gating"] = o.gating;
  j["outside"] = o.outside;
  j["outside_failed"] = o.outside_failed;
  j["outside_example"] = o.outside_example;
  if (o.counterexample) {
    const Counterexample& c = *o.counterexample;
    j["counterexample"] = {{"fields", c.fields},   {"region", c.region},
                           {"message", c.message}, {"reproduce", c.reproduce},
                           {"replay", c.replay},   {"corpus_line", c.corpus_line}};
  }
  j["error"] = o.error;
  j["note"] = o.note;
  j["unresolved"] = o.unresolved;
  return j.dump();
}

Outcome decode_outcome(const std::string& text) {
  try {
    const json j = json::parse(text);
    Outcome o;
    o.property_id = j.at("property_id").get<std::string>();
    o.variant = j.at("variant").get<std::string>();
    const auto s = parse_scalar(j.at("scalar").get<std::string>());
    if (!s) throw std::invalid_argument("unknown scalar");
    o.scalar = *s;
    o.expectation =
        enum_named(j.at("expectation").get<std::string>(), kExpectations, "expectation");
    o.status = enum_named(j.at("status").get<std::string>(), kStatuses, "status");
    o.as_expected = j.at("as_expected").get<bool>();
    o.seed = j.at("seed").get<std::uint64_t>();
    o.cases_requested = j.at("cases_requested").get<int>();
    o.cases_run = j.at("cases_run").get<int>();
    o.discards = j.at("discards").get<int>();
    o.distribution = j.at("distribution").get<std::map<std::string, int>>();
    o.domain = j.at("domain").get<std::string>();
    o.gating = j.at("gating").get<bool>();
    o.outside = j.at("outside").get<int>();
    o.outside_failed = j.at("outside_failed").get<int>();
    o.outside_example = j.at("outside_example").get<std::string>();
    if (j.contains("counterexample")) {
      const json& c = j.at("counterexample");
      o.counterexample = Counterexample{
          c.at("fields").get<std::string>(),  c.at("region").get<std::string>(),
          c.at("message").get<std::string>(), c.at("reproduce").get<std::string>(),
          c.at("replay").get<std::string>(),  c.at("corpus_line").get<std::string>()};
    }
    o.error = j.at("error").get<std::string>();
    o.note = j.at("note").get<std::string>();
    o.unresolved = j.at("unresolved").get<std::string>();
    return o;
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("encoded outcome: ") + e.what());
  }
}

}  // namespace dpcheck::properties
