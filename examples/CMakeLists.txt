# Small programs that use the library directly. They are built with the project and run by ctest,
# so the public API stays usable. They link the tuner alone, not jodtune_lib: that they link at all
# shows the tuner's own dependencies (not the metric catalog or local maps) are all it needs.
foreach(example make_demo_mesh tune_one_mesh build_lod_table)
  add_executable(${example} ${CMAKE_CURRENT_SOURCE_DIR}/${example}.cpp)
  target_link_libraries(${example} PRIVATE jodtune_tuner)
endforeach()

if(JODTUNE_BUILD_TESTS)
  set(demo ${CMAKE_CURRENT_BINARY_DIR}/demo_blob.obj)
  add_test(NAME example_make_demo_mesh COMMAND make_demo_mesh ${demo} --subdivisions 4)
  set_tests_properties(example_make_demo_mesh PROPERTIES FIXTURES_SETUP demo_mesh)
  add_test(NAME example_tune_one_mesh COMMAND tune_one_mesh ${demo})
  add_test(NAME example_build_lod_table COMMAND build_lod_table ${demo})
  set_tests_properties(example_tune_one_mesh example_build_lod_table PROPERTIES
                       FIXTURES_REQUIRED demo_mesh TIMEOUT 600)
endif()
