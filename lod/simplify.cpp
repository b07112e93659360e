#include "lod/simplify.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "lod/decimator.h"

namespace jt::lod {

std::size_t target_face_count(std::size_t input_faces, double ratio) {
  if (!(ratio > 0.0) || ratio > 1.0)
    throw std::invalid_argument("simplify: ratio must be in (0, 1], got " + std::to_string(ratio));
  if (input_faces == 0) return 0;
  const auto n = static_cast<std::size_t>(std::llround(ratio * double(input_faces)));
  return std::clamp<std::size_t>(n, 1, input_faces);
}

SimplifyResult simplify(const jt::Mesh& mesh, const SimplifyOptions& options) {
  const std::size_t target = options.target_faces > 0 ? std::min(options.target_faces, mesh.num_faces())
                                                      : target_face_count(mesh.num_faces(), options.ratio);
  SimplifyResult result;
  if (mesh.faces.empty()) {
    result.mesh = mesh;
    result.limit_reason = "the mesh has no faces";
    return result;
  }
  DecimationRun run = decimate_levels(mesh, {target}, options.lock_boundary, options.lock_seams);
  LevelSnapshot& level = run.levels.back();
  result.mesh = std::move(level.mesh);
  result.faces = level.faces;
  result.max_quadric_error = level.max_error;
  result.reached_target = level.reached;
  result.limit_reason = level.reached ? std::string() : run.stop_reason;
  result.nonmanifold_faces = run.nonmanifold_faces;
  return result;
}

std::vector<LodLevel> simplify_chain(const jt::Mesh& mesh, const std::vector<double>& ratios,
                                     const SimplifyOptions& options) {
  std::vector<double> sorted = ratios;
  std::sort(sorted.begin(), sorted.end(), std::greater<double>());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<std::size_t> targets;
  for (const double r : sorted) targets.push_back(target_face_count(mesh.num_faces(), r));
  std::vector<LodLevel> chain;
  if (targets.empty() || mesh.faces.empty()) return chain;

  DecimationRun run = decimate_levels(mesh, targets, options.lock_boundary, options.lock_seams);
  for (std::size_t i = 0; i < run.levels.size(); ++i) {
    LevelSnapshot& s = run.levels[i];
    LodLevel level;
    level.ratio = sorted[i];
    level.mesh = std::move(s.mesh);
    level.faces = s.faces;
    level.max_quadric_error = s.max_error;
    level.target_faces = s.target;
    level.reached_target = s.reached;
    level.limit_reason = s.limit_reason;
    chain.push_back(std::move(level));
  }
  return chain;
}

}  // namespace jt::lod
