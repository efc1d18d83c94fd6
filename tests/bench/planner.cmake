# bench_planner: RPP beside OMPL's RRT-Connect on the issue-5 problems (20 seeds each).
add_executable(bench_planner ${CMAKE_CURRENT_LIST_DIR}/bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE intent_planner)
