# Tests mirror the source tree: tests/<layer>/<name>_test.cpp tests <layer>/.../<name>.cpp.
# Each test file is its own executable, linked against its layer's library; labels let
# CI pick the unit tests for the sanitizer run (ctest -L unit).
find_package(GTest REQUIRED)
# Test executables that make a GL context outside the snapshot label (app_cli_test renders
# through build/intent).
set(INTENT_GL_TESTS app_cli_test)
include(GoogleTest)

# Under the sanitizers, Mesa's llvmpipe leaks a few allocations from a driver module it unloads at
# exit; LeakSanitizer then cannot name the module. Tests that render run with an LD_PRELOAD shim
# (tests/sanitize/no_dlclose.cpp) that makes dlclose a no-op, so the module stays mapped and
# symbolizes, and suppresses leaks by driver library name only. Leak checking stays on: a leak of
# ours still fails (tests/sanitize/leak_canary_test.cpp proves it).
set(INTENT_GL_SANITIZE_ENV "")
if(INTENT_SANITIZE)
  add_library(intent_no_dlclose SHARED sanitize/no_dlclose.cpp)
  target_compile_options(intent_no_dlclose PRIVATE -fno-sanitize=all)
  target_link_options(intent_no_dlclose PRIVATE -fno-sanitize=all)
  set_target_properties(intent_no_dlclose PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  set(INTENT_GL_SANITIZE_ENV "LD_PRELOAD=${CMAKE_BINARY_DIR}/libintent_no_dlclose.so")
  add_executable(sanitize_leak_canary_test sanitize/leak_canary_test.cpp)
  target_link_libraries(sanitize_leak_canary_test PRIVATE intent_engine)
  add_dependencies(sanitize_leak_canary_test intent_no_dlclose)
  add_test(NAME sanitize.leak_of_our_own_fails_despite_gl_suppressions COMMAND sanitize_leak_canary_test)
  set_tests_properties(sanitize.leak_of_our_own_fails_despite_gl_suppressions PROPERTIES
                       LABELS "snapshot" ENVIRONMENT "${INTENT_GL_SANITIZE_ENV}"
                       PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks.*leak_canary_test.cpp")
endif()

function(intent_add_tests layer library labels)
  file(GLOB_RECURSE tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  foreach(source ${tests})
    get_filename_component(name ${source} NAME_WE)
    set(target ${layer}_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${library} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE INTENT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    # Tests that make a GL context (directly or through build/intent) run with the driver shim.
    set(environment "")
    if(INTENT_SANITIZE AND (layer STREQUAL "snapshot" OR target IN_LIST INTENT_GL_TESTS))
      set(environment "${INTENT_GL_SANITIZE_ENV}")
      add_dependencies(${target} intent_no_dlclose)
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
# Exports checked by outside tools (Khronos glTF-Validator on node, headless Blender).
intent_add_tests(export intent_app "export")
# The render farm on a one-node Slurm cluster it starts itself (root only; skips otherwise).
intent_add_tests(farm intent_app "farm")
# The independent plan validator (its own FCL code path) with its self-tests, and the planning
# scenarios that plan a shipped task and re-validate the plan (label scenario: seconds each).
add_library(intent_plan_validator STATIC validation/plan_validator.cpp)
target_link_libraries(intent_plan_validator PUBLIC intent_app)
intent_add_tests(validation intent_plan_validator "unit")
intent_add_tests(scenarios intent_plan_validator "scenario")
# The timed motion of shipped tasks, re-validated (issue 11): app/shot_motion + the validator.
intent_add_tests(motion intent_plan_validator "scenario")

# The layering check holds on the tree, and catches a tree that breaks it.
add_test(NAME build.layering_rule_holds
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
add_test(NAME build.layering_check_catches_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/build/layering_violation -P
                 ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(build.layering_rule_holds build.layering_check_catches_violations PROPERTIES LABELS "unit")
set_tests_properties(build.layering_check_catches_violations PROPERTIES WILL_FAIL TRUE)
add_test(NAME build.layering_check_names_each_violation
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/build/layering_violation -P
                 ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(build.layering_check_names_each_violation PROPERTIES LABELS "unit"
  PASS_REGULAR_EXPRESSION "planner/bad_include.cpp:3: error: planner/ may not include \"engine/.*planner/bad_include.cpp:4: error: planner/ may not include <fstream>.*engine/bad_include.cpp:2: error: engine/ may not include \"planner/")

# Installing and packaging (cmake --install, cpack -G DEB) and rendering with the installed binary.
if(NOT INTENT_SANITIZE)
  add_test(NAME package.install_and_deb_render_the_demo
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/install_and_package_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(package.install_and_deb_render_the_demo PROPERTIES LABELS "package" TIMEOUT 600)
endif()

if(INTENT_BENCHMARKS)
  add_subdirectory(bench)
endif()
