#include "core/draco_primitive.h"

#include <draco/attributes/point_attribute.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/mesh_io.h"

namespace jt {
namespace {

draco::DataType draco_type(ComponentType t) {
  switch (t) {
    case ComponentType::Int8:
      return draco::DT_INT8;
    case ComponentType::Uint8:
      return draco::DT_UINT8;
    case ComponentType::Int16:
      return draco::DT_INT16;
    case ComponentType::Uint16:
      return draco::DT_UINT16;
    case ComponentType::Uint32:
      return draco::DT_UINT32;
    case ComponentType::Float:
      return draco::DT_FLOAT32;
  }
  return draco::DT_INVALID;
}

draco::GeometryAttribute::Type draco_semantic(const std::string& s) {
  if (s == "POSITION") return draco::GeometryAttribute::POSITION;
  if (s == "NORMAL") return draco::GeometryAttribute::NORMAL;
  if (s.rfind("TEXCOORD_", 0) == 0) return draco::GeometryAttribute::TEX_COORD;
  if (s.rfind("COLOR_", 0) == 0) return draco::GeometryAttribute::COLOR;
  return draco::GeometryAttribute::GENERIC;
}

// The scale the glTF reader divides a normalized integer by. uint32 has none: glTF does not allow
// normalized uint32, and the reader decodes it as a plain integer.
double normalized_scale(ComponentType t) {
  switch (t) {
    case ComponentType::Int8:
      return 127.0;
    case ComponentType::Uint8:
      return 255.0;
    case ComponentType::Int16:
      return 32767.0;
    case ComponentType::Uint16:
      return 65535.0;
    default:
      return 1.0;
  }
}

bool is_signed(ComponentType t) { return t == ComponentType::Int8 || t == ComponentType::Int16; }

// Range of the integer component types, as doubles (every bound is exact in a double).
void integer_range(ComponentType t, double& lo, double& hi) {
  switch (t) {
    case ComponentType::Int8:
      lo = -128, hi = 127;
      return;
    case ComponentType::Uint8:
      lo = 0, hi = 255;
      return;
    case ComponentType::Int16:
      lo = -32768, hi = 32767;
      return;
    case ComponentType::Uint16:
      lo = 0, hi = 65535;
      return;
    default:
      lo = 0, hi = 4294967295.0;
      return;
  }
}

template <class T>
void store(std::uint8_t* out, double v) {
  const T t = static_cast<T>(v);
  std::memcpy(out, &t, sizeof(T));
}

// One raw component of a Draco value (integers as their integer values).
template <class T>
double load(const std::uint8_t* p) {
  T t;
  std::memcpy(&t, p, sizeof(T));
  return static_cast<double>(t);
}

bool load_component(const std::uint8_t* p, draco::DataType dt, double& v) {
  switch (dt) {
    case draco::DT_INT8:
      v = load<std::int8_t>(p);
      return true;
    case draco::DT_UINT8:
      v = load<std::uint8_t>(p);
      return true;
    case draco::DT_INT16:
      v = load<std::int16_t>(p);
      return true;
    case draco::DT_UINT16:
      v = load<std::uint16_t>(p);
      return true;
    case draco::DT_INT32:
      v = load<std::int32_t>(p);
      return true;
    case draco::DT_UINT32:
      v = load<std::uint32_t>(p);
      return true;
    case draco::DT_FLOAT32:
      v = load<float>(p);
      return true;
    case draco::DT_FLOAT64:
      v = load<double>(p);
      return true;
    default:
      return false;
  }
}

bool is_float(draco::DataType dt) { return dt == draco::DT_FLOAT32 || dt == draco::DT_FLOAT64; }

// Largest value of a Draco integer type, for a float accessor fed by a normalized Draco integer
// (another encoder's choice; ours always matches the accessor).
double draco_normalized_scale(draco::DataType dt) {
  switch (dt) {
    case draco::DT_INT8:
      return 127.0;
    case draco::DT_UINT8:
      return 255.0;
    case draco::DT_INT16:
      return 32767.0;
    case draco::DT_UINT16:
      return 65535.0;
    default:
      return 1.0;
  }
}

}  // namespace

std::unique_ptr<draco::Mesh> primitive_to_draco(const PrimitiveGeometry& g, DracoAttributeIds& ids) {
  ids.clear();
  if (g.attributes.empty() || g.attributes.front().semantic != "POSITION")
    throw MeshIoError("primitive: POSITION must be the first attribute");
  const std::size_t n = g.num_vertices();
  if (n > std::numeric_limits<std::uint32_t>::max() / 2 || g.indices.size() % 3 != 0)
    throw MeshIoError("primitive: " + std::to_string(n) + " vertices / " + std::to_string(g.indices.size()) +
                      " indices cannot form a Draco mesh");
  auto dm = std::make_unique<draco::Mesh>();
  dm->set_num_points(static_cast<std::uint32_t>(n));
  const std::size_t nf = g.num_triangles();
  dm->SetNumFaces(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    draco::Mesh::Face face;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = g.indices[3 * f + k];
      if (i >= n)
        throw MeshIoError("primitive: triangle " + std::to_string(f) + " uses vertex " + std::to_string(i) +
                          " of " + std::to_string(n));
      face[k] = draco::PointIndex(i);
    }
    dm->SetFace(draco::FaceIndex(static_cast<std::uint32_t>(f)), face);
  }

