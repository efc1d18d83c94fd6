// Console and progress bar: what appears on a terminal, and that nothing extra appears
// when stderr is not one or with --quiet.
#include "app/console.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace intent::app {
namespace {

TEST(Progress, FormatsBarCountsAndTimeLeft) {
  // 12 of 48 after 6 s: a quarter of 30 cells (7 full), 0.5 s per frame, 36 left = 18 s.
  EXPECT_EQ(Progress::format("render", 12, 48, 6.0),
            "render [#######.......................] 12/48  0:18 left");
  // Nothing done yet: time left unknown.
  EXPECT_EQ(Progress::format("render", 0, 10, 1.0),
            "render [..............................] 0/10  --:-- left");
  // Done: the total time instead.
  EXPECT_EQ(Progress::format("plan", 5, 5, 75.0),
            "plan [##############################] 5/5  1:15 total");
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(Progress::formatDuration(0), "0:00");
  EXPECT_EQ(Progress::formatDuration(59.4), "0:59");
  EXPECT_EQ(Progress::formatDuration(3723), "1:02:03");
  EXPECT_EQ(Progress::formatDuration(-1), "--:--");
}

TEST(Progress, DrawsOnATerminal) {
  std::ostringstream out, err;
  Console console(out, err, /*interactive=*/true, Verbosity::kNormal);
  {
    Progress progress(console, "render", 3);
    for (int done = 1; done <= 3; ++done) progress.update(done);
    progress.finish();
  }
  EXPECT_NE(err.str().find('\r'), std::string::npos);
  EXPECT_NE(err.str().find("3/3"), std::string::npos);
  EXPECT_EQ(err.str().back(), '\n');
  EXPECT_EQ(out.str(), "");
}

TEST(Progress, DrawsNothingOffATerminalOrWhenQuiet) {
  for (const auto& [interactive, verbosity] : {std::pair{false, Verbosity::kNormal},
                                               {false, Verbosity::kVerbose},
                                               {true, Verbosity::kQuiet}}) {
    std::ostringstream out, err;
    Console console(out, err, interactive, verbosity);
    Progress progress(console, "render", 2);
    progress.update(1);
    progress.update(2);
    progress.finish();
    EXPECT_EQ(err.str(), "");
    EXPECT_EQ(out.str(), "");
  }
}

TEST(Console, VerbosityDecidesWhatIsPrinted) {
  std::ostringstream out, err;
  Console console(out, err, false, Verbosity::kQuiet);
  console.result("result");
  console.detail("detail");
  console.error("error");
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(err.str(), "error\n");

  console.setVerbosity(Verbosity::kVerbose);
  console.result("result");
  console.detail("detail");
  EXPECT_EQ(out.str(), "result\n");
  EXPECT_EQ(err.str(), "error\ndetail\n");
}

TEST(Console, AnErrorClearsAProgressBarFirst) {
  std::ostringstream out, err;
  Console console(out, err, true, Verbosity::kNormal);
  Progress progress(console, "render", 10);
  progress.update(10);  // drawn (a final update is never throttled)
  console.error("boom");
  const std::string text = err.str();
  EXPECT_EQ(text.substr(text.size() - 5), "boom\n");
  EXPECT_NE(text.find("\r          "), std::string::npos);  // the bar was blanked
}

}  // namespace
}  // namespace intent::app
