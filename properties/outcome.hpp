#pragma once
// The result of running one property for one variant in one scalar type, as data: what
// ctest asserts on and what the reports render.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "properties/property.hpp"

namespace dpcheck::properties {

struct Counterexample {
  std::string fields;       ///< the shrunk case, to_fields() form (hex floats)
  std::string region;       ///< the generator region of the shrunk case
  std::string message;      ///< the check's message: expected, measured, tolerance
  std::string reproduce;    ///< rapidcheck's Reproduce record, hex-encoded
  std::string replay;       ///< a shell command that replays it
  std::string corpus_line;  ///< the regression-corpus record for it
};

struct Outcome {
  std::string property_id;
  std::string variant;
  Scalar scalar = Scalar::f64;
  Expectation expectation = Expectation::holds;
  /// not_resolvable: every judged case held, but the run could not have shown what the
  /// property is built to detect in this scalar (PropertyDef::unresolved_in, or most cases
  /// discarded: see resolution_in); `unresolved` says why. Never reported as passed.
  enum class Status { passed, failed, gave_up, error, not_resolvable } status = Status::passed;
  /// holds → passed; anomaly_expected/finding → failed; not_resolvable neither confirms nor
  /// contradicts the expectation (nothing contrary was seen), so it counts as expected here
  /// and its status, not this flag, says that nothing was shown.
  bool as_expected = false;
  std::uint64_t seed = 0;  ///< the seed this (property, variant, scalar) ran with
  int cases_requested = 0;
  int cases_run = 0;  ///< judged cases (holds or fails)
  int discards = 0;
  std::map<std::string, int> distribution;  ///< region tag → count of cases
  /// The operating domain judged on (Domain::text) and whether the scalar is one it gates
  /// in; cases outside it were checked as information only.
  std::string domain = "unrestricted";
  bool gating = true;
  int outside = 0;              ///< judged cases outside the domain, included in cases_run
  int outside_failed = 0;       ///< of these, the ones the check failed
  std::string outside_example;  ///< the first such failure: "<fields> | <message>"
  std::optional<Counterexample> counterexample;
  std::string error;         ///< gave-up or internal error text
  std::string note;          ///< why the expectation was held to `holds` here (unresolved_why)
  std::string unresolved{};  ///< for not_resolvable: why (without the "not resolvable in" head)
};

constexpr std::string_view name(Outcome::Status s) {
  switch (s) {
    case Outcome::Status::passed:
      return "passed";
    case Outcome::Status::failed:
      return "failed";
    case Outcome::Status::gave_up:
      return "gave-up";
    case Outcome::Status::error:
      return "error";
    case Outcome::Status::not_resolvable:
      return "not-resolvable";
  }
  return "?";
}

/// Whether status is what expectation predicts (Outcome::as_expected).
constexpr bool expected_status(Expectation x, Outcome::Status s) {
  if (s == Outcome::Status::not_resolvable) return true;
  return x == Expectation::holds ? s == Outcome::Status::passed : s == Outcome::Status::failed;
}

/// "not resolvable in hfp32: <why>", or "" for a resolved outcome: how every report says it.
inline std::string unresolved_text(const Outcome& o) {
  if (o.status != Outcome::Status::not_resolvable) return "";
  return "not resolvable in " + std::string(name(o.scalar)) + ": " + o.unresolved;
}

}  // namespace dpcheck::properties
