#pragma once
// Progress of the steps of a verify run, on stderr: on a terminal a live bar with the
// step's elapsed time and, once a unit is done, an estimate of the time left; elsewhere
// nothing unless asked (--progress: plain lines for CI logs, one per step with its own
// elapsed time, and every tenth of a long step with its rate and time left); nothing with
// -q. Never on stdout, which carries results.
#include <chrono>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace dpcheck::verify {

/// Called between the steps of a long analysis: step name, steps done, steps in all.
using AnalysisProgress = std::function<void(std::string_view step, int done, int total)>;

class Progress {
 public:
  enum class Mode { quiet, lines, bar };
  /// Mode::bar when err is a terminal; else lines if asked (--progress), else quiet; quiet
  /// (-q) overrides both.
  static Mode detect(bool quiet, bool lines_asked = false);

  Progress(std::ostream& err, Mode mode);
  /// A step that was not ended (an exception) is not reported as done.
  ~Progress();

  /// A new step with total units of work ("properties", 168).
  void begin(const std::string& step, int total);
  /// One unit done; what names it (a property and variant).
  void tick(const std::string& what);
  /// A sub-step that counts its own work reports where it is: done of total in what. The
  /// bar then shows that sub-step's fraction, so a step made of sub-steps whose sizes are
  /// known only as each starts never has to guess a grand total.
  void report(const std::string& what, int done, int total);
  /// The step is finished.
  void end();

  /// The bar line for a step, done of total, naming what: never wider than the fixed
  /// layout, whatever done and total are (a count past its total shows a full bar).
  static std::string bar_line(const std::string& step, int done, int total, const std::string& what,
                              double elapsed_s = -1);
  /// "12 s", and with done of total "12 s, ~30 s left" (the rate so far), for the bar and
  /// the lines; "" for a negative elapsed time.
  static std::string timing(int done, int total, double elapsed_s);

 private:
  void draw(const std::string& what);

  std::ostream& err_;
  Mode mode_;
  std::string step_;
  int total_ = 0;
  int done_ = 0;
  int reported_tenth_ = 0;  ///< lines mode: the last tenth of the step printed
  std::chrono::steady_clock::time_point start_;
  bool open_ = false;
};

}  // namespace dpcheck::verify
