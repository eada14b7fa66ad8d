cmake_minimum_required(VERSION 3.18)
project(graphcvt VERSION 0.1.0 LANGUAGES CXX)

# Regularised segment CVT (Lu, Levy, Wang) fitting a graph into a triangle soup: the native library, its Python
# module, the graphcvt-fit command line tool, benchmarks and tests. Everything comes from Debian packages.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Blender (Debian's 3.4) runs the system interpreter: build the module for it, not for whatever python3 is first
# on PATH.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the module is built for")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h REQUIRED)

add_subdirectory(native)

option(GRAPHCVT_TESTS "Build and register the tests" ON)
if(GRAPHCVT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
