#include "tuner/position_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jt::tuner {

PositionGridPlan plan_position_grid(const GltfAsset& asset, const std::vector<PrimitiveGeometry>& inputs) {
  PositionGridPlan plan;
  const std::size_t n_meshes = asset.doc.contains("meshes") ? asset.doc["meshes"].size() : 0;
  plan.meshes.assign(n_meshes, {});
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
    lo[k] = std::numeric_limits<double>::max(), hi[k] = std::numeric_limits<double>::lowest();
  for (std::size_t i = 0; i < asset.primitives.size(); ++i) {
    const AssetPrimitive& p = asset.primitives[i];
    if (!p.tuned || inputs[i].attributes.front().component_type != ComponentType::Float) continue;
    PositionGridPlan::MeshFrame& f = plan.meshes[p.mesh];
    const VertexAttribute& pos = inputs[i].attributes.front();
    for (std::size_t v = 0; v < pos.count(); ++v)
      for (int k = 0; k < 3; ++k) {
        f.local_min[k] = f.used || v ? std::min(f.local_min[k], double(pos.at(v)[k])) : pos.at(v)[k];
        f.local_max[k] = f.used || v ? std::max(f.local_max[k], double(pos.at(v)[k])) : pos.at(v)[k];
      }
    f.used = true;
    f.scale = std::numeric_limits<double>::max();
    for (const MeshInstance& inst : asset.instances) {
      if (inst.mesh != p.mesh) continue;
      for (std::size_t v = 0; v < pos.count(); ++v) {
        const Eigen::Vector4d w = inst.world * Eigen::Vector4d(pos.at(v)[0], pos.at(v)[1], pos.at(v)[2], 1.0);
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], w[k]), hi[k] = std::max(hi[k], w[k]);
      }
    }
  }
  // The smallest-scale instance of each mesh, and whether it is a uniform scale plus translation.
  for (const MeshInstance& inst : asset.instances) {
    if (inst.mesh >= n_meshes || !plan.meshes[inst.mesh].used) continue;
    PositionGridPlan::MeshFrame& f = plan.meshes[inst.mesh];
    const Eigen::Matrix3d linear = inst.world.topLeftCorner<3, 3>();
    const double s = linear.colwise().norm().minCoeff();
    if (!(s > 0.0) || s >= f.scale) continue;
    f.scale = s;
    f.aligned = (linear - s * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-12 * s;
    for (int k = 0; k < 3; ++k) f.translation[k] = inst.world(k, 3);
  }
  for (PositionGridPlan::MeshFrame& f : plan.meshes)
    if (f.used && f.scale == std::numeric_limits<double>::max()) f.scale = 1.0;  // drawn by no node
  double side = 0.0;
  for (int k = 0; k < 3; ++k) side = std::max(side, hi[k] - lo[k]);
  // A margin of a millionth of the side keeps every position inside the grid after the float
  // rounding of origin and range.
  const double margin = 1e-6 * side;
  for (int k = 0; k < 3; ++k) plan.world_min[k] = lo[k] - margin;
  plan.world_side = side + 2 * margin;
  return plan;
}

std::optional<MeshGrid> mesh_grid(const PositionGridPlan& plan, std::size_t mesh, int qp) {
  if (mesh >= plan.meshes.size() || !plan.meshes[mesh].used || !(plan.world_side > 0.0)) return std::nullopt;
  const PositionGridPlan::MeshFrame& f = plan.meshes[mesh];
  const double step = plan.world_side / (std::ldexp(1.0, qp) - 1.0) / f.scale;
  double origin[3];
  for (int k = 0; k < 3; ++k) {
    origin[k] = f.aligned ? (plan.world_min[k] - f.translation[k]) / f.scale : f.local_min[k];
    // A rotated or mirrored smallest instance: start the lattice at whole steps below the box.
    if (f.local_min[k] < origin[k]) origin[k] -= std::ceil((origin[k] - f.local_min[k]) / step) * step;
  }
  double steps = 0.0;
  for (int k = 0; k < 3; ++k) steps = std::max(steps, std::ceil((f.local_max[k] - origin[k]) / step));
  MeshGrid out;
  out.bits = f.aligned ? qp : std::max(qp, int(std::ceil(std::log2(steps + 1.0))));
  out.bits = std::min(out.bits, 30);
  for (int k = 0; k < 3; ++k) {
    out.grid.origin[k] = static_cast<float>(origin[k]);
    // Float rounding must not put the box's corner above its lowest position.
    while (double(out.grid.origin[k]) > f.local_min[k])
      out.grid.origin[k] = std::nextafter(out.grid.origin[k], -std::numeric_limits<float>::max());
  }
  out.grid.range = static_cast<float>(step * (std::ldexp(1.0, out.bits) - 1.0));
  for (int k = 0; k < 3; ++k)
    while (out.grid.origin[k] + out.grid.range < static_cast<float>(f.local_max[k]))
      out.grid.range = std::nextafter(out.grid.range, std::numeric_limits<float>::max());
  return out;
}

}  // namespace jt::tuner
