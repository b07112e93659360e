#include "codecs/encode_options.h"

#include <stdexcept>
#include <string>

namespace jt::codecs {

void check_options(const EncodeOptions& o) {
  const auto check = [](const char* name, int value, int lo, int hi) {
    if (value < lo || value > hi)
      throw std::invalid_argument(std::string(name) + " must be in " + std::to_string(lo) + "-" +
                                  std::to_string(hi) + ", got " + std::to_string(value));
  };
  check("qp (position bits)", o.qp, 1, 30);
  check("qn (normal bits)", o.qn, 1, 30);
  check("qt (texture-coordinate bits)", o.qt, 1, 30);
  check("qc (colour bits)", o.qc, 1, 30);
  check("speed", o.speed, 0, 10);
}

CodecChoice parse_codec_choice(const std::string& name) {
  if (name == "auto") return CodecChoice::Auto;
  if (name == "draco") return CodecChoice::Draco;
  if (name == "meshopt") return CodecChoice::Meshopt;
  throw std::invalid_argument("codec must be auto, draco or meshopt, got '" + name + "'");
}

std::string to_string(CodecChoice codec) {
  switch (codec) {
    case CodecChoice::Draco:
      return "draco";
    case CodecChoice::Meshopt:
      return "meshopt";
    case CodecChoice::Auto:
      break;
  }
  return "auto";
}

}  // namespace jt::codecs
