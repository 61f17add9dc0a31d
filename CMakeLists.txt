cmake_minimum_required(VERSION 3.18)
project(vjsynth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# Every library also links into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(VJ_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VJ_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(VJ_BUILD_PYTHON "Build the Python module (python/, pybind11)" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer over everything (README, "Sanitizers"): every
# report aborts the process (-fno-sanitize-recover), so a report fails the test it happens in.
option(VJ_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(VJ_SANITIZE)
  add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

# geometry/: closed-form queries on points, segments, arcs and vertical lines. No dependencies.
add_library(vj_geometry STATIC
  geometry/clip.cpp
  geometry/collinear.cpp
  geometry/contact_shape.cpp
  geometry/distance.cpp
  geometry/wall_piece.cpp
  geometry/vertical_slice.cpp
  geometry/polygon_slice.cpp
  geometry/convex_hull.cpp
  geometry/edge_chains.cpp
  geometry/wall_index.cpp
  geometry/face_moves.cpp
  geometry/wall_touch.cpp
  geometry/convex_pieces.cpp)
target_include_directories(vj_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The CGAL configuration-space slices (exact Minkowski sums), in a library of their own so that
# only geometry/cspace_slice.cpp pays CGAL's compile time.
find_package(CGAL REQUIRED)
add_library(vj_cspace STATIC geometry/cspace_slice.cpp)
if(VJ_SANITIZE)
  # CGAL's Arrangement_2 static_casts a halfedge's face pointer to its derived face type before
  # the object is fully that type (its own pattern, 850 "downcast" reports on compare): the vptr
  # check is left out of this one file; every other check stays.
  set_source_files_properties(geometry/cspace_slice.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()
target_link_libraries(vj_cspace PUBLIC vj_geometry PRIVATE CGAL::CGAL)

# objectives/: what the optimizer minimizes: blocked check, slice rotation, grid method.
add_library(vj_objectives STATIC
  objectives/blocked.cpp
  objectives/link_slice.cpp
  objectives/wall_queries.cpp
  objectives/work_meter.cpp
  objectives/rotation_extent.cpp
  objectives/x_pruning.cpp
  objectives/evaluate.cpp
  objectives/grid_method.cpp
  objectives/cell_superset.cpp
  objectives/reach_lower.cpp
  objectives/reach_upper.cpp
  objectives/reach_steps.cpp
  objectives/reachable.cpp
  objectives/culled_evaluation.cpp
  objectives/play_probe.cpp
  objectives/equilibrium.cpp
  objectives/friction.cpp)
target_link_libraries(vj_objectives PUBLIC vj_geometry PRIVATE Eigen3::Eigen)

# synth/: the layers above the numerical core, one concern a folder and one CMake target each, so
# the linker enforces the direction of the arrows (docs/architecture.md):
#   io -> joints, optimize -> spec -> mechanics -> search -> output -> cli.
# io/: JSON checking, geometry files, evaluation JSON, atomic writes.
add_library(vj_io STATIC
  synth/io/atomic_file.cpp
  synth/io/bounded_read.cpp
  synth/io/output_set.cpp
  synth/io/json_check.cpp
  synth/io/geometry_file.cpp
  synth/io/evaluation_json.cpp
  synth/io/eval_settings.cpp
  synth/io/drawn_bracket.cpp
  synth/io/length_units.cpp)
target_link_libraries(vj_io PUBLIC vj_objectives nlohmann_json::nlohmann_json)

# cad/: DXF in and out, the one room that speaks DXF: the strict group-pair scan, the profile
# reader (walls from a designer's drawing) and the CAD export.
add_library(vj_cad STATIC
  cad/dxf_pairs.cpp
  cad/dxf_text.cpp
  cad/curve_flatten.cpp
  cad/bezier_pieces.cpp
  cad/curve_arcs.cpp
  cad/dxf_read.cpp
  cad/dxf_unread.cpp
  cad/drawn_walls.cpp
  cad/piece_chain.cpp
  cad/drawn_loops.cpp
  cad/dxf_write.cpp
  cad/joint_dimensions.cpp
  cad/link_outline.cpp)
target_link_libraries(vj_cad PUBLIC vj_io PRIVATE dxflib)

# joints/: the joint families (generators, the thesis's variations) and their registry.
add_library(vj_joints STATIC
  synth/joints/pairs.cpp
  synth/joints/p2p2.cpp
  synth/joints/p1p1.cpp
  synth/joints/p1p2.cpp
  synth/joints/design_vector.cpp
  synth/joints/registry.cpp
  synth/joints/contact_shapes.cpp)
target_link_libraries(vj_joints PUBLIC vj_io vj_spec)

# optimize/: the Optimizer interface, its NLopt adapter and the named strategies.
add_library(vj_optimize STATIC
  synth/optimize/nlopt_optimizer.cpp
  synth/optimize/dycors_optimizer.cpp
  synth/optimize/rbf_surrogate.cpp
  synth/optimize/strategy.cpp)
target_include_directories(vj_optimize PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vj_optimize PRIVATE ${NLOPT_LIBRARIES} Eigen3::Eigen)

# spec/: the synthesis spec's data (headers only: the spec, constraint checks, advice), which the
# joint families design from; spec_file/: the spec file, read and validated, above the families
# whose registry names the types a spec may ask for.
add_library(vj_spec INTERFACE)
target_include_directories(vj_spec INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vj_spec INTERFACE vj_geometry nlohmann_json::nlohmann_json)
add_library(vj_spec_file STATIC synth/spec_file/read_spec.cpp)
target_link_libraries(vj_spec_file PUBLIC vj_io vj_joints vj_optimize vj_spec)

# mechanics/: loads to contact forces, Hertz pressures, sizing.
add_library(vj_mechanics STATIC synth/mechanics/sizing.cpp synth/mechanics/settled_pose.cpp)
target_link_libraries(vj_mechanics PUBLIC vj_spec vj_joints vj_objectives)

# analysis/: the analyses of a joint beyond its ideal evaluation, behind one interface
# (synth/analysis/analysis.hpp); each analysis is a folder and a target of its own.
add_library(vj_analysis_tolerance STATIC
  synth/analysis/tolerance/iso2768.cpp
  synth/analysis/tolerance/tolerance_params.cpp
  synth/analysis/tolerance/tolerance_request.cpp
  synth/analysis/tolerance/tolerance_study.cpp
  synth/analysis/tolerance/tolerance_report.cpp
  synth/analysis/tolerance/tolerance_analysis.cpp)
target_link_libraries(vj_analysis_tolerance PUBLIC vj_io vj_objectives vj_optimize PRIVATE Threads::Threads)
add_library(vj_analysis_drive STATIC
  synth/analysis/drive/drive_request.cpp
  synth/analysis/drive/drive_analysis.cpp)
target_link_libraries(vj_analysis_drive PUBLIC vj_io vj_objectives)
add_library(vj_analysis_flex STATIC synth/analysis/flex/flex_analysis.cpp)
target_link_libraries(vj_analysis_flex PUBLIC vj_analysis_drive vj_io vj_objectives)
add_library(vj_analysis STATIC synth/analysis/registry.cpp)
target_link_libraries(vj_analysis PUBLIC vj_analysis_tolerance vj_analysis_drive vj_analysis_flex)

# search/: synthesis, sweeps, designs of experiments, classification, comparison.
add_library(vj_search STATIC
  synth/search/classify.cpp
  synth/search/doe.cpp
  synth/search/load_relative_radii.cpp
  synth/search/assessment.cpp
  synth/search/search_chains.cpp
  synth/search/synthesis_steps.cpp
  synth/search/synthesize.cpp
  synth/search/advice.cpp
  synth/search/spec_analyses.cpp
  synth/search/sweep.cpp
  synth/search/compare.cpp)
target_link_libraries(vj_search PUBLIC vj_joints vj_spec vj_mechanics vj_optimize vj_analysis PRIVATE Threads::Threads)

# output/: drawings, CAD, the per-type files and the HTML report.
add_library(vj_output STATIC
  synth/output/svg_drawing.cpp
  synth/output/motion/motion.cpp
  synth/output/motion/motion_svg.cpp
  synth/output/type_outputs.cpp
  synth/output/report/profile_chart.cpp
  synth/output/report/bar_chart.cpp
  synth/output/report/line_chart.cpp
  synth/output/report/cspace_drawing.cpp
  synth/output/report/contact_strip.cpp
  synth/output/report/report_html.cpp)
target_link_libraries(vj_output PUBLIC vj_search vj_cspace)

# Everything above, for the CLI, the tests and the benchmarks.
add_library(vj_synth INTERFACE)
target_link_libraries(vj_synth INTERFACE vj_output vj_cad vj_search vj_spec_file vj_analysis vj_analysis_tolerance vj_analysis_drive vj_analysis_flex vj_joints vj_optimize vj_spec vj_mechanics vj_io vj_cspace)

add_executable(vjsynth
  synth/cli/main.cpp
  synth/cli/parse_range.cpp
  synth/cli/cmd_eval.cpp
  synth/cli/cmd_geometry.cpp
  synth/cli/cmd_demo.cpp
  synth/cli/cmd_classify.cpp
  synth/cli/cmd_draw.cpp
  synth/cli/cmd_doe.cpp
  synth/cli/cmd_synth.cpp
  synth/cli/cmd_export.cpp
  synth/cli/cmd_sweep.cpp
  synth/cli/cmd_compare.cpp
  synth/cli/cmd_init.cpp
  synth/cli/cmd_analysis.cpp
  synth/cli/cmd_drive.cpp
  synth/cli/cmd_animate.cpp)
target_link_libraries(vjsynth PRIVATE vj_synth CLI11::CLI11)
target_compile_definitions(vjsynth PRIVATE VJ_VERSION="${PROJECT_VERSION}")

if(VJ_BUILD_TESTS)
  # The layers' direction in every #include, checked at build time (scripts/check_layers.py): a
  # header can carry a type or an inline function across a layer without a symbol to link.
  find_program(VJ_CHECK_PYTHON NAMES python3 REQUIRED)
  file(GLOB_RECURSE VJ_LAYERED_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/geometry/*.?pp ${CMAKE_SOURCE_DIR}/objectives/*.?pp ${CMAKE_SOURCE_DIR}/cad/*.?pp
       ${CMAKE_SOURCE_DIR}/synth/*.?pp ${CMAKE_SOURCE_DIR}/python/src/*.?pp)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/layers_checked.txt
                     COMMAND ${VJ_CHECK_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/check_layers.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/layers_checked.txt
                     DEPENDS ${VJ_LAYERED_SOURCES} ${CMAKE_SOURCE_DIR}/scripts/check_layers.py
                     COMMENT "Checking the layers' direction in every #include")
  add_custom_target(check_layers ALL DEPENDS ${CMAKE_BINARY_DIR}/layers_checked.txt)
  # The layers' direction, enforced at build time: each library's every object, linked with only
  # what the library declares, must resolve (a call into a layer above fails here).
  foreach(layer vj_geometry vj_cspace vj_objectives vj_io vj_cad vj_joints vj_optimize vj_spec_file vj_mechanics vj_analysis_tolerance vj_analysis_drive vj_analysis_flex vj_analysis vj_search vj_output)
    add_executable(layer_check_${layer} tests/layer_check.cpp)
    target_link_libraries(layer_check_${layer} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${layer}>")
  endforeach()
  enable_testing()
  add_subdirectory(tests)
endif()
if(VJ_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VJ_BUILD_PYTHON AND VJ_SANITIZE)
  # A sanitized module loads only with the sanitizer runtime preloaded into Python: left out.
  message(STATUS "VJ_SANITIZE: the Python module is not built")
elseif(VJ_BUILD_PYTHON)
  add_subdirectory(python)
endif()
