// A planner file that breaks the layering rule on purpose: tests/CMakeLists.txt runs
// cmake/check_layering.cmake on this folder and expects both lines below to be reported.
#include "engine/render/renderer.hpp"
#include <fstream>
