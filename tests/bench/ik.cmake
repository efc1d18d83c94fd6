# bench_ik: the project's IK solvers against KDL and a TRAC-IK-style race of KDL-RR and an
# NLopt SQP solve (benchmark-only dependencies: Debian liborocos-kdl-dev, libnlopt-cxx-dev) on
# the same random reachable poses. See docs/kinematics.md.
pkg_check_modules(OROCOS_KDL IMPORTED_TARGET orocos-kdl)
pkg_check_modules(NLOPT_CXX IMPORTED_TARGET nlopt_cxx)
if(OROCOS_KDL_FOUND AND NLOPT_CXX_FOUND)
  find_package(Threads REQUIRED)
  add_executable(bench_ik ${CMAKE_CURRENT_SOURCE_DIR}/bench_ik.cpp)
  # intent_app for app::parseUrdfFile (the shipped arm6 robot is read from its URDF).
  target_link_libraries(bench_ik PRIVATE intent_app PkgConfig::OROCOS_KDL PkgConfig::NLOPT_CXX
                                         Threads::Threads)
else()
  message(STATUS "bench_ik skipped: orocos-kdl (liborocos-kdl-dev) or nlopt_cxx "
                 "(libnlopt-cxx-dev) not found")
endif()