  for (std::size_t a = 0; a < g.attributes.size(); ++a) {
    const VertexAttribute& va = g.attributes[a];
    if (va.components < 1 || va.components > 4 || va.values.size() != n * std::size_t(va.components))
      throw MeshIoError("primitive: " + va.semantic + " has " + std::to_string(va.values.size()) +
                        " values, expected " + std::to_string(n) + " x " + std::to_string(va.components));
    const draco::DataType dt = draco_type(va.component_type);
    if (dt == draco::DT_INVALID)
      throw MeshIoError("primitive: " + va.semantic + " has an unknown component type");
    const bool integer = va.component_type != ComponentType::Float;
    const bool normalized = integer && va.normalized;
    const std::size_t size = draco::DataTypeLength(dt);
    draco::GeometryAttribute ga;
    ga.Init(draco_semantic(va.semantic), nullptr, static_cast<std::uint8_t>(va.components), dt, normalized,
            static_cast<std::int64_t>(size) * va.components, 0);
    const int att = dm->AddAttribute(ga, /*identity_mapping=*/true, static_cast<std::uint32_t>(n));
    draco::PointAttribute* pa = dm->attribute(att);
    pa->set_unique_id(static_cast<std::uint32_t>(a));
    ids.emplace_back(va.semantic, static_cast<std::uint32_t>(a));

    if (n == 0) continue;
    if (!integer) {
      // Same layout as the float array: one copy.
      std::memcpy(pa->GetAddress(draco::AttributeValueIndex(0)), va.values.data(),
                  va.values.size() * sizeof(float));
      continue;
    }
    // The inverse of the reader's decoding; the value must round back to an integer of the type
    // (exactly, when not normalized) or the conversion would silently change the attribute.
    const double scale = normalized ? normalized_scale(va.component_type) : 1.0;
    double lo, hi;
    integer_range(va.component_type, lo, hi);
    std::uint8_t* out = pa->GetAddress(draco::AttributeValueIndex(0));
    for (std::size_t i = 0; i < va.values.size(); ++i, out += size) {
      const double x = double(va.values[i]) * scale;
      const double r = std::round(x);
      if (!(r >= lo && r <= hi) || (scale == 1.0 && r != x))
        throw MeshIoError("primitive: " + va.semantic + " value " + std::to_string(va.values[i]) +
                          " does not fit its component type");
      switch (va.component_type) {
        case ComponentType::Int8:
          store<std::int8_t>(out, r);
          break;
        case ComponentType::Uint8:
          store<std::uint8_t>(out, r);
          break;
        case ComponentType::Int16:
          store<std::int16_t>(out, r);
          break;
        case ComponentType::Uint16:
          store<std::uint16_t>(out, r);
          break;
        default:
          store<std::uint32_t>(out, r);
          break;
      }
    }
  }
  return dm;
}

