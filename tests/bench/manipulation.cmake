# bench_manipulation: the manipulation planner on every shipped scenario x seeds (issue 10):
# success or the failed stage, planning time by stage, regrasps, collision checks, IK calls.
add_executable(bench_manipulation ${CMAKE_CURRENT_LIST_DIR}/bench_manipulation.cpp)
target_link_libraries(bench_manipulation PRIVATE intent_app)
target_compile_definitions(bench_manipulation PRIVATE INTENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
