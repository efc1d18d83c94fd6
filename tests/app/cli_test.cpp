// The `intent` command as a user runs it: help, version, exit statuses, quiet/verbose, and
// that invalid input creates nothing. Runs the real executable (see run_intent.hpp).
#include "app/cli.hpp"

#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/app/run_intent.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
using testing::firstLine;
using testing::runIntent;
using testing::ScratchFolder;

const fs::path kScripts = fs::path(INTENT_TEST_DIR) / "app" / "scripts";
const std::string kSketch = (kScripts / "sketch.yaml").string();

TEST(Cli, ParsesFrameRanges) {
  ASSERT_TRUE(parseFrameRange("1-48"));
  EXPECT_EQ(parseFrameRange("1-48")->first, 1);
  EXPECT_EQ(parseFrameRange("1-48")->last, 48);
  EXPECT_EQ(parseFrameRange("7")->first, 7);
  EXPECT_EQ(parseFrameRange("7")->last, 7);
  for (const char* bad : {"", "0-3", "5-2", "a-b", "1-", "-3", "1-2-3", "1.5", "1-2000000"})
    EXPECT_FALSE(parseFrameRange(bad)) << bad;
}

TEST(Cli, ParsesImageSizes) {
  EXPECT_EQ(parseImageSize("1280x720"), (std::pair{1280, 720}));
  EXPECT_EQ(parseImageSize("64X48"), (std::pair{64, 48}));
  for (const char* bad : {"", "1280", "x720", "10x10", "1280x", "99999x100", "12.5x100"})
    EXPECT_FALSE(parseImageSize(bad)) << bad;
}

TEST(Cli, VersionAndHelp) {
  auto result = runIntent({"--version"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out, std::string("intent ") + INTENT_VERSION + "\n");
  result = runIntent({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("check"), std::string::npos);
  EXPECT_NE(result.out.find("render"), std::string::npos);
  for (const char* command : {"check", "render"}) {
    result = runIntent({command, "--help"});
    EXPECT_EQ(result.exit_code, 0);
    EXPECT_EQ(result.out.rfind(std::string("usage: intent ") + command, 0), 0u) << result.out;
    EXPECT_EQ(runIntent({"help", command}).out, result.out);
  }
}

TEST(Cli, UsageErrorsExitTwoWithOneClearLine) {
  auto result = runIntent({});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(firstLine(result.err), "intent: error: no command given");
  result = runIntent({"rendr", kSketch});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(firstLine(result.err),
            "intent: error: unknown command 'rendr' (did you mean 'render'?); commands: check, "
            "plan, render, export, grasps (see 'intent --help')");
  result = runIntent({"check"});
  EXPECT_EQ(result.exit_code, 2);
  result = runIntent({"check", kSketch, "--frames", "1-2"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(
      firstLine(result.err),
      "intent: error: unknown option '--frames' for 'intent check'; see 'intent check --help'");
  result = runIntent({"render", kSketch, "-o", "x", "--frame", "1-2"});
  EXPECT_EQ(firstLine(result.err),
            "intent: error: unknown option '--frame' for 'intent render' (did you mean "
            "'--frames'?); see 'intent render --help'");
  // plan is offered, with its own help.
  result = runIntent({"plan", "--help"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("usage: intent plan TASK.yaml"), std::string::npos);
}

TEST(Cli, CheckSucceedsQuietlyOrVerbosely) {
  auto result = runIntent({"check", kSketch});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out, kSketch + ": ok: 1 prop, 2 actors, 1 object, 1 site, 1 task\n");
  EXPECT_EQ(result.err, "");
  result = runIntent({"check", "--quiet", kSketch});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(result.err, "");
  result = runIntent({"-v", "check", kSketch});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.err.find("task 1: put glasses on head"), std::string::npos);
}

TEST(Cli, MissingScriptIsInvalidInput) {
  const auto result = runIntent({"check", "no/such/script.yaml"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "no/such/script.yaml: error: no such task script\n");
}

TEST(Cli, RenderRejectsBadOptionsBeforeCreatingAnything) {
  ScratchFolder scratch("cli-render");
  const fs::path out = scratch.path() / "frames";
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--frames", "5-2"},
                                                {"--frames", "0"},
                                                {"--size", "10x10"},
                                                {"--size", "wide"},
                                                {"--fps", "0"},
                                                {"--fps", "24.5"}}) {
    std::vector<std::string> args = {"render", kSketch, "-o", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto result = runIntent(args);
    EXPECT_EQ(result.exit_code, 2) << extra[0] << " " << extra[1];
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_EQ(runIntent({"render", kSketch}).exit_code, 2);  // no -o
  // -o naming an existing file.
  std::ofstream(scratch.path() / "file").put('x');
  const auto result = runIntent({"render", kSketch, "-o", (scratch.path() / "file").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("exists and is not a folder"), std::string::npos);
}

TEST(Cli, RenderWritesFramesOrSaysItCannotRunHere) {
  ScratchFolder scratch("cli-render-ok");
  const fs::path out = scratch.path() / "frames";
  const auto result =
      runIntent({"render", kSketch, "-o", out.string(), "--frames", "1-2", "--size", "64x48",
                 "--rest"});
  if (result.exit_code == 3) {
    EXPECT_EQ(firstLine(result.err).rfind("intent: error: cannot run here: ", 0), 0u);
    GTEST_SKIP() << "no renderer here: " << result.err;
  }
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(out / "glasses_on_head.0001.png"));
  EXPECT_TRUE(fs::exists(out / "glasses_on_head.0002.png"));
  EXPECT_FALSE(fs::exists(out / "glasses_on_head.0003.png"));
  // Not a terminal: no progress bar.
  EXPECT_EQ(result.err.find('\r'), std::string::npos);
}

TEST(Cli, RenderDrawsAProgressBarOnATerminal) {
  // Run intent on a pseudo-terminal: stderr is a TTY, so the bar is drawn in place.
  ScratchFolder scratch("cli-render-tty");
  const std::string binary = testing::intentBinary().string();
  const std::string out = (scratch.path() / "frames").string();
  int terminal = -1;
  const pid_t child = forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(binary.c_str(), binary.c_str(), "render", kSketch.c_str(), "-o", out.c_str(), "--frames",
          "1-2", "--size", "64x48", "--rest", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::string printed;
  char buffer[4096];
  for (ssize_t n; (n = read(terminal, buffer, sizeof buffer)) > 0;)
    printed.append(buffer, static_cast<size_t>(n));
  close(terminal);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 3) GTEST_SKIP() << "no renderer here: " << printed;
  ASSERT_EQ(WEXITSTATUS(status), 0) << printed;
  EXPECT_NE(printed.find("\rrender ["), std::string::npos) << printed;
  EXPECT_NE(printed.find("] 2/2"), std::string::npos) << printed;
  EXPECT_NE(printed.find("intent: wrote 2 frames"), std::string::npos) << printed;

  // --quiet on the same terminal: no bar, no summary.
  const pid_t quiet = forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(quiet, 0);
  if (quiet == 0) {
    execl(binary.c_str(), binary.c_str(), "render", "-q", kSketch.c_str(), "-o", out.c_str(),
          "--size", "64x48", "--rest", static_cast<char*>(nullptr));
    _exit(127);
  }
  printed.clear();
  for (ssize_t n; (n = read(terminal, buffer, sizeof buffer)) > 0;)
    printed.append(buffer, static_cast<size_t>(n));
  close(terminal);
  ASSERT_EQ(waitpid(quiet, &status, 0), quiet);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(printed, "");
}

}  // namespace
}  // namespace intent::app
