#pragma once
// The analyses stop rather than print a figure the oracle could not certify.
#include <stdexcept>
#include <string>

#include "oracle/certified.hpp"

namespace dpcheck::oracle {

/// c itself when certified; otherwise throws naming `what` and the oracle's note.
inline const Certified& certified(const Certified& c, const char* what) {
  if (!c.certified)
    throw std::runtime_error(std::string("oracle could not certify ") + what + ": " + c.note);
  return c;
}

}  // namespace dpcheck::oracle
