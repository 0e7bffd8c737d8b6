#pragma once
#include <string>
#include <string_view>

namespace dpcheck::verify {

/// SHA-256 (FIPS 180-4) of data, lower-case hex: the configuration hash in provenance.
std::string sha256_hex(std::string_view data);

}  // namespace dpcheck::verify
