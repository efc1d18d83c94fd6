#pragma once
// Runs the real `intent` executable for the app tests: it is built beside the test
// executables (the build tree's top), or wherever $INTENT_BINARY points.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace intent::app::testing {

// What a run printed and returned.
struct RunResult {
  int exit_code = -1;  // the exit status; 128 + N when killed by signal N
  std::string out;     // stdout
  std::string err;     // stderr
};

// The intent executable under test.
inline std::filesystem::path intentBinary() {
  if (const char* override_path = std::getenv("INTENT_BINARY")) return override_path;
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / "intent";
}

inline std::string readWholeFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `intent ARGS...` in `cwd` with stdin from /dev/null and stdout/stderr captured (so
// neither is a terminal).
inline RunResult runIntent(const std::vector<std::string>& args,
                           const std::filesystem::path& cwd = std::filesystem::current_path()) {
  const auto scratch =
      std::filesystem::temp_directory_path() / ("intent-run-" + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);
  const auto out_file = scratch / "out.txt", err_file = scratch / "err.txt";
  const std::string binary = intentBinary().string();
  const pid_t child = fork();
  if (child == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(125);
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) _exit(125);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(binary.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  RunResult result;
  int status = 0;
  if (child > 0 && waitpid(child, &status, 0) == child) {
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  result.out = readWholeFile(out_file);
  result.err = readWholeFile(err_file);
  std::filesystem::remove_all(scratch);
  return result;
}

// The first line of `text` (without its newline).
inline std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// A fresh empty folder under the temporary directory, removed by the destructor.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() /
              ("intent-" + tag + "-" + std::to_string(getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace intent::app::testing
