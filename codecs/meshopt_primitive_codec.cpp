// A primitive as EXT_meshopt_compression views (EXT_meshopt_compression specification; positions
// and tiling texture coordinates on a power-of-two grid through the exponential filter, normals and
// tangents through the octahedral filter as KHR_mesh_quantization allows them; see the header).
#include "codecs/meshopt_primitive_codec.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "codecs/meshopt_streams.h"
#include "core/component_values.h"
#include "core/mesh_io.h"
#include "core/seconds_since.h"

namespace jt::codecs {

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

void check_bits(int bits, int lo, int hi, const char* what) {
  if (bits != 0 && (bits < lo || bits > hi))
    throw std::invalid_argument(std::string("encode_meshopt_primitive: ") + what + " bits must be 0 or " +
                                std::to_string(lo) + "-" + std::to_string(hi) + ", got " +
                                std::to_string(bits));
}

std::size_t type_bytes(ComponentType t) {
  switch (t) {
    case ComponentType::Int8:
    case ComponentType::Uint8:
      return 1;
    case ComponentType::Int16:
    case ComponentType::Uint16:
      return 2;
    default:
      return 4;
  }
}

std::size_t padded4(std::size_t n) { return (n + 3) / 4 * 4; }

template <typename T>
void put(std::vector<std::uint8_t>& out, std::size_t at, T v) {
  std::memcpy(out.data() + at, &v, sizeof v);
}

// One value in a component type, normalized values rounded as glTF §3.11 maps them back.
void put_component(std::vector<std::uint8_t>& out, std::size_t at, float v, ComponentType t,
                   bool normalized) {
  switch (t) {
    case ComponentType::Int8:
      put(out, at, std::int8_t(normalized ? std::lround(v * 127.0f) : std::lround(v)));
      break;
    case ComponentType::Uint8:
      put(out, at, std::uint8_t(normalized ? std::lround(v * 255.0f) : std::lround(v)));
      break;
    case ComponentType::Int16:
      put(out, at, std::int16_t(normalized ? std::lround(v * 32767.0f) : std::lround(v)));
      break;
    case ComponentType::Uint16:
      put(out, at, std::uint16_t(normalized ? std::lround(v * 65535.0f) : std::lround(v)));
      break;
    case ComponentType::Uint32:
      put(out, at, std::uint32_t(std::llround(v)));
      break;
    default:
      put(out, at, v);
  }
}

// An attribute ready for the attribute codec: its bytes, stride, filter and accessor shape.
struct Stored {
  std::vector<std::uint8_t> bytes;
  std::size_t stride = 0;
  MeshoptFilter filter = MeshoptFilter::None;
  VertexAttribute shape;  // values empty
};

Stored shaped(const VertexAttribute& a, ComponentType t, bool normalized, std::size_t stride) {
  Stored s;
  s.shape.semantic = a.semantic;
  s.shape.components = a.components;
  s.shape.component_type = t;
  s.shape.normalized = normalized;
  s.stride = stride;
  s.bytes.assign(stride * a.count(), 0);
  return s;
}

// Exactly as given, rows padded to 4 bytes as the attribute codec (and vertex data) needs.
Stored exact(const VertexAttribute& a) {
  const std::size_t size = type_bytes(a.component_type);
  Stored s = shaped(a, a.component_type, a.normalized, padded4(size * a.components));
  for (std::size_t i = 0; i < a.count(); ++i)
    for (int k = 0; k < a.components; ++k)
      put_component(s.bytes, i * s.stride + k * size, a.at(i)[k], a.component_type, a.normalized);
  return s;
}

// The exponent of the grid 2^e for a step at or below `step`, raised until `max_abs` fits the
// filter's 24-bit signed mantissa, within the filter's -100..100.
int grid_exponent(double step, double max_abs) {
  int e = step > 0 && std::isfinite(step) ? int(std::floor(std::log2(step))) : -100;
  e = std::clamp(e, -100, 100);
  while (e < 100 && std::ldexp(max_abs, -e) > 8388607.0) ++e;
  return e;
}

// Floats on the grid 2^e through the exponential filter (every component the same exponent).
Stored on_grid(const VertexAttribute& a, int e) {
  Stored s = shaped(a, ComponentType::Float, false, std::size_t(4) * a.components);
  s.filter = MeshoptFilter::Exponential;
  for (std::size_t i = 0; i < a.values.size(); ++i)
    put(s.bytes, 4 * i, exponential_word(e, std::int32_t(std::llround(std::ldexp(double(a.values[i]), -e)))));
  return s;
}

double largest_extent(const VertexAttribute& a) {
  double extent = 0;
  for (int k = 0; k < a.components; ++k) {
    float lo = 0, hi = 0;
    for (std::size_t i = 0; i < a.count(); ++i) {
      const float v = a.at(i)[k];
      lo = i ? std::min(lo, v) : v;
      hi = i ? std::max(hi, v) : v;
    }
    extent = std::max(extent, double(hi) - double(lo));
  }
  return extent;
}

double largest_magnitude(const VertexAttribute& a) {
  double m = 0;
  for (float v : a.values) m = std::max(m, std::fabs(double(v)));
  return m;
}

bool in_unit_range(const VertexAttribute& a) {
  return std::all_of(a.values.begin(), a.values.end(), [](float v) { return v >= 0.0f && v <= 1.0f; });
}

// A value in [0, 1] as an unsigned normalized integer of `type_bits` bits keeping only the top
// `bits` (the low ones zero, which the attribute codec stores for free): error at most half of
// 2^(type_bits - bits) units.
std::uint32_t unorm_keep(float v, int type_bits, int bits) {
  const std::uint32_t max = (1u << type_bits) - 1, unit = 1u << (type_bits - bits);
  const std::uint32_t s = std::uint32_t(std::lround(double(v) * max));
  return std::min<std::uint32_t>(max, (s + unit / 2) / unit * unit);
}

Stored unorm(const VertexAttribute& a, int bits) {
  const bool wide = bits > 8;
  const int type_bits = wide ? 16 : 8;
  const std::size_t size = wide ? 2 : 1;
  Stored s =
      shaped(a, wide ? ComponentType::Uint16 : ComponentType::Uint8, true, padded4(size * a.components));
  for (std::size_t i = 0; i < a.count(); ++i)
    for (int k = 0; k < a.components; ++k) {
      const std::uint32_t q = unorm_keep(a.at(i)[k], type_bits, bits);
      if (wide)
        put(s.bytes, i * s.stride + 2 * k, std::uint16_t(q));
      else
        s.bytes[i * s.stride + k] = std::uint8_t(q);
    }
  return s;
}

// Unit vectors (NORMAL, TANGENT's xyz with its w) through the octahedral filter.
Stored octahedral(const VertexAttribute& a, int bits) {
  const bool wide = bits > 8;
  Stored s = shaped(a, wide ? ComponentType::Int16 : ComponentType::Int8, true, wide ? 8 : 4);
  s.filter = MeshoptFilter::Octahedral;
  std::vector<float> unit(4 * a.count());
  for (std::size_t i = 0; i < a.count(); ++i) {
    const float* v = a.at(i);
    const double len = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
    // A zero normal has no direction to keep; +Z stands in for it rather than NaNs.
    for (int k = 0; k < 3; ++k) unit[4 * i + k] = len > 0 ? float(v[k] / len) : (k == 2 ? 1.0f : 0.0f);
    unit[4 * i + 3] = a.components == 4 ? (v[3] < 0 ? -1.0f : 1.0f) : 0.0f;
  }
  meshopt_encodeFilterOct(s.bytes.data(), a.count(), s.stride, bits, unit.data());
  return s;
}

// Weights renormalized to sum to exactly one in the integer type: each rounded to its kept bits,
// the largest absorbing what rounding left over.
Stored weights(const VertexAttribute& a, int bits) {
  Stored s = unorm(a, bits);
  const bool wide = bits > 8;
  const std::uint32_t max = wide ? 65535u : 255u;
  for (std::size_t i = 0; i < a.count(); ++i) {
    const float* v = a.at(i);
    double sum = 0;
    for (int k = 0; k < a.components; ++k) sum += std::max(0.0f, v[k]);
    if (!(sum > 0)) continue;  // no influence at all: left as stored (zeros stay zeros)
    std::int64_t q[4] = {0, 0, 0, 0}, total = 0;
    int largest = 0;
    for (int k = 0; k < a.components; ++k) {
      q[k] = unorm_keep(float(std::max(0.0f, v[k]) / sum), wide ? 16 : 8, bits);
      total += q[k];
      if (v[k] > v[largest]) largest = k;
    }
    q[largest] = std::clamp<std::int64_t>(q[largest] + std::int64_t(max) - total, 0, max);
    for (int k = 0; k < a.components; ++k) {
      if (wide)
        put(s.bytes, i * s.stride + 2 * k, std::uint16_t(q[k]));
      else
        s.bytes[i * s.stride + k] = std::uint8_t(q[k]);
    }
  }
  return s;
}

Stored joints(const VertexAttribute& a) {
  const float top = a.values.empty() ? 0.0f : *std::max_element(a.values.begin(), a.values.end());
  const bool wide = top > 255.0f;
  Stored s = shaped(a, wide ? ComponentType::Uint16 : ComponentType::Uint8, false, wide ? 8 : 4);
  for (std::size_t i = 0; i < a.count(); ++i)
    for (int k = 0; k < a.components; ++k)
      put_component(s.bytes, i * s.stride + k * (wide ? 2 : 1), a.at(i)[k], s.shape.component_type, false);
  return s;
}

bool is_float(const VertexAttribute& a) { return a.component_type == ComponentType::Float; }

void check_grid(const PositionGrid& grid, const VertexAttribute& position) {
  if (!(grid.range > 0) || !std::isfinite(grid.range))
    throw std::invalid_argument("encode_meshopt_primitive: the position grid's range must be positive");
  for (std::size_t i = 0; i < position.values.size(); ++i) {
    const int k = int(i % 3);
    const float v = position.values[i];
    if (!(v >= grid.origin[k] && v <= grid.origin[k] + grid.range))
      throw std::invalid_argument("encode_meshopt_primitive: position " + std::to_string(i / 3) +
                                  " lies outside the shared position grid");
  }
}

void check_primitive(const PrimitiveGeometry& g) {
  if (g.attributes.empty() || g.attributes[0].semantic != "POSITION" || g.attributes[0].components != 3)
    throw MeshIoError("encode_meshopt_primitive: the primitive's first attribute must be a VEC3 POSITION");
  const std::size_t nv = g.num_vertices();
  for (const VertexAttribute& a : g.attributes)
    if (a.components < 1 || a.components > 4 || a.count() != nv ||
        a.values.size() != nv * std::size_t(a.components))
      throw MeshIoError("encode_meshopt_primitive: attribute " + a.semantic + " has " +
                        std::to_string(a.count()) + " values for " + std::to_string(nv) + " vertices");
  if (g.indices.size() % 3 != 0)
    throw MeshIoError("encode_meshopt_primitive: indices are not a triangle list");
  for (std::uint32_t i : g.indices)
    if (i >= nv)
      throw MeshIoError("encode_meshopt_primitive: index " + std::to_string(i) + " is out of range (" +
                        std::to_string(nv) + " vertices)");
}

// Triangles in vertex-cache order and vertices in first-use order, every attribute moved alike.
PrimitiveGeometry reordered(const PrimitiveGeometry& g) {
  PrimitiveGeometry out;
  const std::size_t nv = g.num_vertices();
  std::vector<unsigned int> idx(g.indices.size());
  meshopt_optimizeVertexCache(idx.data(), g.indices.data(), g.indices.size(), nv);
  std::vector<unsigned int> remap(nv);
  const std::size_t kept = meshopt_optimizeVertexFetchRemap(remap.data(), idx.data(), idx.size(), nv);
  out.indices.resize(idx.size());
  meshopt_remapIndexBuffer(out.indices.data(), idx.data(), idx.size(), remap.data());
  for (const VertexAttribute& a : g.attributes) {
    VertexAttribute r = a;
    r.values.assign(kept * std::size_t(a.components), 0.0f);
    for (std::size_t v = 0; v < nv; ++v)
      if (remap[v] != ~0u)
        std::copy(a.at(v), a.at(v) + a.components, r.values.begin() + std::size_t(remap[v]) * a.components);
    out.attributes.push_back(std::move(r));
  }
  return out;
}

}  // namespace

