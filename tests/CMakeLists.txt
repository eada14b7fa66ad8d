# Native tests (GoogleTest), Python module and CLI tests (pytest), Blender add-on tests (real Blender): one ctest
# run executes them all.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(graphcvt_tests
  native/test_meshes.cpp
  native/test_sampling.cpp
  native/test_cells.cpp
  native/test_local_clip.cpp
  native/test_hole_filling.cpp
  native/test_position_ids.cpp
  native/test_mirrored_weights.cpp
  native/test_gradient.cpp
  native/test_fit.cpp
  native/test_centring_fit.cpp
  native/test_fixed_bones.cpp
  native/test_surface_heat.cpp
  native/test_mirror_symmetry.cpp
  native/test_far_pieces.cpp
  native/test_facing.cpp
  native/test_joint_caps.cpp
  native/test_attached_pieces.cpp
  native/test_robustness.cpp
  native/test_bad_input.cpp
  native/test_skeleton.cpp
  native/test_io.cpp
)
target_link_libraries(graphcvt_tests PRIVATE graphcvt CGAL::CGAL GTest::gtest_main GTest::gmock)
target_compile_definitions(graphcvt_tests PRIVATE GRAPHCVT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(graphcvt_tests PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
gtest_discover_tests(graphcvt_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

set(GRAPHCVT_TEST_ENV
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "GRAPHCVT_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "GRAPHCVT_CLI=$<TARGET_FILE:graphcvt-fit>")

add_test(NAME python_module
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES ENVIRONMENT "${GRAPHCVT_TEST_ENV}" TIMEOUT 1200)

# The add-on: its pure-Python core with the system interpreter, then everything inside real Blender (the add-on
# installed from the package that tools/build_addon.py makes, the way a user installs it).
add_test(NAME addon_core
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/blender/core
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
find_program(BLENDER_EXECUTABLE blender REQUIRED)
add_test(NAME blender_addon
  COMMAND ${BLENDER_EXECUTABLE} --background --factory-startup --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/run.py -- -q
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(blender_addon PROPERTIES ENVIRONMENT "GRAPHCVT_BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 1800)
