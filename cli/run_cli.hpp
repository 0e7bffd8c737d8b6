#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace dpcheck::cli {

/// The whole dpcheck program. args excludes argv[0]. Returns the exit status: 0 success
/// (including --help and --version, printed to out), 2 bad input (one line on err,
/// nothing on out), 1 when the oracle could not certify a number it needs.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// As above, reading `--input -` from in instead of std::cin.
int run_cli(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
            std::ostream& err);

}  // namespace dpcheck::cli
