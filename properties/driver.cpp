#include "properties/driver.hpp"

#include <cstdlib>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "properties/corpus.hpp"
#include "properties/hexfloat.hpp"
#include "properties/seed_hash.hpp"

namespace dpcheck::properties {

namespace {

/// A double holding a value of the D-digit hexadecimal format, as its hex word.
template <int D>
std::string word(double x) {
  return flight::hex_word(flight::Hfp<D>(x));
}

std::uint64_t parse_u64(const char* what, std::string_view text) {
  std::uint64_t v = 0;
  if (text.empty() || text.size() > 19)
    throw std::invalid_argument(std::string(what) + ": '" + std::string(text) +
                                "' is not an unsigned integer below 1e19");
  for (char c : text) {
    if (c < '0' || c > '9')
      throw std::invalid_argument(std::string(what) + ": '" + std::string(text) +
                                  "' is not an unsigned integer below 1e19");
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return v;
}

int parse_cases(const char* what, std::string_view text) {
  const std::uint64_t n = parse_u64(what, text);
  if (n < 1 || n > 10000000)
    throw std::invalid_argument(std::string(what) + ": '" + std::string(text) +
                                "' is out of range; accepted: 1 to 10000000 cases");
  return static_cast<int>(n);
}

// RC_PARAMS is rapidcheck's "key=value key=value" string; only seed and max_success
// matter to dpcheck.
std::optional<std::string> rc_param(std::string_view params, std::string_view key) {
  std::size_t pos = 0;
  while (pos < params.size()) {
    while (pos < params.size() && params[pos] == ' ') ++pos;
    std::size_t end = params.find(' ', pos);
    if (end == std::string_view::npos) end = params.size();
    const std::string_view item = params.substr(pos, end - pos);
    if (item.substr(0, key.size()) == key && item.substr(key.size(), 1) == "=")
      return std::string(item.substr(key.size() + 1));
    pos = end;
  }
  return std::nullopt;
}

std::string to_hex(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::uint8_t b : bytes) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

// Counts every case's tags and discards: rapidcheck's own distribution covers only
// successful runs, and a report needs coverage for failed ones too.
// The tags the property adds to a case judged outside the domain (never region tags).
constexpr const char* kOutsideHolds = "outside-domain:holds";
constexpr const char* kOutsideFails = "outside-domain:fails";

class CoverageListener : public rc::detail::TestListener {
 public:
  void onTestCaseFinished(const rc::detail::CaseDescription& d) override {
    if (d.result.type == rc::detail::CaseResult::Type::Discard) {
      ++discards;
      return;
    }
    std::string key;
    for (const auto& t : d.tags) {
      // rapidcheck shows a string tag with its quotes.
      const bool holds = t == kOutsideHolds || t == std::string("\"") + kOutsideHolds + "\"";
      const bool fails = t == kOutsideFails || t == std::string("\"") + kOutsideFails + "\"";
      if (holds || fails) {
        ++outside;
        if (fails) {
          ++outside_failed;
          if (outside_example.empty()) {
            for (const auto& [type, value] : d.example()) {
              const auto bracket = value.rfind(" [");
              outside_example = bracket == std::string::npos ? value : value.substr(0, bracket);
            }
            // The description is "<site>\nRC_SUCCEED(...)\n\n<message>": keep the message.
            const std::string& m = d.result.description;
            const auto body = m.find("\n\n");
            outside_example += " | " + (body == std::string::npos ? m : m.substr(body + 2));
          }
        }
        continue;
      }
      key += (key.empty() ? "" : ",") + t;
    }
    ++distribution[key.empty() ? "untagged" : key];
  }
  void onShrinkTried(const rc::detail::CaseDescription&, bool) override {}
  void onTestFinished(const rc::detail::TestMetadata&, const rc::detail::TestResult&) override {}

  int discards = 0;
  std::map<std::string, int> distribution;
  int outside = 0;
  int outside_failed = 0;
  std::string outside_example;
};

PassCase rounded(Scalar s, const PassCase& raw) {
  PassCase c = dispatch(s, [&](auto t) { return rounded_to<decltype(t)>(raw); });
  c.region = raw.region;
  return c;
}

}  // namespace

RunSettings settings_from_environment() {
  RunSettings r;
  if (const char* rc = std::getenv("RC_PARAMS")) {
    if (auto seed = rc_param(rc, "seed")) r.seed = parse_u64("RC_PARAMS seed", *seed);
    if (auto n = rc_param(rc, "max_success")) r.cases = parse_cases("RC_PARAMS max_success", *n);
  }
  if (const char* seed = std::getenv("DPCHECK_SEED")) r.seed = parse_u64("DPCHECK_SEED", seed);
  if (const char* n = std::getenv("DPCHECK_CASES")) r.cases = parse_cases("DPCHECK_CASES", n);
  return r;
}

std::uint64_t derived_seed(std::uint64_t run_seed, const std::string& property_id,
                           const std::string& variant, Scalar scalar) {
  return mix_seed(run_seed, {property_id, variant, name(scalar)});
}

namespace {

Verdict judged_on(const PropertyDef& def, const variants::Entry& e, Scalar s, const PassCase& c,
                  const Domain& domain) {
  Verdict v = def.check(e, s, c, domain);
  if (!domain.contains(c)) v.outside = true;
  return v;
}

}  // namespace

Verdict check_case(const PropertyDef& def, const variants::Entry& e, Scalar s, const PassCase& c,
                   const Domain& domain) {
  return judged_on(def, e, s, rounded(s, c), domain);
}

Expectation expectation_in(const PropertyDef& def, const variants::Entry& e, Scalar s) {
  const Expectation x = def.expectation ? def.expectation(e) : Expectation::holds;
  if (x == Expectation::holds) return x;
  for (Scalar u : def.unresolved_in)
    if (u == s) return Expectation::holds;
  return x;
}

std::string unresolved_reason(const PropertyDef& def, Scalar s, int judged, int discards) {
  for (Scalar u : def.unresolved_in)
    if (u == s) return "allowance at least the effect sought (" + def.unresolved_why + ")";
  if (def.unresolved_why.empty() && discards > judged)
    return std::to_string(discards) + " of the " + std::to_string(discards + judged) +
           " generated cases were discarded, more than the " + std::to_string(judged) +
           " judged: most cases fell where the check cannot judge";
  return "";
}

Outcome outcome_header(const PropertyDef& def, const variants::Entry& e, Scalar s,
                       const RunSettings& settings, const Domain& domain) {
  Outcome out;
  out.property_id = def.id;
  out.variant = std::string(e.name);
  out.scalar = s;
  out.expectation = expectation_in(def, e, s);
  if (def.expectation && out.expectation != def.expectation(e)) out.note = def.unresolved_why;
  out.seed = derived_seed(settings.seed, def.id, out.variant, s);
  out.cases_requested = settings.cases;
  out.domain = domain.text;
  out.gating = domain.gates_in(s);
  return out;
}

Outcome run_property(const PropertyDef& def, const variants::Entry& e, Scalar s,
                     const RunSettings& settings, const Domain& domain) {
  Outcome out = outcome_header(def, e, s, settings, domain);

  const auto property = rc::detail::toProperty([&] {
    const PassCase raw = *def.gen(domain);
    const PassCase c = rounded(s, raw);
    RC_TAG(c.region.empty() ? std::string("untagged") : c.region);
    const Verdict v = judged_on(def, e, s, c, domain);
    if (v.kind == Verdict::Kind::discard) RC_DISCARD(v.message);
    // Outside the domain: checked and counted (the listener reads the tag), never failed,
    // so rapidcheck neither stops on it nor shrinks a gating failure out of the domain.
    if (v.outside) {
      RC_TAG(v.kind == Verdict::Kind::fails ? kOutsideFails : kOutsideHolds);
      RC_SUCCEED(v.message);
    }
    if (v.kind == Verdict::Kind::fails) RC_FAIL(v.message);
  });

  rc::detail::TestParams params;
  params.seed = out.seed;
  params.maxSuccess = settings.cases;
  params.maxSize = 100;
  params.maxDiscardRatio = 10;
  rc::detail::TestMetadata meta;
  meta.id = def.id + "/" + out.variant + "/" + std::string(name(s));
  meta.description = def.title;
  CoverageListener listener;
  // The overload with an explicit (empty) reproduce map: the shorter ones read rapidcheck's
  // global configuration, which prints "Using configuration: seed=..." to stderr.
  const std::unordered_map<std::string, rc::detail::Reproduce> no_reproduce;
  const rc::detail::TestResult result =
      rc::detail::checkProperty(property, meta, params, listener, no_reproduce);
  out.discards = listener.discards;
  out.distribution = listener.distribution;
  out.outside = listener.outside;
  out.outside_failed = listener.outside_failed;
  out.outside_example = listener.outside_example;

  rc::detail::SuccessResult success;
  rc::detail::FailureResult failure;
  rc::detail::GaveUpResult gave_up;
  rc::detail::Error error;
  if (result.match(success)) {
    out.status = Outcome::Status::passed;
    out.cases_run = success.numSuccess;
    out.unresolved = unresolved_reason(def, s, out.cases_run, out.discards);
    if (!out.unresolved.empty()) out.status = Outcome::Status::not_resolvable;
  } else if (result.match(failure)) {
    out.status = Outcome::Status::failed;
    out.cases_run = failure.numSuccess + 1;
    Counterexample cx;
    // rapidcheck prefixes the message with "<source file>:<line>:\nRC_FAIL(...)\n\n"; a
    // report must not depend on where dpcheck was built, so keep only the check's words.
    const auto body = failure.description.find("\n\n");
    cx.message =
        body == std::string::npos ? failure.description : failure.description.substr(body + 2);
    for (const auto& [type, value] : failure.counterExample) {
      // showValue prints "<fields> [region]"; split the region tag off.
      const auto bracket = value.rfind(" [");
      cx.fields = bracket == std::string::npos ? value : value.substr(0, bracket);
      if (bracket != std::string::npos)
        cx.region = value.substr(bracket + 2, value.size() - bracket - 3);
    }
    std::vector<std::uint8_t> bytes;
    rc::detail::serialize(failure.reproduce, std::back_inserter(bytes));
    cx.reproduce = to_hex(bytes);
    // In the hexadecimal formats the case is shown as the words the variant computed with
    // (truncation into the format is idempotent, so the line replays the same case).
    if (const auto raw = parse_fields(cx.fields); raw && (s == Scalar::h32 || s == Scalar::h64))
      cx.fields = s == Scalar::h32 ? to_fields(rounded_to<variants::hfp32>(*raw), &word<6>)
                                   : to_fields(rounded_to<variants::hfp64>(*raw), &word<14>);
    cx.corpus_line = corpus_record(def.id, out.variant, s, cx.fields);
    // The hexadecimal formats' words are written X'...': inside single quotes the shell would
    // strip theirs, so such a line is double-quoted (it holds no $, ` or \).
    cx.replay = cx.corpus_line.find('\'') == std::string::npos
                    ? "dpcheck replay '" + cx.corpus_line + "'"
                    : "dpcheck replay \"" + cx.corpus_line + "\"";
    out.counterexample = cx;
  } else if (result.match(gave_up)) {
    out.status = Outcome::Status::gave_up;
    out.cases_run = gave_up.numSuccess;
    out.error = gave_up.description;
  } else if (result.match(error)) {
    out.status = Outcome::Status::error;
    out.error = error.description;
  }
  out.as_expected = expected_status(out.expectation, out.status);
  return out;
}

}  // namespace dpcheck::properties
