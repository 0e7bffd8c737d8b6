#include "cli/pdf_print.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace dpcheck::cli {

namespace fs = std::filesystem;

std::optional<fs::path> find_chromium() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / "chromium";
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

int pdf_page_count(const std::string& pdf) {
  int n = 0;
  for (auto p = pdf.find("/Type"); p != std::string::npos; p = pdf.find("/Type", p + 5)) {
    std::size_t q = p + 5;
    while (q < pdf.size() && (pdf[q] == ' ' || pdf[q] == '\n' || pdf[q] == '\r')) ++q;
    if (pdf.compare(q, 5, "/Page") != 0) continue;
    const char next = q + 5 < pdf.size() ? pdf[q + 5] : ' ';
    const bool name_goes_on = (next >= 'A' && next <= 'Z') || (next >= 'a' && next <= 'z');
    if (!name_goes_on) ++n;  // "/Page", not "/Pages"
  }
  return n;
}

namespace {

std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "(no output)" : last;
}

}  // namespace

int print_pdf(const fs::path& chromium, const fs::path& html, const fs::path& pdf) {
  // A private profile per run: a shared one would carry state, and chromium refuses two
  // instances on one profile.
  std::string tmpl = (fs::temp_directory_path() / "dpcheck-chromium-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr)
    throw std::runtime_error("cannot create a temporary profile");
  const fs::path profile = tmpl, log = profile / "chromium.log";
  std::vector<std::string> args = {chromium.string(),
                                   "--headless",
                                   "--disable-gpu",
                                   "--no-first-run",
                                   "--disable-background-networking",
                                   "--disable-component-update",
                                   "--disable-sync",
                                   "--no-pdf-header-footer",
                                   "--user-data-dir=" + (profile / "profile").string(),
                                   "--print-to-pdf=" + fs::absolute(pdf).string(),
                                   "file://" + fs::absolute(html).string()};
  // Chromium's sandbox cannot start as root (CI runs as root); the page is our own file,
  // without script (its CSP forbids it).
  if (::geteuid() == 0) args.insert(args.begin() + 1, "--no-sandbox");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start chromium (fork failed)");
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      std::error_code ec;
      fs::remove_all(profile, ec);
      throw std::runtime_error("chromium did not finish printing within 300 s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const std::string why = last_line(log);
  std::error_code ec;
  fs::remove_all(profile, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(pdf))
    throw std::runtime_error("chromium failed to print " + html.string() + ": " + why);
  std::ifstream in(pdf, std::ios::binary);
  std::ostringstream data;
  data << in.rdbuf();
  const int pages = pdf_page_count(data.str());
  if (pages == 0) throw std::runtime_error("chromium wrote " + pdf.string() + " without pages");
  return pages;
}

}  // namespace dpcheck::cli
