// The registries live in their own file so the commands can be linked into the Python module,
// which has no main.cpp.
#include "cli/command_registry.h"

#include "cli/json_commands.h"

namespace jt::cli {

std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> commands;
  return commands;
}

std::map<std::string, JsonCommandSetup>& json_command_registry() {
  static std::map<std::string, JsonCommandSetup> commands;
  return commands;
}

}  // namespace jt::cli
