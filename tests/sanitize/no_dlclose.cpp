// LD_PRELOAD shim for the sanitizer runs of tests that render through Mesa (tests/CMakeLists.txt).
// llvmpipe leaks a few allocations from a driver module that it unloads at exit, so LeakSanitizer
// cannot name the module and nothing can be suppressed by name. Here:
// - dlclose does nothing, so the driver's modules stay mapped until exit and symbolize;
// - the leak suppressions name the driver's libraries only: a leak of Intent's own code still
//   fails (tests/sanitize/leak_canary_test.cpp proves it);
// - ASan is told not to insist on coming first in the library list (this shim is preloaded).
// Built without instrumentation, so it can be preloaded into any process a test starts.

extern "C" {

int dlclose(void* /*handle*/) {
  return 0;
}

// Read by LeakSanitizer at start-up (sanitizer/lsan_interface.h).
const char* __lsan_default_suppressions() {
  return "leak:swrast_dri.so\n"
         "leak:libgallium\n"
         "leak:libLLVM\n"
         "leak:libglapi.so\n"
         "leak:libEGL_mesa.so\n";
}

// Read by AddressSanitizer at start-up (sanitizer/asan_interface.h).
const char* __asan_default_options() {
  return "verify_asan_link_order=0";
}
}