PrimitiveGeometry primitive_from_draco(const draco::Mesh& dm, const DracoAttributeIds& ids,
                                       const std::vector<VertexAttribute>& templates,
                                       const std::string& name) {
  const std::size_t n = dm.num_points();
  const std::size_t nf = dm.num_faces();
  PrimitiveGeometry g;
  g.attributes.reserve(templates.size());
  for (const VertexAttribute& t : templates) {
    const auto id =
        std::find_if(ids.begin(), ids.end(), [&](const auto& p) { return p.first == t.semantic; });
    if (id == ids.end()) throw MeshIoError(name + ": no Draco attribute id for " + t.semantic);
    const draco::PointAttribute* pa = dm.GetAttributeByUniqueId(id->second);
    if (!pa)
      throw MeshIoError(name + ": " + t.semantic + ": the Draco stream has no attribute with id " +
                        std::to_string(id->second));
    if (t.components < 1 || t.components > 4 || pa->num_components() < t.components)
      throw MeshIoError(name + ": " + t.semantic + ": Draco attribute has " +
                        std::to_string(int(pa->num_components())) + " components, the accessor declares " +
                        std::to_string(t.components));
    const draco::DataType dt = pa->data_type();
    const bool integer = t.component_type != ComponentType::Float;
    if (integer && is_float(dt))
      throw MeshIoError(name + ": " + t.semantic +
                        ": Draco stores floats where the accessor declares integers");
    const std::size_t csize = draco::DataTypeLength(dt);
    if (csize == 0 || dt == draco::DT_BOOL)
      throw MeshIoError(name + ": " + t.semantic + ": unsupported Draco data type");
    double scale = 1.0;
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    if (integer) {
      integer_range(t.component_type, lo, hi);
      if (t.normalized) scale = normalized_scale(t.component_type);
    } else if (!is_float(dt) && pa->normalized()) {
      scale = draco_normalized_scale(dt);
    }
    const bool clamp_low = integer ? (t.normalized && is_signed(t.component_type)) : !is_float(dt);

    VertexAttribute out;
    out.semantic = t.semantic;
    out.components = t.components;
    out.component_type = t.component_type;
    out.normalized = integer && t.normalized;
    out.values.resize(n * std::size_t(t.components));
    const std::size_t nvals = pa->size();
    for (std::size_t p = 0; p < n; ++p) {
      const draco::AttributeValueIndex avi =
          pa->mapped_index(draco::PointIndex(static_cast<std::uint32_t>(p)));
      if (avi.value() >= nvals)
        throw MeshIoError(name + ": " + t.semantic + ": Draco point " + std::to_string(p) + " has no value");
      const std::uint8_t* src = pa->GetAddress(avi);
      for (int c = 0; c < t.components; ++c) {
        double v = 0;
        load_component(src + c * csize, dt, v);
        if (!(v >= lo && v <= hi))
          throw MeshIoError(name + ": " + t.semantic + ": Draco value " + std::to_string(v) +
                            " does not fit the accessor's component type");
        v /= scale;
        // The glTF rule for signed normalized integers: the most negative value also means -1.
        if (clamp_low && scale != 1.0) v = std::max(v, -1.0);
        out.values[p * std::size_t(t.components) + std::size_t(c)] = static_cast<float>(v);
      }
    }
    g.attributes.push_back(std::move(out));
  }

  g.indices.resize(nf * 3);
  for (std::size_t f = 0; f < nf; ++f) {
    const draco::Mesh::Face& face = dm.face(draco::FaceIndex(static_cast<std::uint32_t>(f)));
    for (int k = 0; k < 3; ++k) {
      if (face[k].value() >= n)
        throw MeshIoError(name + ": Draco face " + std::to_string(f) + " refers to point " +
                          std::to_string(face[k].value()) + " of " + std::to_string(n));
      g.indices[3 * f + k] = face[k].value();
    }
  }
  return g;
}

}  // namespace jt
