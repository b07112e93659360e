// Commands whose answer is one JSON object also register how to compute it without printing,
// parsing the very options the command parses, so the Python module (python/jodtune_module.cpp)
// accepts the CLI's flags with the CLI's checks and gets the object `--json` would print.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "core/mesh.h"

namespace jt::cli {

// Adds the command's options to `app` and returns the function that computes its JSON object. The
// function may write files (--out, --report) as the command does, and throws what the command
// would print as its one-line error.
using JsonCommandSetup = std::function<std::function<nlohmann::json()>(CLI::App& app)>;

std::map<std::string, JsonCommandSetup>& json_command_registry();

struct RegisterJsonCommand {
  RegisterJsonCommand(const std::string& name, JsonCommandSetup setup) {
    json_command_registry()[name] = std::move(setup);
  }
};

// `jodtune metric`'s options (without REF and TEST) on `app`; the returned function scores two
// meshes already in memory under them and returns the object `metric --json` prints, with
// `reference` and `test` set to the given names.
using MeshPairScorer =
    std::function<nlohmann::json(const Mesh& reference, const Mesh& test, const std::string& reference_name,
                                 const std::string& test_name)>;
MeshPairScorer add_metric_pair_options(CLI::App& app);

}  // namespace jt::cli
