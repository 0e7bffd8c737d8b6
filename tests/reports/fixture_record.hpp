#pragma once
// A realistic run record for the writer tests: the default verify run's shape (candidate
// exact_dp, approx_dp failing the sensitivity requirement without gating it, a finding, a
// counterexample, a baseline regression that fails its gate), salted with hostile strings
// (<script>, pipes, ampersands, quotes, backticks, δ and ε) where a config could put them.
#include "reports/run_record.hpp"

namespace dpcheck::reports::testing {

/// The hostile string planted in every config-sourced field of the fixture.
inline constexpr const char* kHostile = "<script>alert(1)</script> | a & b \"q\" 'a' `t` δ ε";

RunRecord fixture_record();

}  // namespace dpcheck::reports::testing
