# bench_grasps: every grasp assignment at the initial pose of the shipped glasses_on_head and
# chess_box scenes (issue 9), built through app/planning_world; one thread and two threads.
add_executable(bench_grasps ${CMAKE_CURRENT_LIST_DIR}/bench_grasps.cpp)
target_link_libraries(bench_grasps PRIVATE intent_app)
target_compile_definitions(bench_grasps PRIVATE INTENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
