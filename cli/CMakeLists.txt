# The jodtune program. Every cmd_*.cpp registers its subcommand itself (see command_registry.h), so
# the commands are an object library: linked straight into the executable and into the Python
# module, where a static library would let the linker drop the registrations.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(jodtune_cli_commands OBJECT ${cli_sources})
target_link_libraries(jodtune_cli_commands PUBLIC jodtune_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(jodtune_cli_commands PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(jodtune main.cpp)
target_link_libraries(jodtune PRIVATE jodtune_cli_commands)
set_target_properties(jodtune PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
