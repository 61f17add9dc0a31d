cmake_minimum_required(VERSION 3.18)
project(vjsynth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

option(VJ_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VJ_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

# geometry/: closed-form queries on points, segments, arcs and vertical lines. No dependencies.
add_library(vj_geometry STATIC
  geometry/collinear.cpp
  geometry/distance.cpp
  geometry/vertical_slice.cpp)
target_include_directories(vj_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The CGAL configuration-space slices (exact Minkowski sums), in a library of their own so that
# only geometry/cspace_slice.cpp pays CGAL's compile time.
find_package(CGAL REQUIRED)
add_library(vj_cspace STATIC geometry/cspace_slice.cpp)
target_link_libraries(vj_cspace PUBLIC vj_geometry PRIVATE CGAL::CGAL)

# objectives/: what the optimizer minimizes: blocked check, slice rotation, grid method.
add_library(vj_objectives STATIC
  objectives/blocked.cpp
  objectives/link_slice.cpp
  objectives/rotation_extent.cpp
  objectives/evaluate.cpp
  objectives/grid_method.cpp
  objectives/cell_superset.cpp
  objectives/reach_lower.cpp
  objectives/reach_upper.cpp
  objectives/reachable.cpp
  objectives/equilibrium.cpp)
target_link_libraries(vj_objectives PUBLIC vj_geometry PRIVATE Eigen3::Eigen)

# synth/: files, joint generators, commands.
add_library(vj_synth STATIC
  synth/atomic_file.cpp
  synth/json_check.cpp
  synth/geometry_file.cpp
  synth/evaluation_json.cpp
  synth/joints/pairs.cpp
  synth/joints/p2p2.cpp
  synth/joints/p1p1.cpp
  synth/joints/p1p2.cpp
  synth/joints/library.cpp
  synth/classify.cpp
  synth/svg_drawing.cpp
  synth/doe.cpp
  synth/spec.cpp
  synth/sizing.cpp
  synth/synthesize.cpp
  synth/dxf_export.cpp
  synth/sweep.cpp
  synth/compare.cpp
  synth/type_outputs.cpp
  synth/report/profile_chart.cpp
  synth/report/cspace_drawing.cpp
  synth/report/report_html.cpp)
target_link_libraries(vj_synth PUBLIC vj_objectives vj_cspace nlohmann_json::nlohmann_json PRIVATE ${NLOPT_LIBRARIES} dxflib Threads::Threads)

add_executable(vjsynth
  synth/cli/main.cpp
  synth/cli/cmd_eval.cpp
  synth/cli/cmd_geometry.cpp
  synth/cli/cmd_demo.cpp
  synth/cli/cmd_classify.cpp
  synth/cli/cmd_draw.cpp
  synth/cli/cmd_doe.cpp
  synth/cli/cmd_synth.cpp
  synth/cli/cmd_export.cpp
  synth/cli/cmd_sweep.cpp
  synth/cli/cmd_compare.cpp)
target_link_libraries(vjsynth PRIVATE vj_synth CLI11::CLI11)

if(VJ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VJ_BUILD_BENCH)
  add_subdirectory(bench)
endif()
