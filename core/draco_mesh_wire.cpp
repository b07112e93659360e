#include "core/draco_mesh_wire.h"

#include <draco/attributes/point_attribute.h>

#include <cstring>
#include <type_traits>

#include "core/mesh_io.h"

namespace jt {
namespace {

template <typename T>
void put(std::string& out, T value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

class WireReader {
 public:
  WireReader(std::string_view wire, const std::string& name) : rest_(wire), name_(name) {}

  template <typename T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof value).data(), sizeof value);
    return value;
  }
  std::string_view take(std::size_t bytes) {
    if (bytes > rest_.size()) throw MeshIoError(name_ + ": decoded Draco mesh arrived cut short");
    const std::string_view head = rest_.substr(0, bytes);
    rest_.remove_prefix(bytes);
    return head;
  }
  void expect_end() const {
    if (!rest_.empty()) throw MeshIoError(name_ + ": decoded Draco mesh arrived with trailing bytes");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw MeshIoError(name_ + ": decoded Draco mesh: " + what);
  }

 private:
  std::string_view rest_;
  const std::string& name_;
};

}  // namespace

std::string draco_mesh_to_wire(const draco::Mesh& mesh) {
  std::string out;
  const std::uint32_t num_faces = mesh.num_faces();
  put<std::uint32_t>(out, mesh.num_points());
  put<std::uint32_t>(out, num_faces);
  const std::size_t faces_at = out.size();
  out.resize(faces_at + std::size_t(num_faces) * 12);
  for (std::uint32_t f = 0; f < num_faces; ++f) {
    const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
    const std::uint32_t corner[3] = {face[0].value(), face[1].value(), face[2].value()};
    std::memcpy(out.data() + faces_at + std::size_t(f) * 12, corner, sizeof corner);
  }
  put<std::int32_t>(out, mesh.num_attributes());
  for (int a = 0; a < mesh.num_attributes(); ++a) {
    const draco::PointAttribute& att = *mesh.attribute(a);
    put<std::int32_t>(out, att.attribute_type());
    put<std::uint32_t>(out, att.unique_id());
    put<std::uint8_t>(out, att.num_components());
    put<std::int32_t>(out, att.data_type());
    put<std::uint8_t>(out, att.normalized());
    const std::uint64_t values = att.size();
    const auto stride = static_cast<std::uint64_t>(att.byte_stride());
    put<std::uint64_t>(out, values);
    put<std::uint64_t>(out, stride);
    // Value i sits at offset + i * stride in the attribute's buffer: one contiguous run.
    if (values > 0)
      out.append(reinterpret_cast<const char*>(att.GetAddress(draco::AttributeValueIndex(0))),
                 values * stride);
    put<std::uint8_t>(out, att.is_mapping_identity());
    if (!att.is_mapping_identity()) {
      const std::uint64_t map_size = att.indices_map_size();
      put<std::uint64_t>(out, map_size);
      const std::size_t at = out.size();
      out.resize(at + map_size * 4);
      for (std::uint32_t p = 0; p < map_size; ++p) {
        const std::uint32_t value = att.mapped_index(draco::PointIndex(p)).value();
        std::memcpy(out.data() + at + std::size_t(p) * 4, &value, 4);
      }
    }
  }
  return out;
}

std::unique_ptr<draco::Mesh> draco_mesh_from_wire(std::string_view wire, const std::string& name) {
  WireReader in(wire, name);
  auto mesh = std::make_unique<draco::Mesh>();
  const auto num_points = in.get<std::uint32_t>();
  const auto num_faces = in.get<std::uint32_t>();
  mesh->set_num_points(num_points);
  const std::string_view faces = in.take(std::size_t(num_faces) * 12);
  mesh->SetNumFaces(num_faces);
  for (std::uint32_t f = 0; f < num_faces; ++f) {
    std::uint32_t corner[3];
    std::memcpy(corner, faces.data() + std::size_t(f) * 12, sizeof corner);
    mesh->SetFace(draco::FaceIndex(f),
                  {draco::PointIndex(corner[0]), draco::PointIndex(corner[1]), draco::PointIndex(corner[2])});
  }
  const auto num_attributes = in.get<std::int32_t>();
  if (num_attributes < 0) in.fail("negative attribute count");
  for (std::int32_t a = 0; a < num_attributes; ++a) {
    const auto type = in.get<std::int32_t>();
    const auto unique_id = in.get<std::uint32_t>();
    const auto components = in.get<std::uint8_t>();
    const auto data_type = in.get<std::int32_t>();
    const auto normalized = in.get<std::uint8_t>();
    const auto values = in.get<std::uint64_t>();
    const auto stride = in.get<std::uint64_t>();
    if (type < draco::GeometryAttribute::INVALID ||
        type >= draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT || data_type <= draco::DT_INVALID ||
        data_type >= draco::DT_TYPES_COUNT || components == 0 ||
        stride != components * std::uint64_t(draco::DataTypeLength(static_cast<draco::DataType>(data_type))))
      in.fail("attribute " + std::to_string(a) + " has an impossible layout");
    if (stride != 0 && values > wire.size() / stride)
      in.fail("attribute " + std::to_string(a) + " is cut short");
    const std::string_view bytes = in.take(values * stride);
    draco::GeometryAttribute ga;
    ga.Init(static_cast<draco::GeometryAttribute::Type>(type), nullptr, components,
            static_cast<draco::DataType>(data_type), normalized != 0, static_cast<std::int64_t>(stride), 0);
    auto att = std::make_unique<draco::PointAttribute>(ga);
    if (!att->Reset(values)) in.fail("attribute " + std::to_string(a) + " cannot hold its values");
    if (!bytes.empty()) att->buffer()->Write(0, bytes.data(), bytes.size());
    if (in.get<std::uint8_t>() != 0) {
      att->SetIdentityMapping();
    } else {
      const auto map_size = in.get<std::uint64_t>();
      if (map_size > wire.size() / 4) in.fail("attribute " + std::to_string(a) + " mapping is cut short");
      const std::string_view map = in.take(map_size * 4);
      att->SetExplicitMapping(map_size);
      for (std::uint64_t p = 0; p < map_size; ++p) {
        std::uint32_t value;
        std::memcpy(&value, map.data() + p * 4, 4);
        att->SetPointMapEntry(draco::PointIndex(static_cast<std::uint32_t>(p)),
                              draco::AttributeValueIndex(value));
      }
    }
    // Adding numbers the attribute by its position; the stream's own id is what glTF refers to.
    const int id = mesh->AddAttribute(std::move(att));
    mesh->attribute(id)->set_unique_id(unique_id);
  }
  in.expect_end();
  return mesh;
}

}  // namespace jt
