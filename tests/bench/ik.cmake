# bench_ik: the project's IK solvers against KDL (a benchmark-only dependency,
# Debian liborocos-kdl-dev) on the same random reachable poses. See docs/kinematics.md.
pkg_check_modules(OROCOS_KDL IMPORTED_TARGET orocos-kdl)
if(OROCOS_KDL_FOUND)
  add_executable(bench_ik ${CMAKE_CURRENT_SOURCE_DIR}/bench_ik.cpp)
  # intent_app for app::parseUrdfFile (the shipped arm6 robot is read from its URDF).
  target_link_libraries(bench_ik PRIVATE intent_app PkgConfig::OROCOS_KDL)
else()
  message(STATUS "bench_ik skipped: orocos-kdl (liborocos-kdl-dev) not found")
endif()
