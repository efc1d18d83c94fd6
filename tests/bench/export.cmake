# bench_export: time to time a plan (planner/motion) and to export a shot baked and sparse
# (.glb), file sizes and key counts, and in the same run the time headless Blender takes to
# import each file (the peer): on the synthetic plan/shot, then on place_glasses planned (the
# shipped task that plans end to end) timed, bound and written as `intent export` does.
add_executable(bench_export ${CMAKE_CURRENT_LIST_DIR}/bench_export.cpp)
target_link_libraries(bench_export PRIVATE intent_app intent_planner intent_engine)
