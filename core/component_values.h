// One stored accessor component as the float it means: normalized integers mapped to [0, 1] or
// [-1, 1], other integers to their values. The reader and the encoders that predict what a viewer
// will read (codecs/) share this one rule.
// Specification: glTF 2.0 §3.11 (animation and accessor normalization), KHR_mesh_quantization.
#pragma once

namespace jt {

// `p` points at one little-endian component of glTF componentType `component_type` (5120..5126).
float decode_component(const char* p, int component_type, bool normalized);

}  // namespace jt
