find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(vj_tests
  test_distance.cpp
  test_vertical_slice.cpp
  test_closed_form.cpp
  test_chapter4_pairs.cpp
  test_p2p2.cpp
  test_exact_vs_grid.cpp
  test_blocked.cpp
  test_invariance.cpp
  test_geometry_file.cpp
  test_cli.cpp
  test_grid_a2.cpp
  test_neck.cpp
  test_joint_library.cpp
  test_reachable.cpp
  test_reach_steps.cpp
  test_synthesis.cpp
  test_synthesis_steps.cpp
  test_dxf.cpp
  test_cad_out.cpp
  test_dxf_curves.cpp
  test_curve_arcs.cpp
  test_wall_index.cpp
  test_x_pruning.cpp
  test_edge_chains.cpp
  test_wall_piece.cpp
  test_arc_walls.cpp
  test_clearance.cpp
  test_sweep.cpp
  test_cspace_slice.cpp
  test_report.cpp
  test_slide.cpp
  test_hostile_input.cpp
  test_harm_nothing.cpp
  test_docs.cpp
  test_clip.cpp
  test_translation.cpp
  test_culled.cpp
  test_play.cpp
  test_cell_superset.cpp
  test_dycors.cpp
  test_load_relative_radii.cpp
  test_load_share.cpp
  test_tolerance.cpp
  test_friction.cpp
  test_shapes.cpp
  test_shape_loads.cpp
  test_shape_specs.cpp
  test_shapes_vs_grid.cpp
  test_convex_pieces.cpp)
target_link_libraries(vj_tests PRIVATE vj_synth vj_cspace GTest::gtest_main)
target_compile_definitions(vj_tests PRIVATE
  VJ_BINARY="$<TARGET_FILE:vjsynth>"
  VJ_WORLDS="${CMAKE_CURRENT_SOURCE_DIR}/worlds"
  VJ_SPECS="${CMAKE_SOURCE_DIR}/specs"
  VJ_DXF_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/dxf_corpus")
add_dependencies(vj_tests vjsynth)
gtest_discover_tests(vj_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# A sweep sharded under GNU parallel and merged equals the unsharded one (issue 5).
add_test(NAME SweepShardsUnderGnuParallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_shards.sh $<TARGET_FILE:vjsynth> ${CMAKE_SOURCE_DIR}/specs)

# The comparison report loads in headless Chromium with no network and shows its figures (issue 5).
add_test(NAME ReportInHeadlessChromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_in_chromium.sh $<TARGET_FILE:vjsynth> ${CMAKE_SOURCE_DIR}/specs)
set_tests_properties(ReportInHeadlessChromium PROPERTIES TIMEOUT 300)

# Every #include goes down the layers, and the check names an upward one (issue 25, item 5).
add_test(NAME LayersInEveryInclude COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_check.sh ${CMAKE_SOURCE_DIR})

# `vjsynth animate` plays in headless Chromium: frames one at a time, the peak frame eval's pose (issue 25).
add_test(NAME AnimationInHeadlessChromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/animation_in_chromium.sh $<TARGET_FILE:vjsynth>)
set_tests_properties(AnimationInHeadlessChromium PROPERTIES TIMEOUT 300)

# The seeded mutation fuzzer of the readers (issue 11; README, "Fuzzing"): a short run here.
add_executable(vj_fuzz fuzz/fuzz_readers.cpp)
target_link_libraries(vj_fuzz PRIVATE vj_synth)
add_test(NAME FuzzReadersShort COMMAND vj_fuzz --iterations 4000 --seed 1 --dxf-corpus ${CMAKE_CURRENT_SOURCE_DIR}/dxf_corpus ${CMAKE_SOURCE_DIR}/specs
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The exported DXF passes ezdxf's audit with nothing to repair (issue 13, item 4).
add_test(NAME DxfAuditInEzdxf COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dxf_audit.py $<TARGET_FILE:vjsynth>)
