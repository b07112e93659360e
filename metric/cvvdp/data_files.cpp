#include "metric/cvvdp/data_files.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace jt::metric::cvvdp::detail {

nlohmann::json load_data_json(const std::string& name) {
  std::string text, origin;
  if (const char* dir = std::getenv("JODTUNE_CVVDP_DATA"); dir && *dir) {
    origin = std::string(dir) + "/" + name;
    std::ifstream in(origin, std::ios::binary);
    if (!in) throw std::runtime_error(origin + ": cannot open (JODTUNE_CVVDP_DATA is set)");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  } else {
    origin = "embedded " + name;
    const char* embedded = embedded_data_file(name.c_str());
    if (!embedded) throw std::runtime_error(origin + ": not compiled into the library");
    text = embedded;
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(origin + ": not valid json: " + e.what());
  }
}

}  // namespace jt::metric::cvvdp::detail
