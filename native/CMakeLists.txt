# The library: one idea per source file, see docs/architecture.md.
add_library(graphcvt SHARED
  src/domain.cpp
  src/graph.cpp
  src/sampling.cpp
  src/voronoi_neighbours.cpp
  src/polygon_clip.cpp
  src/clip_reference.cpp
  src/clip_fast.cpp
  src/clipped_cells.cpp
  src/regularisation.cpp
  src/energy.cpp
  src/joint_parametrisation.cpp
  src/fit.cpp
  src/vertex_labels.cpp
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
