# The task-script fuzzer, a project of its own because it needs clang and libFuzzer:
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz && build-fuzz/task_script_fuzz ...
# tests/fuzz/run does both and fuzzes for a bounded time. Everything it compiles (the
# parser's app sources and the engine, whose importer checks assets) is instrumented for
# coverage and built with AddressSanitizer (which includes LeakSanitizer).
cmake_minimum_required(VERSION 3.22)
project(intent_fuzz CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
get_filename_component(INTENT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
add_link_options(-fsanitize=address,undefined)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
include_directories(${INTENT_ROOT})
add_compile_definitions(INTENT_SOURCE_DIR="${INTENT_ROOT}" INTENT_VERSION="fuzz")
add_subdirectory(${INTENT_ROOT}/engine ${CMAKE_BINARY_DIR}/engine)

add_executable(task_script_fuzz
  task_script_fuzz.cpp
  ${INTENT_ROOT}/app/task_script.cpp
  ${INTENT_ROOT}/app/task_script_actors.cpp
  ${INTENT_ROOT}/app/task_script_names.cpp
  ${INTENT_ROOT}/app/task_script_reader.cpp
  ${INTENT_ROOT}/app/task_script_scale.cpp
  ${INTENT_ROOT}/app/task_script_scene.cpp
  ${INTENT_ROOT}/app/task_script_tasks.cpp
  ${INTENT_ROOT}/app/task_script_timing.cpp
  ${INTENT_ROOT}/app/task_script_units.cpp
  ${INTENT_ROOT}/app/grasp_set_reader.cpp
  ${INTENT_ROOT}/app/rig_file.cpp
  # `grasps: auto` is checked to have a hand to generate for (the rig's hand as an effector).
  ${INTENT_ROOT}/app/rig_effector.cpp
  ${INTENT_ROOT}/app/yaml_document.cpp
  ${INTENT_ROOT}/planner/manipulation/grasp.cpp
  ${INTENT_ROOT}/app/asset_check.cpp
  ${INTENT_ROOT}/app/model_cache.cpp
  ${INTENT_ROOT}/app/did_you_mean.cpp
  ${INTENT_ROOT}/app/diagnostic.cpp
  # The URDF reader (robots are validated by it) and the planner tree it can build.
  ${INTENT_ROOT}/app/urdf.cpp
  ${INTENT_ROOT}/planner/kinematics/kinematic_tree.cpp
  ${INTENT_ROOT}/planner/common/random.cpp
  ${INTENT_ROOT}/planner/common/status.cpp)
target_compile_definitions(task_script_fuzz PRIVATE INTENT_TEST_DIR="${INTENT_ROOT}/tests")
target_link_options(task_script_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(task_script_fuzz PRIVATE intent_engine yaml-cpp PkgConfig::URDFDOM)

# The URDF reader alone (robots in task scripts reach it too, but through many other checks).
add_executable(urdf_fuzz
  urdf_fuzz.cpp
  ${INTENT_ROOT}/app/urdf.cpp
  ${INTENT_ROOT}/app/diagnostic.cpp
  ${INTENT_ROOT}/app/did_you_mean.cpp
  ${INTENT_ROOT}/planner/kinematics/kinematic_tree.cpp
  ${INTENT_ROOT}/planner/common/random.cpp
  ${INTENT_ROOT}/planner/common/status.cpp)
target_link_options(urdf_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(urdf_fuzz PRIVATE Eigen3::Eigen PkgConfig::URDFDOM)

# The grasp-set reader, against the shipped human's rig file and the arm6 robot's gripper.
add_executable(grasp_set_fuzz
  grasp_set_fuzz.cpp
  ${INTENT_ROOT}/app/grasp_set_reader.cpp
  ${INTENT_ROOT}/app/rig_file.cpp
  ${INTENT_ROOT}/app/yaml_document.cpp
  ${INTENT_ROOT}/app/urdf.cpp
  ${INTENT_ROOT}/app/diagnostic.cpp
  ${INTENT_ROOT}/app/did_you_mean.cpp
  ${INTENT_ROOT}/planner/manipulation/grasp.cpp
  ${INTENT_ROOT}/planner/kinematics/kinematic_tree.cpp
  ${INTENT_ROOT}/planner/common/random.cpp
  ${INTENT_ROOT}/planner/common/status.cpp)
target_link_options(grasp_set_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(grasp_set_fuzz PRIVATE Eigen3::Eigen yaml-cpp PkgConfig::URDFDOM)