std::size_t MeshoptEncoded::stream_bytes() const {
  std::size_t total = 0;
  for (const MeshoptView& v : views.views) total += v.stream.size();
  return total;
}

MeshoptEncoded encode_meshopt_primitive(const PrimitiveGeometry& input, const MeshoptBits& bits) {
  check_bits(bits.position, 1, 24, "position");
  check_bits(bits.normal, 4, 16, "normal");
  check_bits(bits.tangent, 4, 16, "tangent");
  check_bits(bits.texcoord, 1, 24, "texcoord");
  check_bits(bits.color, 1, 16, "color");
  check_bits(bits.weights, 1, 16, "weights");
  check_primitive(input);
  if (bits.grid) {
    if (!bits.position)
      throw std::invalid_argument("encode_meshopt_primitive: a position grid needs position bits");
    check_grid(*bits.grid, input.attributes[0]);
  }
  const auto start = std::chrono::steady_clock::now();
  const PrimitiveGeometry g = bits.reorder ? reordered(input) : input;
  MeshoptEncoded out;
  std::vector<VertexAttribute> shapes;
  for (const VertexAttribute& a : g.attributes) {
    Stored s;
    if (a.semantic == "POSITION" && bits.position) {
      // A shared grid fixes the exponent from the box alone, so every primitive on it agrees.
      const double range = bits.grid ? bits.grid->range : largest_extent(a);
      double max_abs = largest_magnitude(a);
      if (bits.grid)
        for (int k = 0; k < 3; ++k)
          max_abs = std::max({max_abs, std::fabs(double(bits.grid->origin[k])),
                              std::fabs(double(bits.grid->origin[k]) + bits.grid->range)});
      const int e = grid_exponent(range / (std::ldexp(1.0, bits.position) - 1.0), max_abs);
      out.position_step = std::ldexp(1.0, e);
      s = on_grid(a, e);
    } else if ((a.semantic == "NORMAL" || a.semantic == "TANGENT") &&
               (a.semantic == "NORMAL" ? bits.normal : bits.tangent)) {
      s = octahedral(a, a.semantic == "NORMAL" ? bits.normal : bits.tangent);
    } else if (starts_with(a.semantic, "TEXCOORD_") && bits.texcoord && is_float(a)) {
      if (bits.texcoord <= 16 && in_unit_range(a))
        s = unorm(a, bits.texcoord);
      else
        s = on_grid(a, grid_exponent(largest_extent(a) / (std::ldexp(1.0, bits.texcoord) - 1.0),
                                     largest_magnitude(a)));
    } else if (starts_with(a.semantic, "COLOR_") && bits.color && is_float(a) && in_unit_range(a)) {
      s = unorm(a, bits.color);
    } else if (starts_with(a.semantic, "WEIGHTS_") && bits.weights && (is_float(a) || a.normalized)) {
      s = weights(a, bits.weights);
    } else if (starts_with(a.semantic, "JOINTS_")) {
      s = joints(a);
    } else {
      s = exact(a);
    }
    out.views.views.push_back(attribute_view(s.bytes, a.count(), s.stride, s.filter, 34962));
    shapes.push_back(std::move(s.shape));
  }
  out.views.views.push_back(triangle_view(g.indices, g.num_vertices()));
  out.encode_seconds = seconds_since(start);
  const auto decode_start = std::chrono::steady_clock::now();
  out.decoded = decode_meshopt_primitive(out.views, shapes);
  out.decode_seconds = seconds_since(decode_start);
  return out;
}

