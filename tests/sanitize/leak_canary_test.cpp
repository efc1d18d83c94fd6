// Proof that the GL leak suppressions hide only the driver: this program makes a GL context
// through Mesa (as the snapshot tests do) and then leaks memory of its own. Under the sanitizer
// run with tests/sanitize's shim and suppressions, LeakSanitizer must report it and fail
// (ctest expects LeakSanitizer's report naming this file).
#include <cstdio>
#include <cstring>

#include "engine/gpu/context.hpp"

int main() {
  intent::engine::GlContext context;
  char* leaked = new char[4096];
  std::memset(leaked, 1, 4096);
  std::printf("leaked %p on %s\n", static_cast<void*>(leaked), context.renderer().c_str());
  leaked = nullptr;  // the only pointer is gone: a definite leak
  return 0;
}
