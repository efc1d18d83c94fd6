// The render farm on a real Slurm: starts a one-node cluster from Debian's packages
// (scripts/render-farm-cluster: munge, slurmctld, slurmd on localhost as root, a minimal
// slurm.conf in a temporary folder), submits the animated glasses shot as a job array of 3
// chunks (scripts/render-farm), waits, and checks that the frames the chunks wrote are
// pixel-identical to one full render. The cluster is stopped whatever happens: by the test's
// guard, and by the cluster script's watcher should this process die. Skips (with the
// reason) when not root or when Slurm is not installed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "engine/media/image.hpp"
#include "tests/app/run_intent.hpp"

namespace intent::farm {
namespace {

namespace fs = std::filesystem;

const fs::path kScripts = fs::path(INTENT_SOURCE_DIR) / "scripts";

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// Runs a shell command, returning its exit status and (in `output`) stdout + stderr.
int shell(const std::string& command, std::string* output = nullptr) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::string text;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) text += buffer;
  const int status = pclose(pipe);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// Stops the cluster when the test ends, whether it passed, failed or threw (by the pid files in
// `dir`, so the folder is removed only after).
struct ClusterGuard {
  fs::path dir, work;
  ~ClusterGuard() {
    shell(quoted(kScripts / "render-farm-cluster") + " stop " + quoted(dir));
    std::error_code ec;
    fs::remove_all(work, ec);
  }
};

TEST(SlurmFarm, ThreeChunkArrayEqualsOneFullRender) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root: the test starts munged, slurmctld and slurmd";
  if (!fs::exists("/usr/sbin/slurmctld") || !fs::exists("/usr/sbin/slurmd") ||
      shell("command -v sbatch") != 0)
    GTEST_SKIP() << "Slurm is not installed (scripts/setup installs slurmctld slurmd "
                    "slurm-client munge)";
  const fs::path work = fs::temp_directory_path() / ("intent_farm_" + std::to_string(getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  ClusterGuard guard{work / "cluster", work};
  std::string log;
  ASSERT_EQ(shell(quoted(kScripts / "render-farm-cluster") + " start " + quoted(guard.dir) +
                      " --watch " + std::to_string(getpid()),
                  &log),
            0)
      << log;

  // 9 frames (0.75 s at 12 frames/s) of the synthetic rehearsal motion, small, in 3 chunks.
  const fs::path task = fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks" / "glasses_on_head.yaml";
  const std::string options = "--size 128x72 --synthetic 0.75 --fps 12";
  const fs::path farm = work / "farm";
  const std::string submit = "SLURM_CONF=" + quoted(guard.dir / "slurm.conf") + " timeout 120 " +
                             quoted(kScripts / "render-farm") + " " + quoted(task) + " -o " +
                             quoted(farm) + " --frames 1-9 --chunks 3 --intent " +
                             quoted(app::testing::intentBinary()) + " --wait -- " + options;
  ASSERT_EQ(shell(submit, &log), 0) << log;

  // Every chunk ran, each on its own range.
  int chunk_logs = 0;
  for (const auto& entry : fs::directory_iterator(farm))
    if (entry.path().filename().string().rfind(".slurm-", 0) == 0) {
      ++chunk_logs;
      const std::string text = app::testing::readWholeFile(entry.path());
      EXPECT_NE(text.find("frames "), std::string::npos) << text;
    }
  EXPECT_EQ(chunk_logs, 3);

  const fs::path full = work / "full";
  const auto run = app::testing::runIntent({"render", task.string(), "-o", full.string(), "--size",
                                            "128x72", "--synthetic", "0.75", "--fps", "12"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (int f = 1; f <= 9; ++f) {
    char name[64];
    std::snprintf(name, sizeof name, "glasses_on_head.%04d.png", f);
    ASSERT_TRUE(fs::exists(farm / name)) << name << " was not rendered by the farm";
    EXPECT_EQ(engine::readImage(farm / name).rgb, engine::readImage(full / name).rgb) << name;
  }
}

}  // namespace
}  // namespace intent::farm
