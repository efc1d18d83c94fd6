# bench_grasp_generation: grasp sets generated for every shipped prop and effector (issue 14):
# candidates, kept, quality distribution, time, and coverage of the hand-made set.
add_executable(bench_grasp_generation ${CMAKE_CURRENT_LIST_DIR}/bench_grasp_generation.cpp)
target_link_libraries(bench_grasp_generation PRIVATE intent_app)