PrimitiveGeometry decode_meshopt_primitive(const MeshoptPrimitive& m,
                                           const std::vector<VertexAttribute>& shapes) {
  if (m.views.size() != shapes.size() + 1)
    throw MeshIoError("meshopt primitive: " + std::to_string(m.views.size()) + " views for " +
                      std::to_string(shapes.size()) + " attributes and the indices");
  PrimitiveGeometry g;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const MeshoptView& view = m.views[i];
    const std::vector<std::uint8_t> bytes = decode_view(view);
    VertexAttribute a = shapes[i];
    const std::size_t size = type_bytes(a.component_type);
    if (size * a.components > view.byte_stride)
      throw MeshIoError("meshopt primitive: attribute " + a.semantic + " is wider than its view's stride");
    a.values.resize(view.count * a.components);
    for (std::size_t v = 0; v < view.count; ++v)
      for (int k = 0; k < a.components; ++k)
        a.values[v * a.components + k] =
            decode_component(reinterpret_cast<const char*>(bytes.data()) + v * view.byte_stride + k * size,
                             static_cast<int>(a.component_type), a.normalized);
    g.attributes.push_back(std::move(a));
  }
  const MeshoptView& iv = m.views.back();
  const std::vector<std::uint8_t> bytes = decode_view(iv);
  g.indices.resize(iv.count);
  for (std::size_t i = 0; i < iv.count; ++i) {
    if (iv.byte_stride == 2) {
      std::uint16_t v;
      std::memcpy(&v, bytes.data() + 2 * i, 2);
      g.indices[i] = v;
    } else {
      std::memcpy(&g.indices[i], bytes.data() + 4 * i, 4);
    }
  }
  return g;
}

}  // namespace jt::codecs
