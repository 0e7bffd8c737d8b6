#include "xml_check.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace dpcheck::reports::testing {

CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

bool have_program(const std::string& program) {
  return run_command("command -v " + shell_quote(program) + " >/dev/null").exit_code == 0;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "dpcheck-reports-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

namespace {
std::string lint(const std::string& xml, const std::string& extra_args) {
  if (!have_program("xmllint")) return "";
  TempDir dir;
  const auto file = dir.path() / "doc.xml";
  std::ofstream(file, std::ios::binary) << xml;
  const auto r = run_command("xmllint --noout " + extra_args + " " + shell_quote(file.string()));
  return r.exit_code == 0 ? "" : r.output;
}
}  // namespace

std::string xml_wellformed_error(const std::string& xml) { return lint(xml, ""); }

std::string xml_schema_error(const std::string& xml, const std::filesystem::path& schema) {
  return lint(xml, "--schema " + shell_quote(schema.string()));
}

}  // namespace dpcheck::reports::testing
