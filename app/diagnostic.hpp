#pragma once
// User-facing errors in the one format the whole CLI uses:
//   FILE:LINE:COL: error: what is wrong and what would be right
// Lines and columns are 1-based; 0 means "unknown" and is left out of the prefix.

#include <stdexcept>
#include <string>

namespace intent::app {

// Where in an input file something was found.
struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based; 0 = unknown
};

// An error in user input. Thrown while compiling a task script, caught once in main,
// printed as format() and mapped to exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& what);
  const SourceLocation& where() const { return where_; }
  // The full "FILE:LINE:COL: error: ..." line.
  std::string format() const;

 private:
  SourceLocation where_;
};

}  // namespace intent::app
