#pragma once
// Progress of the long steps of a verify run, on stderr: a live bar on a terminal, plain
// lines otherwise (CI logs), nothing with -q. Never on stdout, which carries results.
#include <chrono>
#include <iosfwd>
#include <string>

namespace dpcheck::verify {

class Progress {
 public:
  enum class Mode { quiet, lines, bar };
  /// Mode::bar when err is a terminal, else lines; quiet overrides both.
  static Mode detect(bool quiet);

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
  static std::string bar_line(const std::string& step, int done, int total,
                              const std::string& what);

 private:
  void draw(const std::string& what);

  std::ostream& err_;
  Mode mode_;
  std::string step_;
  int total_ = 0;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
  bool open_ = false;
};

}  // namespace dpcheck::verify
