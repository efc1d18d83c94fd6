#include "app/console.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace intent::app {

Console::Console(std::ostream& out, std::ostream& err, bool interactive, Verbosity verbosity)
    : out_(out), err_(err), interactive_(interactive), verbosity_(verbosity) {}

Console Console::forProcess(Verbosity verbosity) {
  return Console(std::cout, std::cerr, isatty(STDERR_FILENO) == 1, verbosity);
}

void Console::result(const std::string& line) {
  if (verbosity_ == Verbosity::kQuiet) return;
  clearProgressLine();
  out_ << line << '\n' << std::flush;
}

void Console::detail(const std::string& line) {
  if (verbosity_ != Verbosity::kVerbose) return;
  clearProgressLine();
  err_ << line << '\n' << std::flush;
}

void Console::error(const std::string& line) {
  clearProgressLine();
  err_ << line << '\n' << std::flush;
}

void Console::clearProgressLine() {
  if (progress_width_ == 0) return;
  err_ << '\r' << std::string(progress_width_, ' ') << '\r' << std::flush;
  progress_width_ = 0;
}

Progress::Progress(Console& console, std::string label, int total)
    : console_(console),
      label_(std::move(label)),
      total_(std::max(total, 0)),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  // An abandoned bar (an exception mid-stage) is erased so the error prints on a clean line.
  if (!finished_) console_.clearProgressLine();
}

void Progress::update(int done) {
  done_ = std::clamp(done, 0, total_);
  const auto now = std::chrono::steady_clock::now();
  if (done_ < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(done_);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!console_.showsProgress()) return;
  if (drawn_ != done_) draw(done_);
  console_.progressStream() << '\n' << std::flush;
  console_.setProgressLineWidth(0);
}

void Progress::draw(int done) {
  if (!console_.showsProgress()) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = format(label_, done, total_, elapsed);
  if (!rate_unit_.empty() && done > 0 && elapsed > 0) {
    char rate[64];
    std::snprintf(rate, sizeof rate, "  %.1f %s/s", done / elapsed, rate_unit_.c_str());
    line += rate;
  }
  console_.progressStream() << '\r' << line << std::flush;
  drawn_ = done;
  console_.setProgressLineWidth(line.size());
}

std::string Progress::formatDuration(double seconds) {
  if (seconds < 0 || !std::isfinite(seconds)) return "--:--";
  const long total = std::lround(seconds);
  const long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  char text[32];
  if (h > 0)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", h, m, s);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", m, s);
  return text;
}

std::string Progress::format(const std::string& label, int done, int total, double elapsed_s) {
  constexpr int kWidth = 30;
  const double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
  const int filled = static_cast<int>(std::floor(fraction * kWidth));
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(kWidth, '.');
  // Time left from the mean rate so far; unknown before the first unit completes.
  const double left = done > 0 ? elapsed_s / done * (total - done) : -1.0;
  const std::string counts = std::to_string(done) + "/" + std::to_string(total);
  return label + " [" + bar + "] " + counts + "  " +
         (done >= total ? formatDuration(elapsed_s) + " total" : formatDuration(left) + " left");
}

}  // namespace intent::app
