#include "core/draco_convert.h"

#include <draco/attributes/point_attribute.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "core/mesh_io.h"

namespace jt {
namespace {

int add_attribute(draco::Mesh& dm, draco::GeometryAttribute::Type type, int components, draco::DataType dt,
                  bool normalized, std::size_t values) {
  draco::GeometryAttribute ga;
  ga.Init(type, nullptr, static_cast<std::uint8_t>(components), dt, normalized,
          static_cast<std::int64_t>(draco::DataTypeLength(dt)) * components, 0);
  return dm.AddAttribute(ga, /*identity_mapping=*/false, static_cast<std::uint32_t>(values));
}

}  // namespace

std::unique_ptr<draco::Mesh> to_draco_mesh(const Mesh& mesh) {
  const std::size_t nf = mesh.faces.size();
  if (nf * 3 > std::numeric_limits<std::uint32_t>::max() / 2 || mesh.positions.size() > UINT32_MAX / 2)
    throw MeshIoError("mesh too large for Draco (" + std::to_string(nf) + " faces)");
  auto dm = std::make_unique<draco::Mesh>();
  const std::size_t corners = nf * 3;
  dm->set_num_points(static_cast<std::uint32_t>(corners));
  dm->SetNumFaces(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto c = static_cast<std::uint32_t>(3 * f);
    dm->SetFace(draco::FaceIndex(static_cast<std::uint32_t>(f)),
                {draco::PointIndex(c), draco::PointIndex(c + 1), draco::PointIndex(c + 2)});
  }

  // Each attribute keeps its own values and maps every corner (point) to one of them.
  auto map_corners = [&](draco::PointAttribute* pa, const std::vector<Tri>& index) {
    pa->SetExplicitMapping(corners);
    for (std::size_t f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        pa->SetPointMapEntry(draco::PointIndex(static_cast<std::uint32_t>(3 * f + k)),
                             draco::AttributeValueIndex(index[f][k]));
  };

  {
    const int id = add_attribute(*dm, draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32, false,
                                 mesh.positions.size());
    draco::PointAttribute* pa = dm->attribute(id);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const std::array<float, 3> p = {float(mesh.positions[v].x()), float(mesh.positions[v].y()),
                                      float(mesh.positions[v].z())};
      pa->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(v)), p.data());
    }
    map_corners(pa, mesh.faces);
  }
  // Normals and texture coordinates: float vectors with their own per-corner index triples.
  auto add_float_corners = [&](draco::GeometryAttribute::Type type, const auto& values,
                               const std::vector<Tri>& index) {
    const int components = static_cast<int>(values.front().size());
    draco::PointAttribute* pa =
        dm->attribute(add_attribute(*dm, type, components, draco::DT_FLOAT32, false, values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
      pa->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), values[i].data());
    map_corners(pa, index);
  };
  if (mesh.has_normals())
    add_float_corners(draco::GeometryAttribute::NORMAL, mesh.normals, mesh.normal_faces);
  if (mesh.has_texcoords())
    add_float_corners(draco::GeometryAttribute::TEX_COORD, mesh.texcoords, mesh.texcoord_faces);
  if (mesh.has_colors()) {
    const int id =
        add_attribute(*dm, draco::GeometryAttribute::COLOR, 3, draco::DT_UINT8, true, mesh.colors.size());
    draco::PointAttribute* pa = dm->attribute(id);
    for (std::size_t i = 0; i < mesh.colors.size(); ++i) {
      std::array<std::uint8_t, 3> rgb;
      for (int k = 0; k < 3; ++k)
        rgb[k] = static_cast<std::uint8_t>(std::lround(std::clamp(mesh.colors[i][k], 0.0f, 1.0f) * 255.0f));
      pa->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), rgb.data());
    }
    map_corners(pa, mesh.faces);  // per vertex: indexed like the positions
  }
  // Corners sharing every attribute index become one point: the connectivity Draco encodes.
  dm->DeduplicatePointIds();
  return dm;
}

