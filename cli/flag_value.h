// Libraries say what is wrong with a value; the command line names the flag it came from.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace jt::cli {

// parse(value) with a std::invalid_argument from it rethrown as "FLAG: what".
template <typename Parse>
auto parse_flag_value(const char* flag, Parse&& parse) -> decltype(parse()) {
  try {
    return std::forward<Parse>(parse)();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(flag) + ": " + e.what());
  }
}

}  // namespace jt::cli
