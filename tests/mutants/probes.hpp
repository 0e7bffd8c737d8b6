#pragma once
// A fixed set of end-point pairs for telling a mutant from the production variant it
// breaks without the property library: near the STS-1 threshold angle (where decision
// slips show), in and out of the V3 = 0 plane, antiparallel, and the one input where
// U·V equals TOL12 exactly.
#include <array>
#include <string>
#include <vector>

namespace dpcheck::mutants {

struct Probe {
  std::string label;
  double delta;
  std::string tol12;  ///< exact decimal, as variants::make_thresholds takes it
  std::array<double, 3> u;
  std::array<double, 3> v;
};

/// The STS-1 TOL12 (FACTS.md, eq. (4)).
inline constexpr const char* kSts1Tol12 = "0.999997378244306";

/// Every probe, in a fixed order.
std::vector<Probe> probes();

}  // namespace dpcheck::mutants
