# planner/: the pure planning library (DESIGN.md). Eigen, FCL and OMPL only:
# no file I/O, no YAML, no GL, no printing. Sources are picked up per sub-folder
# (kinematics/, ik/, collision/, search/, manipulation/, motion/), one concept per file.
file(GLOB_RECURSE INTENT_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
find_package(ompl REQUIRED)

add_library(intent_planner STATIC ${INTENT_PLANNER_SOURCES})
target_link_libraries(intent_planner PUBLIC Eigen3::Eigen PkgConfig::FCL ${OMPL_LIBRARIES})
target_include_directories(intent_planner SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
