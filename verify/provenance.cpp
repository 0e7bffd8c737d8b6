#include "verify/provenance.hpp"

#include <fmt/core.h>
#include <gmp.h>
#include <mpfr.h>
#include <openssl/crypto.h>

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "oracle/oracle.hpp"

namespace dpcheck::verify {

BuildInfo build_info() {
  BuildInfo b;
  b.tool_version = DPCHECK_VERSION;
  b.git_commit = build::kGitCommit;
  b.git_dirty = build::kGitDirty;
  b.compiler = DPCHECK_COMPILER;
  b.compiler_flags = DPCHECK_COMPILER_FLAGS;
  b.build_type = DPCHECK_BUILD_TYPE;
  b.libraries["Eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." +
                         std::to_string(EIGEN_MAJOR_VERSION) + "." +
                         std::to_string(EIGEN_MINOR_VERSION);
  b.libraries["Boost"] = std::to_string(BOOST_VERSION / 100000) + "." +
                         std::to_string(BOOST_VERSION / 100 % 1000) + "." +
                         std::to_string(BOOST_VERSION % 100);
  // The MPFR and GMP actually loaded, which may differ from the headers built against.
  b.libraries["MPFR"] = mpfr_get_version();
  b.libraries["GMP"] = gmp_version;
  b.libraries["Arb"] = oracle::ball_library_version();
  b.libraries["rapidcheck"] = DPCHECK_RAPIDCHECK_VERSION;
  b.libraries["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                 std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                 std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  b.libraries["CLI11"] = CLI11_VERSION;
  b.libraries["OpenSSL"] = OpenSSL_version(OPENSSL_VERSION_STRING);
  b.libraries["fmt"] = std::to_string(FMT_VERSION / 10000) + "." +
                       std::to_string(FMT_VERSION / 100 % 100) + "." +
                       std::to_string(FMT_VERSION % 100);
  return b;
}

std::string run_date_utc() {
  std::time_t t = 0;
  if (const char* sde = std::getenv("SOURCE_DATE_EPOCH")) {
    const std::string s(sde);
    if (s.empty() || s.size() > 15 || s.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument(
          "SOURCE_DATE_EPOCH: '" + s +
          "' is not accepted; accepted: seconds since 1970 as a non-negative integer");
    t = static_cast<std::time_t>(std::stoll(s));
  } else {
    t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  }
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

}  // namespace dpcheck::verify
