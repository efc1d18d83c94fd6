# Tests mirror the source tree: tests/<layer>/<name>_test.cpp tests <layer>/.../<name>.cpp.
# Each test file is its own executable, linked against its layer's library; labels let
# CI pick the unit tests for the sanitizer run (ctest -L unit).
find_package(GTest REQUIRED)
# Unit-labelled test executables that render through Mesa (see intent_add_tests).
set(INTENT_GL_TESTS app_cli_test)
include(GoogleTest)

function(intent_add_tests layer library labels)
  file(GLOB_RECURSE tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  foreach(source ${tests})
    get_filename_component(name ${source} NAME_WE)
    set(target ${layer}_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${library} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE INTENT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    # Tests that make a GL context (directly or through build/intent): under ASan, Mesa's
    # llvmpipe leaks ~100 bytes from a driver module it unloads at exit, which LeakSanitizer
    # cannot attribute or suppress by name. Leak checking is off for them alone; the address
    # and undefined-behaviour checks stay on.
    set(environment "")
    if(INTENT_SANITIZE AND target IN_LIST INTENT_GL_TESTS)
      set(environment "ASAN_OPTIONS=detect_leaks=0")
    endif()
    gtest_discover_tests(${target} TEST_PREFIX "${layer}." PROPERTIES LABELS "${labels}"
                         ENVIRONMENT "${environment}" DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

intent_add_tests(planner intent_planner "unit")
intent_add_tests(engine intent_engine "unit")
intent_add_tests(app intent_app "unit")
# Golden-image (snapshot) tests render through llvmpipe: slow under sanitizers, so their own label.
intent_add_tests(snapshot intent_app "snapshot")
# The render farm on a one-node Slurm cluster it starts itself (root only; skips otherwise).
intent_add_tests(farm intent_app "farm")

if(INTENT_BENCHMARKS)
  add_subdirectory(bench)
endif()
