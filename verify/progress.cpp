#include "verify/progress.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <ostream>

namespace dpcheck::verify {

Progress::Mode Progress::detect(bool quiet, bool lines_asked) {
  if (quiet) return Mode::quiet;
  if (::isatty(STDERR_FILENO)) return Mode::bar;
  return lines_asked ? Mode::lines : Mode::quiet;
}

Progress::Progress(std::ostream& err, Mode mode) : err_(err), mode_(mode) {}

Progress::~Progress() {
  // A step still open here was cut short by an exception, whose message follows: the bar
  // is cleared, and no "done" line claims that the step finished.
  if (open_ && mode_ == Mode::bar) err_ << "\r\033[K" << std::flush;
}

void Progress::begin(const std::string& step, int total) {
  if (open_) end();
  step_ = step;
  total_ = total;
  done_ = 0;
  reported_tenth_ = 0;
  start_ = std::chrono::steady_clock::now();
  open_ = true;
  if (mode_ == Mode::lines)
    err_ << "dpcheck verify: " << step_ << (total_ > 0 ? " (" + std::to_string(total_) + ")" : "")
         << "\n"
         << std::flush;
  if (mode_ == Mode::bar) draw("");
}

void Progress::tick(const std::string& what) {
  ++done_;
  if (mode_ == Mode::bar) draw(what);
  // A long step in lines mode (running 5 s or more): a line at every tenth, with the time
  // left at the rate so far.
  if (mode_ == Mode::lines && total_ >= 20) {
    const int tenth = static_cast<int>(static_cast<long long>(done_) * 10 / total_);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (tenth > reported_tenth_ && done_ < total_ && s >= 5) {
      reported_tenth_ = tenth;
      err_ << fmt::format("dpcheck verify: {}: {}/{}, {}\n", step_, done_, total_,
                          timing(done_, total_, s))
           << std::flush;
    }
  }
}

void Progress::report(const std::string& what, int done, int total) {
  done_ = done;
  total_ = total;
  if (mode_ == Mode::bar) draw(what);
}

void Progress::end() {
  if (!open_) return;
  open_ = false;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (mode_ == Mode::bar) err_ << "\r\033[K";
  if (mode_ != Mode::quiet)
    err_ << fmt::format("dpcheck verify: {} done in {:.1f} s\n", step_, s) << std::flush;
}

std::string Progress::timing(int done, int total, double elapsed_s) {
  if (elapsed_s < 0) return "";
  std::string s = fmt::format("{:.0f} s", elapsed_s);
  if (done > 0 && total > done)
    s += fmt::format(", ~{:.0f} s left", elapsed_s * (total - done) / done);
  return s;
}

std::string Progress::bar_line(const std::string& step, int done, int total,
                               const std::string& what, double elapsed_s) {
  constexpr int width = 30;
  const int clamped = total > 0 ? std::clamp(done, 0, total) : 0;
  const int filled =
      total > 0 ? static_cast<int>(static_cast<long long>(clamped) * width / total) : width;
  // The bar and the count first: a narrow terminal cuts the names, never the count.
  return "[" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(width - filled), ' ') + "] " + std::to_string(done) +
         "/" + std::to_string(total) +
         (elapsed_s < 0 ? "" : " (" + timing(done, total, elapsed_s) + ")") + " " + step +
         (what.empty() ? "" : ": " + what.substr(0, 40));
}

void Progress::draw(const std::string& what) {
  // One terminal row, never more: a line that wraps would leave a row behind at every
  // redraw, since \r and erase-line act on the cursor's row only.
  winsize ws{};
  const std::size_t columns =
      ::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 ? ws.ws_col : 80;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = bar_line(step_, done_, total_, what, s);
  if (line.size() > columns - 1) line.resize(columns - 1);
  err_ << "\r\033[K" << line << std::flush;
}

}  // namespace dpcheck::verify
