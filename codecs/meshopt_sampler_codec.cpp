// An animation sampler's keyframes as EXT_meshopt_compression views (EXT_meshopt_compression
// specification, "Compressing animation data" and Appendix B's quaternion and exponential filters).
#include <meshoptimizer.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "codecs/meshopt_primitive_codec.h"
#include "codecs/meshopt_streams.h"
#include "core/component_values.h"

namespace jt::codecs {

namespace {

std::vector<std::uint8_t> float_bytes(const std::vector<float>& values) {
  std::vector<std::uint8_t> bytes(values.size() * 4);
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

}  // namespace

std::vector<float> unit_quaternions(const std::vector<float>& xyzw) {
  std::vector<float> unit(xyzw);
  for (std::size_t i = 0; i + 3 < unit.size(); i += 4) {
    float* q = &unit[i];
    const double len =
        std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] + double(q[3]) * q[3]);
    for (int k = 0; k < 4; ++k) q[k] = len > 0 ? float(q[k] / len) : (k == 3 ? 1.0f : 0.0f);
  }
  return unit;
}

MeshoptSampler encode_meshopt_sampler(const std::vector<float>& times, const std::vector<float>& values,
                                      int components, const std::string& path, int bits) {
  if (times.empty()) throw std::invalid_argument("encode_meshopt_sampler: no keyframes");
  if (components < 1 || components > 64 || values.size() % std::size_t(components) != 0)
    throw std::invalid_argument("encode_meshopt_sampler: values are not whole vectors of 1-64 components");
  const bool rotation = path == "rotation", vector3 = path == "translation" || path == "scale";
  // Cubic-spline samplers interleave tangents, which are not unit quaternions: only one value per
  // keyframe is filtered.
  if ((rotation || vector3) && values.size() != times.size() * std::size_t(components))
    throw std::invalid_argument("encode_meshopt_sampler: " + path +
                                " needs one value per keyframe (LINEAR or STEP) to be filtered");
  if (rotation && (components != 4 || bits < 4 || bits > 16))
    throw std::invalid_argument("encode_meshopt_sampler: rotations are VEC4 with 4-16 bits");
  if (vector3 && (components != 3 || bits < 1 || bits > 24))
    throw std::invalid_argument("encode_meshopt_sampler: " + path + " is VEC3 with 1-24 bits");
  MeshoptSampler out;
  // Times unfiltered: the attribute codec keeps them exactly, and evenly spaced ones cost little.
  out.input = attribute_view(float_bytes(times), times.size(), 4, MeshoptFilter::None, 0);
  out.output_components = components;
  const std::size_t count = values.size() / std::size_t(components);
  if (rotation) {
    const std::vector<float> unit = unit_quaternions(values);
    std::vector<std::uint8_t> bytes(count * 8);
    meshopt_encodeFilterQuat(bytes.data(), count, 8, bits, unit.data());
    out.output = attribute_view(bytes, count, 8, MeshoptFilter::Quaternion, 0);
    out.output_type = ComponentType::Int16;
    out.output_normalized = true;
  } else if (vector3) {
    std::vector<std::uint8_t> bytes(count * 12);
    meshopt_encodeFilterExp(bytes.data(), count, 12, bits, values.data());
    out.output = attribute_view(bytes, count, 12, MeshoptFilter::Exponential, 0);
  } else {
    out.output =
        attribute_view(float_bytes(values), count, std::size_t(4) * components, MeshoptFilter::None, 0);
  }
  const std::vector<std::uint8_t> decoded = decode_view(out.output);
  const std::size_t size = out.output_type == ComponentType::Int16 ? 2 : 4;
  out.decoded_output.resize(values.size());
  for (std::size_t i = 0; i < count; ++i)
    for (int k = 0; k < components; ++k)
      out.decoded_output[i * components + k] = decode_component(
          reinterpret_cast<const char*>(decoded.data()) + i * out.output.byte_stride + k * size,
          static_cast<int>(out.output_type), out.output_normalized);
  return out;
}

}  // namespace jt::codecs
