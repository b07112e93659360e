#include <algorithm>
#include <exception>
#include <iostream>
#include <map>

#include "cli/command_registry.h"
#include "core/process_memory.h"

int main(int argc, char** argv) {
  // The loaders' and metrics' large buffers are reused rather than faulted in again (FMPD reference
  // side 94 -> 49 ms CPU on igea), and first touches fault in 2 MB at a time (a one-off `jodtune
  // metric` on lionstatue: 13,800 -> ~800 page faults).
  jt::configure_process_heap();
  CLI::App app{"jodtune: choose Draco quantization and QEM levels of detail from predicted visibility (JOD)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "jodtune 0.1.0");

  auto& commands = jt::cli::command_registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, std::function<int()>> runners;
  for (const auto& command : commands) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    runners[sub] = command.setup(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (auto& [sub, run] : runners) {
    if (!sub->parsed()) continue;
    try {
      return run();
    } catch (const std::exception& e) {
      std::cerr << "jodtune " << sub->get_name() << ": " << e.what() << "\n";
      return 1;
    }
  }
  return 1;
}