Mesh from_draco_mesh(const draco::Mesh& dm, const std::string& name) {
  const draco::PointAttribute* pos = dm.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!pos || pos->num_components() < 3)
    throw MeshIoError(name + ": Draco mesh has no 3D position attribute");
  const std::size_t num_points = dm.num_points();
  const std::size_t nf = dm.num_faces();

  // Position value of every point, checked, then welded by sorting equal values together.
  const std::size_t nvals = pos->size();
  std::vector<std::uint32_t> point_value(num_points);
  for (std::size_t p = 0; p < num_points; ++p) {
    const draco::AttributeValueIndex avi =
        pos->mapped_index(draco::PointIndex(static_cast<std::uint32_t>(p)));
    if (avi.value() >= nvals)
      throw MeshIoError(name + ": Draco point " + std::to_string(p) + " has no position");
    point_value[p] = avi.value();
  }
  std::vector<std::array<float, 3>> values(nvals);
  for (std::size_t i = 0; i < nvals; ++i)
    if (!pos->ConvertValue<float>(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), 3,
                                  values[i].data()))
      throw MeshIoError(name + ": Draco position " + std::to_string(i) + " cannot be read as float");
  // NaN would break the welding sort's ordering.
  for (std::size_t i = 0; i < nvals; ++i)
    for (float c : values[i])
      if (!std::isfinite(c))
        throw MeshIoError(name + ": Draco position " + std::to_string(i) + " is not finite");

  std::vector<char> used(nvals, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const draco::Mesh::Face& face = dm.face(draco::FaceIndex(static_cast<std::uint32_t>(f)));
    for (int k = 0; k < 3; ++k) {
      if (face[k].value() >= num_points)
        throw MeshIoError(name + ": Draco face " + std::to_string(f) + " refers to a missing point");
      used[point_value[face[k].value()]] = 1;
    }
  }
  std::vector<std::uint32_t> order;
  order.reserve(nvals);
  for (std::uint32_t i = 0; i < nvals; ++i)
    if (used[i]) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return values[a] < values[b] || (values[a] == values[b] && a < b);
  });
  // Vertices are numbered in order of first appearance among the values, so the result does not
  // depend on the sort, only on the input order.
  std::vector<std::uint32_t> weld(nvals, UINT32_MAX);
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && values[order[j]] == values[order[i]]) ++j;
    for (std::size_t k = i; k < j; ++k) weld[order[k]] = order[i];  // smallest value index of the group
    i = j;
  }
  std::vector<std::uint32_t> vertex_of_value(nvals, UINT32_MAX);
  Mesh out;
  for (std::uint32_t i = 0; i < nvals; ++i) {
    if (!used[i] || weld[i] != i) continue;
    vertex_of_value[i] = static_cast<std::uint32_t>(out.positions.size());
    out.positions.emplace_back(values[i][0], values[i][1], values[i][2]);
  }
  out.faces.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const draco::Mesh::Face& face = dm.face(draco::FaceIndex(static_cast<std::uint32_t>(f)));
    for (int k = 0; k < 3; ++k) out.faces[f][k] = vertex_of_value[weld[point_value[face[k].value()]]];
  }

  // Per-corner attributes keep Draco's own value indexing.
  auto corner_attribute = [&](draco::GeometryAttribute::Type type, int comps, auto& values_out,
                              std::vector<Tri>& index_out) {
    const draco::PointAttribute* pa = dm.GetNamedAttribute(type);
    if (!pa || pa->num_components() < comps) return;
    values_out.resize(pa->size());
    for (std::size_t i = 0; i < pa->size(); ++i)
      if (!pa->ConvertValue<float>(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), comps,
                                   values_out[i].data()))
        throw MeshIoError(name + ": Draco attribute value " + std::to_string(i) + " cannot be read");
    index_out.resize(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      const draco::Mesh::Face& face = dm.face(draco::FaceIndex(static_cast<std::uint32_t>(f)));
      for (int k = 0; k < 3; ++k) {
        const auto avi = pa->mapped_index(face[k]).value();
        if (avi >= pa->size()) throw MeshIoError(name + ": Draco attribute index out of range");
        index_out[f][k] = avi;
      }
    }
  };
  corner_attribute(draco::GeometryAttribute::NORMAL, 3, out.normals, out.normal_faces);
  corner_attribute(draco::GeometryAttribute::TEX_COORD, 2, out.texcoords, out.texcoord_faces);

  if (const draco::PointAttribute* col = dm.GetNamedAttribute(draco::GeometryAttribute::COLOR);
      col && col->num_components() >= 3) {
    out.colors.assign(out.positions.size(), Vec3f::Zero());
    for (std::size_t f = 0; f < nf; ++f) {
      const draco::Mesh::Face& face = dm.face(draco::FaceIndex(static_cast<std::uint32_t>(f)));
      for (int k = 0; k < 3; ++k) {
        const auto avi = col->mapped_index(face[k]);
        if (avi.value() >= col->size()) throw MeshIoError(name + ": Draco colour index out of range");
        float rgb[4] = {0, 0, 0, 0};
        col->ConvertValue<float>(avi, 3, rgb);
        out.colors[out.faces[f][k]] = Vec3f(rgb[0], rgb[1], rgb[2]);
      }
    }
  }
  return out;
}

}  // namespace jt
