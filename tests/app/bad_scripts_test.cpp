// The bad-script corpus: every tests/app/bad_scripts/*.yaml states, on its first line
// ("# expect: ..."), the exact first error line `intent check` must print. Each must exit 2,
// print nothing on stdout, and `intent render` must create nothing for it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tests/app/run_intent.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
using testing::firstLine;
using testing::readWholeFile;
using testing::runIntent;

const fs::path kCorpus = fs::path(INTENT_TEST_DIR) / "app" / "bad_scripts";
const std::string kExpectPrefix = "# expect: ";

std::vector<fs::path> corpus() {
  std::vector<fs::path> scripts;
  for (const auto& entry : fs::directory_iterator(kCorpus))
    if (entry.path().extension() == ".yaml") scripts.push_back(entry.path());
  std::sort(scripts.begin(), scripts.end());
  return scripts;
}

TEST(BadScripts, CorpusHasAtLeastThirtyScripts) {
  EXPECT_GE(corpus().size(), 30u);
}

TEST(BadScripts, CheckPrintsTheExpectedFirstErrorAndExitsTwo) {
  for (const fs::path& script : corpus()) {
    SCOPED_TRACE(script.filename().string());
    const std::string header = firstLine(readWholeFile(script));
    ASSERT_EQ(header.rfind(kExpectPrefix, 0), 0u) << "first line must be '# expect: ...'";
    const std::string expected = header.substr(kExpectPrefix.size());
    const auto result = runIntent({"check", script.filename().string()}, kCorpus);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_EQ(firstLine(result.err), expected);
    EXPECT_EQ(result.out, "");
  }
}

TEST(BadScripts, RenderCreatesNothing) {
  testing::ScratchFolder scratch("bad-render");
  for (const fs::path& script : corpus()) {
    SCOPED_TRACE(script.filename().string());
    const fs::path output = scratch.path() / script.stem();
    const auto result =
        runIntent({"render", script.filename().string(), "-o", output.string()}, kCorpus);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_FALSE(fs::exists(output));
  }
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

}  // namespace
}  // namespace intent::app
