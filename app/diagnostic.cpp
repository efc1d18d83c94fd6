#include "app/diagnostic.hpp"

namespace intent::app {

InputError::InputError(SourceLocation where, const std::string& what)
    : std::runtime_error(what), where_(std::move(where)) {}

std::string InputError::format() const {
  std::string out = where_.file.empty() ? std::string("intent") : where_.file;
  if (where_.line > 0) {
    out += ":" + std::to_string(where_.line);
    if (where_.column > 0) out += ":" + std::to_string(where_.column);
  }
  return out + ": error: " + what();
}

}  // namespace intent::app
