// The settings of a Draco encode: quantization bits per attribute and encoder speed.
#pragma once

#include <string>

namespace jt::codecs {

// Which codec a glTF asset's tuned primitives are written with: auto picks, per primitive and
// candidate, the smaller of Draco and EXT_meshopt_compression (and keeps the input's own encoding
// when both are larger); draco and meshopt force one (meshopt falls back to Draco, with the reason,
// where it cannot take a primitive). Bare meshes are always Draco.
enum class CodecChoice { Auto, Draco, Meshopt };
// "auto" | "draco" | "meshopt"; std::invalid_argument otherwise.
CodecChoice parse_codec_choice(const std::string& name);
std::string to_string(CodecChoice codec);

struct EncodeOptions {
  int qp = 11;  // position quantization bits, 1-30
  int qn = 10;  // normal bits (used when the mesh has normals), 1-30
  int qt = 12;  // texture-coordinate bits, 1-30
  int qc = 8;   // colour bits, 1-30
  // Draco encoder speed 0-10 (= 10 - compression level; 0 compresses best). The reference
  // candidates used compression level 7, i.e. speed 3.
  int speed = 3;
  CodecChoice codec = CodecChoice::Auto;  // glTF assets only
};

// Throws std::invalid_argument naming the first option out of range.
void check_options(const EncodeOptions& options);

}  // namespace jt::codecs
