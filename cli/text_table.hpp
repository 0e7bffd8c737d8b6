#pragma once
#include <string>
#include <vector>

namespace dpcheck::cli {

/// Left-aligned columns separated by two spaces, each line prefixed by indent. Cells are
/// ASCII, so byte length is display width. Trailing spaces are trimmed.
std::string format_table(const std::vector<std::vector<std::string>>& rows,
                         const std::string& indent = "");

}  // namespace dpcheck::cli
