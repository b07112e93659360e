// Skinned displacement from decoded weights, at the given poses and bent (glTF 2.0 §3.7.3; see the
// header for the bound).
#include "codecs/skin_weight_error.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/mesh_io.h"

namespace jt::codecs {

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// A vertex's influences, at most 4 per set and 4 sets kept on the stack.
constexpr int kMaxInfluences = 16;
struct Influences {
  int count = 0;
  int joint[kMaxInfluences];
  double weight[kMaxInfluences];  // divided by the vertex's sum
};

// The vertex's weights as viewers use them: divided by their sum; all zero: the first slot's joint
// alone (VertexSkinning's and three.js's normalizeSkinWeights's fallback).
void gather(const std::vector<const VertexAttribute*>& joints,
            const std::vector<const VertexAttribute*>& weights, std::size_t v, Influences& out) {
  out.count = 0;
  double total = 0.0;
  for (std::size_t s = 0; s < joints.size() && out.count + 4 <= kMaxInfluences; ++s)
    for (int k = 0; k < 4; ++k) {
      const float w = weights[s]->at(v)[k];
      if (w == 0.0f) continue;
      out.joint[out.count] = int(joints[s]->at(v)[k]);
      out.weight[out.count++] = w;
      total += w;
    }
  if (total > 0.0 && std::isfinite(total)) {
    for (int i = 0; i < out.count; ++i) out.weight[i] /= total;
    return;
  }
  out.count = 1;
  out.joint[0] = int(joints.front()->at(v)[0]);
  out.weight[0] = 1.0;
}

}  // namespace

SkinnedWeightError::SkinnedWeightError(const PrimitiveGeometry& g, std::vector<SkinPalette> palettes,
                                       double bend_deg, std::string label)
    : palettes_(std::move(palettes)),
      bend_factor_(2.0 * std::sin(bend_deg * 3.14159265358979323846 / 360.0)),
      label_(std::move(label)) {
  for (const VertexAttribute& a : g.attributes)
    if (a.semantic == "POSITION" || starts_with(a.semantic, "JOINTS_") || starts_with(a.semantic, "WEIGHTS_"))
      skin_.attributes.push_back(a);
  const VertexAttribute* position = skin_.find("POSITION");
  if (!position || position->components != 3)
    throw MeshIoError(label_ + ": skinned, but has no VEC3 POSITION");
  for (int set = 0;; ++set) {
    const VertexAttribute* j = skin_.find("JOINTS_" + std::to_string(set));
    const VertexAttribute* w = skin_.find("WEIGHTS_" + std::to_string(set));
    if (!j && !w) break;
    if (!j || !w || j->components != 4 || w->components != 4 || j->count() != position->count() ||
        w->count() != position->count())
      throw MeshIoError(label_ + ": JOINTS_" + std::to_string(set) + " / WEIGHTS_" + std::to_string(set) +
                        " are not one VEC4 pair per vertex");
    for (const SkinPalette& p : palettes_)
      for (float v : j->values)
        if (!(v >= 0.0f) || v >= float(p.joints->size()))
          throw MeshIoError(label_ + ": JOINTS_" + std::to_string(set) + " value " + std::to_string(long(v)) +
                            " is not a joint of its skin (" + std::to_string(p.joints->size()) + " joints)");
  }
  if (!skin_.find("JOINTS_0"))
    throw MeshIoError(label_ + ": drawn with a skin but has no JOINTS_0 / WEIGHTS_0");
  for (const SkinPalette& p : palettes_) {
    const std::size_t n = p.joints->size();
    const bool bends = !p.parents.empty();
    if (bends && (p.parents.size() != n || p.origins.size() != n))
      throw MeshIoError(label_ + ": a skin pose's parents or joint origins do not match its joints");
    for (int parent : p.parents)
      if (parent < -1 || parent >= int(n))
        throw MeshIoError(label_ + ": a skin joint's parent is out of range");
    // Each chain to the root must end: at most n steps.
    for (std::size_t k = 0; k < p.parents.size(); ++k) {
      std::size_t steps = 0;
      for (int a = int(k); a >= 0 && steps <= n; a = p.parents[std::size_t(a)]) ++steps;
      if (steps > n) throw MeshIoError(label_ + ": a skin's joint parents form a cycle");
    }
  }
}

double SkinnedWeightError::worst(const std::vector<VertexAttribute>& decoded) const {
  std::vector<const VertexAttribute*> joints, before, after;
  for (int set = 0;; ++set) {
    const VertexAttribute* j = skin_.find("JOINTS_" + std::to_string(set));
    if (!j) break;
    const std::string name = "WEIGHTS_" + std::to_string(set);
    const VertexAttribute* w = skin_.find(name);
    const VertexAttribute* d = w;
    for (const VertexAttribute& a : decoded)
      if (a.semantic == name && a.count() == w->count() && a.components == 4) d = &a;
    joints.push_back(j);
    before.push_back(w);
    after.push_back(d);
  }
  const VertexAttribute& position = *skin_.find("POSITION");
  double worst = 0.0;
  Influences in, out;
  std::vector<Eigen::Vector3d> moved;  // per joint of the skin: sum over its subtree, reused
  std::vector<int> touched;
  for (const SkinPalette& p : palettes_) {
    const std::vector<Eigen::Matrix4d>& J = *p.joints;
    const Eigen::Matrix3d after_linear = p.after.topLeftCorner<3, 3>();
    // The bend's worst direction is unknown after `after`: its largest stretch bounds it.
    const double after_stretch = Eigen::JacobiSVD<Eigen::Matrix3d>(after_linear).singularValues()(0);
    moved.assign(J.size(), Eigen::Vector3d::Zero());
    touched.clear();
    touched.reserve(J.size());
    for (std::size_t v = 0; v < position.count(); ++v) {
      const float* x = position.at(v);
      const Eigen::Vector4d local(x[0], x[1], x[2], 1.0);
      gather(joints, before, v, in);
      gather(joints, after, v, out);
      // sum_i (w'_i - w_i) J_i v as the two weighted sums' difference.
      Eigen::Vector3d shift = Eigen::Vector3d::Zero();
      auto add = [&](const Influences& f, double sign) {
        for (int i = 0; i < f.count; ++i) {
          const Eigen::Vector3d carried = (J[std::size_t(f.joint[i])] * local).head<3>();
          shift += sign * f.weight[i] * carried;
          if (p.parents.empty() || bend_factor_ == 0.0) continue;
          // Every joint from this one up to the root turns this influence with it.
          for (int a = f.joint[i]; a >= 0; a = p.parents[std::size_t(a)]) {
            if (std::find(touched.begin(), touched.end(), a) == touched.end()) touched.push_back(a);
            moved[std::size_t(a)] += sign * f.weight[i] * (carried - p.origins[std::size_t(a)]);
          }
        }
      };
      add(out, 1.0);
      add(in, -1.0);
      const double at_pose = (after_linear * shift).norm();
      double bent = 0.0;
      for (int a : touched) {
        bent = std::max(bent, after_stretch * moved[std::size_t(a)].norm());
        moved[std::size_t(a)].setZero();
      }
      touched.clear();
      worst = std::max(worst, at_pose + bend_factor_ * bent);
    }
  }
  return worst;
}

}  // namespace jt::codecs
