# The jodtune program. Every cmd_*.cpp registers its subcommand itself (see command_registry.h),
# so the sources are compiled straight into the executable: a static library would let the linker
# drop the registrations.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(jodtune ${cli_sources})
target_link_libraries(jodtune PRIVATE jodtune_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(jodtune PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
