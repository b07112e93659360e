#include "support/cli_json.h"

#include "support/test_support.h"

namespace jt::test {

nlohmann::json run_jodtune_json(const std::vector<std::string>& args) {
  const CliResult r = run_jodtune(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

}  // namespace jt::test
