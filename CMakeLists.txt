cmake_minimum_required(VERSION 3.18)
project(jodtune VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

option(JODTUNE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(JODTUNE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(JODTUNE_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Every dependency is a Debian package; scripts/setup installs the missing ones.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(draco REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/JodtuneModule.cmake)

# Dependencies point one way: tuner -> lod/codecs/metric/render/retarget -> core.
# metric/CMakeLists.txt adds the method folders (one library each) and the catalog.
add_subdirectory(core)
add_subdirectory(metric)
add_subdirectory(metric/cvvdp)
add_subdirectory(render)
add_subdirectory(codecs)
add_subdirectory(lod)
add_subdirectory(retarget)
add_subdirectory(retarget/study)
add_subdirectory(tuner)

# The project's code as one library target, for the program, the tests and the examples.
add_library(jodtune_lib INTERFACE)
target_link_libraries(jodtune_lib INTERFACE jodtune_tuner jodtune_lod jodtune_codecs
                                            jodtune_metric_local jodtune_metric_catalog jodtune_cvvdp
                                            jodtune_render jodtune_retarget_study jodtune_retarget
                                            jodtune_core)

add_subdirectory(cli)

# The Python module (python/): built by default when pybind11 is installed. It is built for
# Debian's interpreter, which is the one that sees Debian's python3-distributed, not whatever
# python3 comes first on PATH (often a pyenv build).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
option(JODTUNE_BUILD_PYTHON "Build the jodtune Python module into build/python" ${pybind11_FOUND})
if(JODTUNE_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "JODTUNE_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev python3-dev)")
  endif()
  add_subdirectory(python)
endif()

if(JODTUNE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
