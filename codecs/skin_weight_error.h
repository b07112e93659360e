// How far changed skin weights move a skinned vertex (glTF 2.0 §3.7.3, skins): a vertex v is drawn
// at sum_i w_i · J_(j_i) · v, so decoded weights w' in place of w move it by
// e = |sum_i (w'_i - w_i) · J_(j_i) · v|. Both sets are first divided by their sum, vertex by vertex,
// as viewers draw them: three.js's GLTFLoader calls SkinnedMesh.normalizeSkinWeights on every
// skinned mesh, and core's VertexSkinning does the same (a quantized set no longer sums to 1).
//
// A pose where every joint a vertex uses carries it to the same place (the bind pose, which is
// often the rest pose) shows no weight at all, so each pose also counts bent: any one joint a
// turned by up to `bend` about any axis through its origin c. That moves the joints of a's subtree
// S rigidly, and since the differences w'_i - w_i sum to 0 the displacement becomes
// e + (R - I) · sum_(i in S) (w'_i - w_i) · (J_i v - c), whose worst over every axis is at most
// e + 2 sin(bend / 2) · |sum_(i in S) (w'_i - w_i) · (J_i v - c)| (the largest |(R - I) u| over
// rotations by the angle is 2 sin(angle / 2) |u|, reached about an axis perpendicular to u).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/primitive_geometry.h"

namespace jt::codecs {

// One way the primitive is drawn: a skin's joint matrices at one pose (core/gltf_skin.h's
// SkinPose), each joint's parent among the skin's joints (-1: none; empty: no bends) and its
// origin in world space at that pose, and what is applied after skinning (a GPU instance's TRS).
struct SkinPalette {
  const std::vector<Eigen::Matrix4d>* joints = nullptr;
  std::vector<int> parents;
  std::vector<Eigen::Vector3d> origins;
  Eigen::Matrix4d after = Eigen::Matrix4d::Identity();
};

class SkinnedWeightError {
 public:
  // `g` needs POSITION and its JOINTS_n / WEIGHTS_n sets; the joint matrices must outlive this
  // object. `bend_deg` is the bend above (0: the poses as given). Throws MeshIoError naming `label`
  // for what VertexSkinning rejects (a joint the skin does not have, a JOINTS_n without its
  // WEIGHTS_n) and for palettes whose parents or origins do not match the joints.
  SkinnedWeightError(const PrimitiveGeometry& g, std::vector<SkinPalette> palettes, double bend_deg,
                     std::string label);
  // The worst displacement, in the palettes' (world) units, over every vertex, palette and bend
  // when the WEIGHTS_n sets are replaced by `decoded` (each matched by semantic; sets not given stay).
  double worst(const std::vector<VertexAttribute>& decoded) const;

 private:
  PrimitiveGeometry skin_;  // POSITION, JOINTS_n and WEIGHTS_n only
  std::vector<SkinPalette> palettes_;
  double bend_factor_ = 0.0;  // 2 sin(bend / 2)
  std::string label_;
};

}  // namespace jt::codecs
