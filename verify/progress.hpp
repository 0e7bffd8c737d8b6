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
  /// The step is finished.
  void end();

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
