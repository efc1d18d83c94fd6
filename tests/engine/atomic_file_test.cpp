// Atomic writes: the target holds either its old or its new bytes, never a temporary.
#include "engine/media/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <fstream>
#include <sstream>
#include <thread>

namespace intent::engine {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("intent-atomic-" + std::to_string(getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  static std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  size_t entries() const {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator(folder_), fs::directory_iterator()));
  }
  fs::path folder_;
};

TEST_F(AtomicFileTest, WritesANewFileAndLeavesNoTemporary) {
  writeFileAtomically(folder_ / "frame.0001.png", "pixels");
  EXPECT_EQ(read(folder_ / "frame.0001.png"), "pixels");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, ReplacesAnExistingFile) {
  writeFileAtomically(folder_ / "plan.json", "old");
  writeFileAtomically(folder_ / "plan.json", std::string(100000, 'n'));
  EXPECT_EQ(read(folder_ / "plan.json"), std::string(100000, 'n'));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, WritesEmptyAndBinaryContent) {
  writeFileAtomically(folder_ / "empty", "");
  EXPECT_TRUE(fs::exists(folder_ / "empty"));
  EXPECT_EQ(fs::file_size(folder_ / "empty"), 0u);
  const std::string binary("a\0b\xff", 4);
  writeFileAtomically(folder_ / "bin", binary);
  EXPECT_EQ(read(folder_ / "bin"), binary);
}

TEST_F(AtomicFileTest, FailsCleanlyWhenTheFolderIsMissing) {
  EXPECT_THROW(writeFileAtomically(folder_ / "missing" / "x.png", "data"), fs::filesystem_error);
  EXPECT_FALSE(fs::exists(folder_ / "missing"));
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFileTest, FailedRenameKeepsTheOldTargetAndRemovesTheTemporary) {
  // A folder cannot be replaced by a file: the rename fails after the data is written.
  fs::create_directories(folder_ / "occupied");
  EXPECT_THROW(writeFileAtomically(folder_ / "occupied", "data"), fs::filesystem_error);
  EXPECT_TRUE(fs::is_directory(folder_ / "occupied"));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, ConcurrentWritersToDifferentFiles) {
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 25; ++i)
        writeFileAtomically(folder_ / ("f" + std::to_string(t * 100 + i)), std::to_string(i));
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(entries(), 100u);
  EXPECT_EQ(read(folder_ / "f307"), "7");
}

TEST_F(AtomicFileTest, AnInterruptedWriteLeavesNoFileBehind) {
  // A child starts a large write on a thread and interrupts itself (SIGINT) as soon as the
  // temporary appears: the handler must remove it, and the target must never appear.
  const fs::path folder = folder_;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    removeTemporariesOnInterrupt();
    std::thread writer(
        [&] { writeFileAtomically(folder / "big.bin", std::string(64 << 20, 'x')); });
    while (fs::is_empty(folder)) std::this_thread::yield();
    if (fs::exists(folder / "big.bin")) _exit(0);  // the write won the race: inconclusive
    std::raise(SIGINT);
    _exit(1);  // not reached: the handler ends the process with SIGINT
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) GTEST_SKIP() << "the write finished first";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_EQ(entries(), 0u) << "a temporary or a partial target was left behind";
}

}  // namespace
}  // namespace intent::engine
