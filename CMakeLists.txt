cmake_minimum_required(VERSION 3.22)
project(intent VERSION 0.1.0 LANGUAGES CXX)

# One build layout for everything: headers are included from the repository root
# ("planner/kinematics/chain.hpp"), executables land at the top of the build tree
# (build/intent, build/bench_*), as DESIGN.md's contracts require.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(INTENT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(INTENT_BENCHMARKS "Build the benchmarks under tests/bench" ON)
option(INTENT_TESTS "Build the tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
if(INTENT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

include_directories(${PROJECT_SOURCE_DIR})

# Where the data directories live at run time (shaders/, assets/). The binary also
# looks beside itself, so a moved build tree still finds them via INTENT_DATA_DIR.
add_compile_definitions(INTENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INTENT_VERSION="${PROJECT_VERSION}")

add_subdirectory(planner)
add_subdirectory(engine)
add_subdirectory(app)
if(INTENT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The asset generators (assets/src): tools that regenerate the committed assets.
if(EXISTS ${PROJECT_SOURCE_DIR}/assets/src/CMakeLists.txt)
  add_subdirectory(assets/src)
endif()
