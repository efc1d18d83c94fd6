// Atomic writes: the target holds either its old or its new bytes, never a temporary.
#include "app/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <thread>

namespace intent::app {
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

}  // namespace
}  // namespace intent::app
