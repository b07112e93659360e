# Benchmarks (Google Benchmark), one program per bench_*.cpp. Speed is measured here, never asserted in tests.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE jodtune_lib jodtune_test_support benchmark::benchmark)
endforeach()
