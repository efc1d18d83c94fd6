# app/: the `intent` command. The only layer that parses task scripts (yaml-cpp)
# and URDF, reads argv, prints, and maps statuses to exit codes.
file(GLOB_RECURSE INTENT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER INTENT_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
find_package(yaml-cpp REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# SHA-256 of the grasp cache's keys (app/auto_grasps.cpp); Debian libssl-dev.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

add_library(intent_app STATIC ${INTENT_APP_SOURCES})
target_link_libraries(intent_app PUBLIC intent_planner intent_engine yaml-cpp PkgConfig::URDFDOM
                      OpenSSL::Crypto)

add_executable(intent main.cpp)
target_link_libraries(intent PRIVATE intent_app)
