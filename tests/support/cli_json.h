// Runs build/jodtune with --json-style arguments and parses its one JSON object (an empty json, after
// a failed expectation naming stderr, when the command fails).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace jt::test {

nlohmann::json run_jodtune_json(const std::vector<std::string>& args);

}  // namespace jt::test
