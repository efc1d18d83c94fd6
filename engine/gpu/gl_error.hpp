#pragma once
// Errors from the GPU layer (context creation, shader compilation, framebuffers).

#include <stdexcept>
#include <string>

namespace intent::engine {

// A rendering failure that is not the user's input: no GL context, a shader that does not
// compile, an incomplete framebuffer. The message says what was tried.
class GpuError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws GpuError naming `what` if glGetError() reports an error; clears the error queue.
void checkGl(const char* what);

}  // namespace intent::engine
