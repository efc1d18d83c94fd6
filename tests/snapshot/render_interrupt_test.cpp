// An interrupted `intent render` leaves only complete frames: SIGINT arrives while frames
// (and the video) are being written; afterwards no temporary file is left in the output
// folders and every frame there decodes completely. Then --resume finishes the shot.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "engine/media/image.hpp"
#include "tests/app/run_intent.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;

TEST(RenderInterrupt, SigintLeavesOnlyCompleteFramesAndResumeFinishes) {
  const fs::path dir = fs::temp_directory_path() / ("intent_interrupt_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path frames = dir / "frames";
  const std::string script =
      (fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks" / "glasses_on_head.yaml").string();
  const std::vector<std::string> args = {
      "render", script,   "-o",          frames.string(),
      "--size", "160x90", "--synthetic", "2",
      "--fps",  "12",     "--video",     (dir / "shot.mp4").string(),
      "-q"};
  const std::string binary = testing::intentBinary().string();
  const pid_t child = fork();
  if (child == 0) {
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  // Interrupt once a few frames are on disk (24 in all), while more are being written.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(25);
  auto count = [&] {
    size_t n = 0;
    if (fs::exists(frames))
      for (const auto& e : fs::directory_iterator(frames)) n += e.path().extension() == ".png";
    return n;
  };
  while (count() < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_GE(count(), 3u) << "the render wrote no frames in time";
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT)
      << "the render finished before the interrupt (status " << status << ")";
  size_t complete = 0;
  for (const fs::path& folder : {dir, frames})
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.is_directory()) continue;
      const std::string name = entry.path().filename().string();
      EXPECT_EQ(name.find(".tmp-"), std::string::npos) << "temporary left: " << name;
      EXPECT_NE(name, "shot.mp4") << "an unfinished video appeared";
      if (entry.path().extension() == ".png") {
        EXPECT_TRUE(engine::isCompleteImage(entry.path(), 160, 90)) << name;
        ++complete;
      }
    }
  EXPECT_LT(complete, 24u);
  // --resume renders the rest.
  const auto resumed =
      testing::runIntent({"render", script, "-o", frames.string(), "--size", "160x90",
                          "--synthetic", "2", "--fps", "12", "--resume"});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("kept " + std::to_string(complete) + " complete frame"),
            std::string::npos)
      << resumed.out;
  EXPECT_EQ(count(), 24u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace intent::app
