# assets/src: the generators of the shipped assets (docs/assets.md). `make_assets` rebuilds
# the human, chair, robot, props and grasp sets procedurally and writes them with assimp.
# scripts/make-assets builds and runs it.
pkg_check_modules(ASSIMP_GEN REQUIRED IMPORTED_TARGET assimp)
file(GLOB INTENT_ASSET_GEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(make_assets ${INTENT_ASSET_GEN_SOURCES})
target_link_libraries(make_assets PRIVATE Eigen3::Eigen PkgConfig::ASSIMP_GEN intent_planner)

if(INTENT_TESTS)
  # Reproducibility: regenerating into a scratch folder gives the committed bytes.
  add_test(NAME assets.regenerate_matches_committed
           COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:make_assets>
                   -DSOURCE=${PROJECT_SOURCE_DIR}/assets -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/regenerated
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_regenerated.cmake)
  # Label unit, except under the sanitizers: the generator is offline tooling (scripts/make-assets)
  # and regenerating every asset instrumented takes minutes of CI time for no user-facing code.
  if(INTENT_SANITIZE)
    set_tests_properties(assets.regenerate_matches_committed PROPERTIES LABELS "assets")
  else()
    set_tests_properties(assets.regenerate_matches_committed PROPERTIES LABELS "unit")
  endif()

  # The URDF passes urdfdom's own checker.
  find_program(CHECK_URDF check_urdf)
  if(CHECK_URDF)
    add_test(NAME assets.check_urdf COMMAND ${CHECK_URDF} ${PROJECT_SOURCE_DIR}/assets/robots/arm6/arm6.urdf)
    set_tests_properties(assets.check_urdf PROPERTIES LABELS "unit")
  endif()

  # Blender (headless) imports human.glb: an armature with the VRM bones and a skinned mesh.
  # Skipped (exit 77) only where blender is absent; scripts/setup installs it.
  add_test(NAME assets.blender_import_human
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_check.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/blender_check_human.py
                   ${PROJECT_SOURCE_DIR}/assets/human/human.glb)
  set_tests_properties(assets.blender_import_human PROPERTIES LABELS "blender" SKIP_RETURN_CODE 77
                       TIMEOUT 300)
endif()
