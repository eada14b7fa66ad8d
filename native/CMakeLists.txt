# The library: one idea per source file, see docs/architecture.md.
add_library(graphcvt SHARED
  src/position_ids.cpp
  src/hole_filling.cpp
  src/domain.cpp
  src/graph.cpp
  src/sampling.cpp
  src/voronoi_neighbours.cpp
  src/polygon_clip.cpp
  src/clip_reference.cpp
  src/clip_fast.cpp
  src/labelled_polygon.cpp
  src/cell_polytope.cpp
  src/soup_tree.cpp
  src/clip_local.cpp
  src/clipped_cells.cpp
  src/regularisation.cpp
  src/energy.cpp
  src/joint_parametrisation.cpp
  src/rigid_shape.cpp
  src/centring_fit.cpp
  src/surface_distance.cpp
  src/mirror_symmetry.cpp
  src/facing.cpp
  src/start_placement.cpp
  src/fit.cpp
  src/vertex_labels.cpp
  src/surface_heat.cpp
  src/far_pieces.cpp
  src/joint_caps.cpp
  src/attached_pieces.cpp
  src/mirrored_weights.cpp
  src/skeleton.cpp
  src/fit_bones.cpp
  src/mesh_io.cpp
  src/skeleton_json.cpp
)
target_include_directories(graphcvt PUBLIC include PRIVATE ${LBFGSPP_INCLUDE_DIR})
target_link_libraries(graphcvt PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
target_compile_options(graphcvt PRIVATE -Wall -Wextra)

# Python module `graphcvt`, importable from build/python and from inside the add-on (the library sits beside it).
pybind11_add_module(graphcvt_python python/module.cpp)
set_target_properties(graphcvt_python PROPERTIES
  OUTPUT_NAME graphcvt
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  BUILD_RPATH "$ORIGIN;$ORIGIN/../lib"
  INSTALL_RPATH "$ORIGIN")
target_link_libraries(graphcvt_python PRIVATE graphcvt)

# Command line tool.
add_executable(graphcvt-fit cli/graphcvt_fit.cpp)
target_link_libraries(graphcvt-fit PRIVATE graphcvt nlohmann_json::nlohmann_json)
set_target_properties(graphcvt-fit PROPERTIES BUILD_RPATH "$ORIGIN/../lib")

# Speed benchmark (issue 4, docs/performance.md): a program built with the project, not a test.
add_executable(graphcvt-bench-speed bench/bench_speed.cpp bench/bench_cases.cpp)
target_link_libraries(graphcvt-bench-speed PRIVATE graphcvt nlohmann_json::nlohmann_json)
target_compile_options(graphcvt-bench-speed PRIVATE -Wall -Wextra)
target_compile_definitions(graphcvt-bench-speed PRIVATE
  GRAPHCVT_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/quaternius"
  GRAPHCVT_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_target_properties(graphcvt-bench-speed PROPERTIES BUILD_RPATH "$ORIGIN/../lib")

# The add-on packages (legacy zip for Blender 3.4+, extension zip for 4.2+) in build/addon.
add_custom_target(addon ALL
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/build_addon.py --build-dir ${CMAKE_BINARY_DIR}
  DEPENDS graphcvt_python graphcvt
  COMMENT "Packaging the Blender add-on")
