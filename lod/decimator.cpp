// Why OpenMesh's decimater and not CGAL's edge collapse: both implement Garland–Heckbert, but the
// OpenMesh decimater is a module stack over a half-edge mesh whose collapses can be observed one at a
// time. That gives the chain its single pass (an observer snapshots each level as the face count
// passes it, with one priority queue for the whole chain), lets a small module carry per-corner
// normals and texture coordinates through every collapse, and provides vertex locking and feature
// edges for boundaries and seams. Its half-edge collapses keep surviving vertices where they were, so
// every output position is an input position — the levels are subsets of the scan, never smoothed.

#include "lod/decimator.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>
#include <functional>
#include <stdexcept>
#include <string>

#include "lod/corner_module.h"
#include "lod/om_mesh.h"

namespace jt::lod {

namespace {

using Decimater = OpenMesh::Decimater::DecimaterT<OmMesh>;
using QuadricModule = OpenMesh::Decimater::ModQuadricT<OmMesh>;
using NormalFlipModule = OpenMesh::Decimater::ModNormalFlippingT<OmMesh>;
using CornerModule = ModCornersT<OmMesh>;

// Called by the decimater after every collapse; asks it to stop once the last level is taken.
class LevelObserver : public OpenMesh::Decimater::Observer {
 public:
  LevelObserver(std::function<void()> on_collapse, const bool& done)
      : Observer(1), on_collapse_(std::move(on_collapse)), done_(done) {}
  void notify(size_t) override { on_collapse_(); }
  bool abort() const override { return done_; }

 private:
  std::function<void()> on_collapse_;
  const bool& done_;
};

std::string limit_reason(const OmMesh& mesh, std::size_t faces, std::size_t target) {
  std::size_t live = 0, locked = 0;
  for (const auto v : mesh.vertices()) {
    if (mesh.is_isolated(v)) continue;
    ++live;
    if (mesh.status(v).locked()) ++locked;
  }
  return "stopped at " + std::to_string(faces) + " faces (target " + std::to_string(target) +
         "): no legal collapse left; " + std::to_string(locked) + " of " + std::to_string(live) +
         " vertices are locked (boundary, seams or non-manifold neighbourhoods) and every other "
         "collapse would flip a face or break the topology";
}

}  // namespace

DecimationRun decimate_levels(const jt::Mesh& input, const std::vector<std::size_t>& targets,
                              bool lock_boundary, bool lock_seams) {
  DecimationRun run;
  OmBuild build;
  build_om_mesh(input, build);
  OmMesh& mesh = build.mesh;
  run.nonmanifold_faces = build.nonmanifold_faces;

  CornerState state;
  state.input = &input;
  state.build = &build;
  state.has_seams = input.has_normals() || input.has_texcoords();
  state.slide_seams = !lock_seams;
  state.live_faces = mesh.n_faces();
  state.fixed.assign(mesh.n_vertices(), 0);
  for (const auto v : mesh.vertices()) {
    const bool fixed = mesh.status(v).locked() || (lock_boundary && mesh.is_boundary(v));
    state.fixed[v.idx()] = fixed ? 1 : 0;
    mesh.status(v).set_locked(fixed);
  }

  Decimater decimater(mesh);
  QuadricModule::Handle quadric;
  NormalFlipModule::Handle normal_flip;
  CornerModule::Handle corners;
  decimater.add(quadric);
  decimater.add(normal_flip);
  decimater.add(corners);
  decimater.module(quadric).unset_max_err();  // rank by error; the targets decide where to stop
  // No face may turn more than 60 degrees in one collapse. 90 would only forbid foldovers; the margin
  // also stops slivers standing up on locked lines (a strip next to a seam collapsing onto it).
  decimater.module(normal_flip).set_max_normal_deviation(60.0);
  decimater.module(corners).setup(&state, &decimater.module(quadric));
  if (!decimater.initialize()) throw std::logic_error("simplify: OpenMesh decimater did not initialize");

  std::size_t next = 0;
  bool done = false;
  const auto snapshot = [&](bool reached) {
    LevelSnapshot level;
    level.mesh = extract_mesh(build, input, state.live_faces);
    level.target = targets[next];
    level.faces = state.live_faces;
    level.max_error = state.max_error;
    level.reached = reached;
    run.levels.push_back(std::move(level));
  };
  const auto take_passed_levels = [&]() {
    for (; next < targets.size() && state.live_faces <= targets[next]; ++next) snapshot(true);
    done = next == targets.size();
  };
  take_passed_levels();
  if (!done) {
    LevelObserver observer(take_passed_levels, done);
    decimater.set_observer(&observer);
    decimater.decimate_to_faces(0, targets.back());
    decimater.set_observer(nullptr);
  }
  if (done) return run;
  run.stop_reason = limit_reason(mesh, state.live_faces, targets[next]);
  if (run.levels.empty() || state.live_faces < run.levels.back().faces) {
    snapshot(false);
    run.levels.back().limit_reason = run.stop_reason;
  }
  return run;
}

}  // namespace jt::lod
