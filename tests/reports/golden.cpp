#include "golden.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace dpcheck::reports::testing {

std::filesystem::path golden_dir() { return DPCHECK_REPORTS_GOLDEN_DIR; }

bool update_golden_mode() {
  const char* v = std::getenv("DPCHECK_UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string compare_golden(const std::string& name, const std::string& actual) {
  const auto path = golden_dir() / name;
  if (update_golden_mode()) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << actual;
    return "updated";
  }
  if (!std::filesystem::exists(path)) {
    return path.string() + " is missing (regenerate with DPCHECK_UPDATE_GOLDEN=1)";
  }
  const std::string expected = read_file(path);
  if (expected == actual) return "";
  // Report the first differing line: a whole-file dump of an HTML report is unreadable.
  std::istringstream e(expected), a(actual);
  std::string le, la;
  for (int line = 1;; ++line) {
    const bool ge = static_cast<bool>(std::getline(e, le));
    const bool ga = static_cast<bool>(std::getline(a, la));
    if (!ge || !ga || le != la) {
      return "first difference at line " + std::to_string(line) +
             "\n  golden: " + (ge ? le : "<end of file>") +
             "\n  actual: " + (ga ? la : "<end of file>");
    }
  }
}

}  // namespace dpcheck::reports::testing
