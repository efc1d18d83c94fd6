# bench_render: frames per second at 1280x720 for a ~50k-triangle shadowed reference scene,
# split into draw, read-back and PNG encode; stb_image_write beside libspng as the peer; and
# whole shots end to end (glasses task, preview/final PNGs and video) beside Blender Workbench.
add_executable(bench_render ${CMAKE_CURRENT_LIST_DIR}/bench_render.cpp)
target_link_libraries(bench_render PRIVATE intent_app)
