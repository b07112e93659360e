// The settings of a Draco encode: quantization bits per attribute and encoder speed.
#pragma once

namespace jt::codecs {

struct EncodeOptions {
  int qp = 11;  // position quantization bits, 1-30
  int qn = 10;  // normal bits (used when the mesh has normals), 1-30
  int qt = 12;  // texture-coordinate bits, 1-30
  int qc = 8;   // colour bits, 1-30
  // Draco encoder speed 0-10 (= 10 - compression level; 0 compresses best). The reference
  // candidates used compression level 7, i.e. speed 3.
  int speed = 3;
};

// Throws std::invalid_argument naming the first option out of range.
void check_options(const EncodeOptions& options);

}  // namespace jt::codecs
