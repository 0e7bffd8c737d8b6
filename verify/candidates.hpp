#pragma once
// Which variants a run evaluates and which one it gates: the candidate looked up in the
// production registry and in mutants/' two lists. Configuration-level: the run's plans and
// the run itself read it, and it reads neither.
#include <stdexcept>
#include <string>

#include "variants/registry.hpp"

namespace dpcheck::verify {

/// Bad usage or input found before any work: one line, exit 2.
struct VerifyUsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The variant --candidate name selects: a production variant, else a test candidate from
/// mutants/ (a benign rewrite, mutants::benign_registry(), or a mutant); nullptr if none.
/// A test candidate is never in the default report: it joins only the run that gates it.
const variants::Entry* find_candidate(const std::string& name);

/// The variants a run evaluates: the production registry, plus the candidate if it is a
/// test candidate.
variants::Registry run_registry(const std::string& candidate);

}  // namespace dpcheck::verify
