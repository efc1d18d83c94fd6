#pragma once
// Where Intent's read-only data (shaders/, assets/) lives at run time, so an installed binary
// (`cmake --install`, the .deb) works from any folder as well as one in its build tree.

#include <filesystem>

namespace intent::engine {

// The data root, first of: $INTENT_DATA_DIR; <executable's folder>/../share/intent when it holds
// shaders/ (an installed tree: bin/intent beside share/intent); the source tree the binary was
// built from (INTENT_SOURCE_DIR). Never fails; a wrong root shows up as a missing shader file.
std::filesystem::path dataDirectory();

}  // namespace intent::engine
