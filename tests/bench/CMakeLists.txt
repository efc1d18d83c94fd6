# Benchmarks: build/bench_<name>, one JSON object per line per result, with the peer's
# figures from the same run. Each benchmark declares itself in its own <name>.cmake file.
file(GLOB INTENT_BENCH_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(file ${INTENT_BENCH_FILES})
  include(${file})
endforeach()
