// An engine file that breaks the layering rule on purpose (see planner/bad_include.cpp).
#include "planner/manipulation/plan.hpp"
