// libFuzzer target for the task-script compiler (app/task_script.cpp): any input must either
// compile or fail with app::InputError - no crash, no other exception, no hang, no leak.
// Inputs are compiled as if they were tests/app/bad_scripts/fuzz.yaml, so paths such as
// ../files/box.glb reach real test assets (and through them the asset checks and the
// engine's importer).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "app/task_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 16384) return 0;  // scripts are small; longer inputs only slow the search
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    intent::app::compileTaskScriptText(text, INTENT_TEST_DIR "/app/bad_scripts/fuzz.yaml");
  } catch (const intent::app::InputError& error) {
    // The expected way to reject input; its message must be formattable.
    (void)error.format();
  }
  return 0;
}
