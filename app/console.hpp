#pragma once
// What the `intent` command prints, and where: results on stdout, errors and progress on
// stderr. Progress bars appear only when stderr is a terminal and --quiet is not given.

#include <chrono>
#include <iosfwd>
#include <string>

namespace intent::app {

// How much the command says.
enum class Verbosity { kQuiet, kNormal, kVerbose };

// The command's output channels. Owned by the command for its whole run; single-threaded
// (progress callbacks must be called from one thread at a time).
class Console {
 public:
  // `interactive`: stderr is a terminal (progress bars may be drawn there).
  Console(std::ostream& out, std::ostream& err, bool interactive, Verbosity verbosity);
  // A console on the process's stdout/stderr, interactive when stderr is a TTY.
  static Console forProcess(Verbosity verbosity);

  Verbosity verbosity() const { return verbosity_; }
  void setVerbosity(Verbosity verbosity) { verbosity_ = verbosity; }
  // True when progress bars are drawn (a terminal, and not --quiet).
  bool showsProgress() const { return interactive_ && verbosity_ != Verbosity::kQuiet; }

  // A result line on stdout (left out with --quiet).
  void result(const std::string& line);
  // A detail line on stderr, only with --verbose.
  void detail(const std::string& line);
  // An error line on stderr, always printed.
  void error(const std::string& line);

  // The raw stderr stream, for the progress bar.
  std::ostream& progressStream() { return err_; }
  // Erases a progress bar drawn on the current line before other output.
  void clearProgressLine();
  // Records that a progress bar occupies the current stderr line.
  void setProgressLineWidth(size_t width) { progress_width_ = width; }

 private:
  std::ostream& out_;
  std::ostream& err_;
  bool interactive_;
  Verbosity verbosity_;
  size_t progress_width_ = 0;  // characters of the bar now on screen; 0 = none
};

// A progress bar for one stage ("render", "plan: object path"): label, bar, counts and the
// estimated time left, redrawn in place at most 10 times a second. Draws nothing unless the
// console shows progress. Not thread-safe; owned by the stage that reports.
class Progress {
 public:
  Progress(Console& console, std::string label, int total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Reports `done` of `total` units finished.
  void update(int done);
  // Draws the final state and ends the line.
  void finish();
  // Also shows the mean rate, "12.3 frames/s", after the counts (unit "frames").
  void showRate(std::string unit) { rate_unit_ = std::move(unit); }

  // The bar as it is drawn for `done` of `total` after `elapsed_s` seconds (for tests).
  static std::string format(const std::string& label, int done, int total, double elapsed_s);
  // "0:07", "1:02:03", or "--:--" when unknown (negative).
  static std::string formatDuration(double seconds);

 private:
  void draw(int done);

  Console& console_;
  std::string label_;
  int total_;
  int done_ = 0;
  int drawn_ = -1;  // the count last drawn; -1 = none yet
  bool finished_ = false;
  std::string rate_unit_;  // empty = no rate shown
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace intent::app
