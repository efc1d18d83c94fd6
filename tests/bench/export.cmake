# bench_export: time to time a plan (planner/motion) and to export a shot baked and sparse
# (.glb), file sizes and key counts, and in the same run the time headless Blender takes to
# import each file (the peer). Synthetic plan/shot until app::bind lands.
add_executable(bench_export ${CMAKE_CURRENT_LIST_DIR}/bench_export.cpp)
target_link_libraries(bench_export PRIVATE intent_planner intent_engine)
