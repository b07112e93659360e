include(GoogleTest)

# Tests that use the real meshes and reference values look for ../shared next to the source tree
# and skip, saying so, when it is absent.
get_filename_component(JODTUNE_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

# Helpers shared by the test programs: generated meshes, temporary folders, running the CLI.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(jodtune_test_support STATIC ${support_sources})
target_link_libraries(jodtune_test_support PUBLIC jodtune_lib GTest::gtest)
target_include_directories(jodtune_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(jodtune_test_support PUBLIC
  JODTUNE_SHARED_DIR="${JODTUNE_SHARED_DIR}"
  JODTUNE_BINARY="$<TARGET_FILE:jodtune>"
  JODTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One GoogleTest program per module folder (tests/<module>/*.cpp -> test_<module>).
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(module ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR module STREQUAL "bench" OR module STREQUAL "support" OR module STREQUAL "fuzz")
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE jodtune_lib jodtune_test_support GTest::gtest_main)
  add_dependencies(test_${module} jodtune)
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endforeach()

if(JODTUNE_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# The glTF checks written in JavaScript (tests/web/*.mjs, node's own test runner, tools/web): the
# Khronos validator and three.js renders in headless Chromium. tests/web has no .cpp, so the loop
# above makes no GoogleTest program of it. Without node the test is still there, and fails.
# The project's own glTF test assets as files, for the node tests of what jodtune writes.
add_executable(make_test_assets make_test_assets.cpp)
target_link_libraries(make_test_assets PRIVATE jodtune_test_support)
find_program(NODE node)
foreach(web_test shared_assets jodtune_assets html_report render_agreement image_formats meshopt_assets tuned_jod animations)
  if(NODE)
    add_test(NAME web_${web_test}
      COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/${web_test}.test.mjs
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(web_${web_test} PROPERTIES
      TIMEOUT 900
      ENVIRONMENT "JODTUNE_BINARY=$<TARGET_FILE:jodtune>;JODTUNE_MAKE_TEST_ASSETS=$<TARGET_FILE:make_test_assets>")
  else()
    add_test(NAME web_${web_test}
      COMMAND ${CMAKE_COMMAND} -E echo "web_${web_test}: node not found; run tools/web/install.sh")
    set_tests_properties(web_${web_test} PROPERTIES FAIL_REGULAR_EXPRESSION "node not found")
  endif()
endforeach()

# The Python module and jodtune.fleet (tests/python/test_*.py, pytest on a 2-process Dask
# LocalCluster). tests/python has no .cpp, so the loop above makes no GoogleTest program of it.
# Without the module, pytest or distributed the test is still there, and fails saying why.
if(JODTUNE_BUILD_PYTHON)
  add_test(NAME python_fleet
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_fleet PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;JODTUNE_BINARY=$<TARGET_FILE:jodtune>;JODTUNE_MAKE_TEST_ASSETS=$<TARGET_FILE:make_test_assets>")
  add_dependencies(_jodtune make_test_assets)
else()
  add_test(NAME python_fleet
    COMMAND ${CMAKE_COMMAND} -E echo "python_fleet: the Python module is not built (JODTUNE_BUILD_PYTHON off or pybind11 missing)")
  set_tests_properties(python_fleet PROPERTIES FAIL_REGULAR_EXPRESSION "not built")
endif()
