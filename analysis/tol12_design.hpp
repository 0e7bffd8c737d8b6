#pragma once
// What TOL12 would make a variant work (issue 20, item 3): in the flight arithmetic T, the
// TOL12 word whose measured lambda (the memo's worst case U3 = V3 = 0, the variant's own
// decisions, properties::measure_lambda) lies closest to lambda_ideal. Design information
// for a review board, at the memo's point only: through TNB_CL other attitudes differ.
#include <string>

#include "properties/sensitivity.hpp"
#include "variants/variant.hpp"

namespace dpcheck::analysis {

struct Tol12Design {
  bool found = false;
  std::string note;     ///< why not found
  std::string word;     ///< X'40FFFFD4'
  std::string decimal;  ///< its exact value
  double lambda_deg_s = 0;
  double excess = 0;     ///< lambda / lambda_ideal - 1 at that word
  long long steps = 0;   ///< the word less the reference TOL12's word, in last-digit units
  int measurements = 0;  ///< lambda measurements the search took
};

/// The word w of T (hfp32 or hfp64) minimising |lambda(w) / lambda_ideal - 1|, found by
/// bracketing from the reference word (doubling steps) and bisection: lambda falls as TOL12
/// rises. The thread's flight::Policy applies. delta, tol12, interval: exact decimals.
template <class T>
Tol12Design closest_tol12(const variants::Entry& e, const std::string& delta,
                          const std::string& tol12, const std::string& interval,
                          const properties::Mp& lambda_ideal_deg_s);

}  // namespace dpcheck::analysis
