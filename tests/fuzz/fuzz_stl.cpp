// libFuzzer target for the .stl reader (built by scripts/fuzz).
#include "fuzz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz_reader("stl", data, size);
}
