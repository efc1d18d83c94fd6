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
  # Line tables only (-g1; it follows the build type's -g on the command line, so it wins): the
  # reports keep their file and line, the build and its links are lighter.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -g1)
  # Under __SANITIZE_ADDRESS__ Eigen switches to its own aligned allocator, while Debian's
  # libompl (built without ASan) uses malloc directly: an Eigen template instantiated in both
  # (ColPivHouseholderQR<MatrixXd>, inside the grasp generator's completeOrthogonalDecomposition)
  # then interposes OMPL's copy, and OMPL frees what ours allocated (ASan "bad-free" in
  # ompl::base::ProjectionMatrix::ComputeRandom). ASan's malloc is 16-byte aligned like glibc's,
  # so keep Eigen's choice the same as in the libraries we link.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()
# LLVM's lld links the ~100 test executables several times faster than GNU ld (scripts/setup
# installs it); without it the default linker is used.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld INTENT_HAVE_LLD)
if(INTENT_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

include_directories(${PROJECT_SOURCE_DIR})

# Where the data directories live at run time (shaders/, assets/): engine::dataDirectory()
# (engine/assets/data_directory.cpp) takes $INTENT_DATA_DIR when set, else <bin>/../share/intent
# when it holds shaders/ (an installed tree), else this source tree (INTENT_SOURCE_DIR, below).
add_compile_definitions(INTENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INTENT_VERSION="${PROJECT_VERSION}")

# The layering rule (planner/ and engine/ never include each other, app/ or YAML; planner/ does no
# I/O): checked on every build, which fails when an include breaks it.
add_custom_target(layering_check ALL
                  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                          ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake
                  COMMENT "Checking the layering rule (cmake/check_layering.cmake)")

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

# Installing: the binary, its shaders and the shipped assets (models, grasp sets, example tasks),
# laid out so that engine::dataDirectory() finds them from bin/intent:
#   cmake --install build --prefix P     ->  P/bin/intent, P/share/intent/{shaders,assets}
install(TARGETS intent RUNTIME DESTINATION bin)
install(DIRECTORY shaders DESTINATION share/intent)
install(DIRECTORY assets DESTINATION share/intent PATTERN src EXCLUDE)
install(FILES README.md DESTINATION share/doc/intent)
install(DIRECTORY docs/ DESTINATION share/doc/intent)

# A Debian package of the same tree: cpack -G DEB --config build/CPackConfig.cmake. The shared
# libraries it links are found by dpkg-shlibdeps; the Mesa drivers it loads at run time (not
# linked) and ffmpeg (video) are named here.
set(CPACK_PACKAGE_NAME intent)
set(CPACK_PACKAGE_VENDOR "Intent")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Task-level animation of arms and hands: write the task, get the motion")
set(CPACK_PACKAGE_CONTACT "Intent developers <intent@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri, libegl-mesa0, ffmpeg")
include(CPack)
