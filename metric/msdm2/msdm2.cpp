#include "metric/msdm2/msdm2.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_group.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/manifold_split.h"
#include "metric/geometry/curvature_tensor.h"
#include "metric/msdm2/msdm2_neighbourhood.h"

namespace jt::metric {

namespace {
using Field = std::shared_ptr<const std::vector<double>>;

// Fields at radii[i] scaled by lengths[i], all from one walk per vertex. A field is scaled by the
// MAPPED mesh's L on both meshes, as in the reference.
std::vector<Field> curvature_of(const Msdm2Mesh& m, const std::vector<double>& radii,
                                const std::vector<double>& lengths) {
  std::vector<Field> out;
  for (auto& field : msdm2_curvature_fields(m.mesh, m.graph, m.face_normals, radii, lengths))
    out.push_back(std::make_shared<const std::vector<double>>(std::move(field)));
  return out;
}

const Mesh& require_faces(const Mesh& mesh, const char* what) {
  if (mesh.faces.empty())
    throw std::invalid_argument(std::string("MSDM2: the ") + what + " mesh has no faces");
  return mesh;
}

// Largest bounding-box side over the vertices that faces use (the reference has no unreferenced ones).
double largest_side(const Mesh& mesh) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Tri& t : mesh.faces)
    for (std::uint32_t v : t) {
      lo = lo.cwiseMin(mesh.positions[v]);
      hi = hi.cwiseMax(mesh.positions[v]);
    }
  return (hi - lo).maxCoeff();
}

// Drops the vertices no face uses, keeping the others in order; `old_to_new` gets -1 for dropped ones.
Mesh referenced_only(const Mesh& input, std::vector<std::int64_t>& old_to_new) {
  old_to_new.assign(input.num_vertices(), -1);
  for (const Tri& t : input.faces)
    for (std::uint32_t v : t) old_to_new[v] = 0;
  Mesh out;
  for (std::size_t v = 0; v < input.num_vertices(); ++v)
    if (old_to_new[v] == 0) {
      old_to_new[v] = static_cast<std::int64_t>(out.positions.size());
      out.positions.push_back(input.positions[v]);
    }
  out.faces.reserve(input.num_faces());
  for (const Tri& t : input.faces)
    out.faces.push_back({static_cast<std::uint32_t>(old_to_new[t[0]]),
                         static_cast<std::uint32_t>(old_to_new[t[1]]),
                         static_cast<std::uint32_t>(old_to_new[t[2]])});
  return out;
}
}  // namespace

Msdm2Mesh::Msdm2Mesh(const Mesh& input, bool build_tree) {
  VertexRings rings;
  mesh = split_non_manifold_like_cgal_loader(referenced_only(require_faces(input, "input"), input_to_mesh),
                                             nullptr, &rings);
  auto rest = [&] {
    // The halfedge structure's rings, not the faces' edges: where several fans meet at a vertex the
    // reference's walks see only some of its neighbours (VertexRings), which moved MSDM2 by up to
    // 9e-4 on Draco qp8 output.
    graph = MeshGraph(rings);
    face_normals = unit_face_normals_or_nan(mesh);
    largest_side = metric::largest_side(mesh);
  };
  // The AABB tree is built serially by CGAL: build it while the other pieces use the other cores.
  if (build_tree)
    tbb::parallel_invoke([&] { projector(); }, rest);
  else
    rest();
}

const SurfaceProjector& Msdm2Mesh::projector() const {
  std::call_once(tree_built_, [&] { projector_ = std::make_unique<const SurfaceProjector>(mesh); });
  return *projector_;
}

std::vector<double> Msdm2Mesh::to_input_vertices(const std::vector<double>& values) const {
  std::vector<double> out(input_to_mesh.size(), 0.0);
  for (std::size_t v = 0; v < out.size(); ++v)
    if (input_to_mesh[v] >= 0) out[v] = values[static_cast<std::size_t>(input_to_mesh[v])];
  return out;
}

Msdm2Radii msdm2_radii(double L, int scales) {
  Msdm2Radii radii;
  double fraction = 0.002;
  for (int i = 0; i < scales; ++i) {
    radii.curvature.push_back(L * fraction);
    radii.neighbourhood.push_back(fraction * 5 * L);
    fraction += 0.001;
  }
  return radii;
}

namespace {
Msdm2Options checked(Msdm2Options options) {
  // Up to 2·scales radii share one walk (a test mesh's own radii and the reference's).
  if (options.scales < 1 || 2 * options.scales > WalkScratch::kMaxRadii)
    throw std::invalid_argument("MSDM2: scales must be between 1 and 4");
  return options;
}
}  // namespace

Msdm2Reference::Msdm2Reference(const Mesh& reference, Msdm2Options options)
    : options_(checked(options)), mesh_(std::make_unique<Msdm2Mesh>(reference, /*build_tree=*/false)) {
  // Nothing below needs the AABB tree: CGAL builds it on one core meanwhile.
  tbb::task_group tree;
  tree.run([&] { mesh_->projector(); });
  const auto radii = msdm2_radii(mesh_->largest_side, options_.scales).curvature;
  const auto fields = curvature_of(*mesh_, radii, std::vector<double>(radii.size(), mesh_->largest_side));
  for (std::size_t i = 0; i < radii.size(); ++i) cache_[radii[i]] = fields[i];
  std::vector<const std::vector<double>*> field_ptrs;
  for (const auto& f : fields) field_ptrs.push_back(f.get());
  const auto h = msdm2_radii(mesh_->largest_side, options_.scales).neighbourhood;
  samples_ = Msdm2SampleCache::build(mesh_->graph, mesh_->mesh.positions, field_ptrs, h.data(),
                                     options_.scales, options_.sample_cache_bytes);
  tree.wait();
}

std::vector<Field> Msdm2Reference::curvature(const std::vector<double>& radii, double L) const {
  std::vector<Field> out;
  for (double r : radii) {
    const auto it = cache_.find(r);
    if (L != mesh_->largest_side || it == cache_.end())
      return curvature_of(*mesh_, radii, std::vector<double>(radii.size(), L));
    out.push_back(it->second);
  }
  return out;
}

namespace {
// MLD = the mean of LD over the scales; GMD = the cube root of the mean MLD³.
double finish_direction(std::vector<double>& ld_sum, int scales, std::vector<double>* mld) {
  const std::size_t n = ld_sum.size();
  for (double& x : ld_sum) x /= scales;
  // Deterministic: the same split every run, so a score is the same bits every run (the two
  // directions run concurrently, and an adaptive split would vary with the other's load).
  const double cubes = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, n, 4096), 0.0,
      [&](const tbb::blocked_range<std::size_t>& r, double acc) {
        for (std::size_t v = r.begin(); v != r.end(); ++v) acc += ld_sum[v] * ld_sum[v] * ld_sum[v];
        return acc;
      },
      std::plus<double>());
  if (mld) *mld = std::move(ld_sum);
  return std::cbrt(cubes / static_cast<double>(n));
}
}  // namespace

double msdm2_direction(const Msdm2Mesh& a, const Msdm2Mesh& b, const Msdm2Radii& radii,
                       const std::vector<Field>& curvature_a, const std::vector<Field>& curvature_b,
                       std::vector<double>* mld, const Msdm2SampleCache* a_side) {
  const std::size_t n = a.mesh.num_vertices();
  const int scales = static_cast<int>(radii.curvature.size());
  // Projections are done once, not per scale.
  std::vector<PointPair> points(n);
  std::vector<std::uint32_t> face(n);
  const SurfaceProjector& tree = b.projector();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        const auto hit = tree.closest(a.mesh.positions[v]);
                        points[v] = {a.mesh.positions[v], hit.point};
                        face[v] = hit.face;
                      }
                    });

  // Matched curvature for every scale first, so one walk per vertex serves all scales.
  std::vector<CurvaturePair> curvature(n * scales);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        const Tri& t = b.mesh.faces[face[v]];
                        // Weights from the vertex itself, not its projection: the reference's quirk (see
                        // heron_weights).
                        const auto w = heron_weights(b.mesh, face[v], a.mesh.positions[v]);
                        for (int s = 0; s < scales; ++s) {
                          const auto& c_b = *curvature_b[s];
                          curvature[v * scales + s] = {
                              (*curvature_a[s])[v], w[0] * c_b[t[0]] + w[1] * c_b[t[1]] + w[2] * c_b[t[2]]};
                        }
                      }
                    });

  std::vector<double> ld_sum(n, 0.0);
  if (a_side && a_side->num_scales() == scales) {
    tbb::enumerable_thread_specific<SampleScratch> scratches;
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(n), 256),
                      [&](const tbb::blocked_range<std::uint32_t>& r) {
                        auto& scratch = scratches.local();
                        for (std::uint32_t v = r.begin(); v != r.end(); ++v)
                          for (int s = 0; s < scales; ++s)
                            ld_sum[v] +=
                                a_side->local_distortion(v, s, points.data(), curvature.data(), scratch);
                      });
    return finish_direction(ld_sum, scales, mld);
  }
  std::vector<NeighbourhoodScale> scale_constants(radii.neighbourhood.begin(), radii.neighbourhood.end());
  struct Scratch {
    WalkScratch walk;
    NeighbourhoodSources sources;
    SampleScratch samples;
  };
  tbb::enumerable_thread_specific<Scratch> scratches;
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(n), 256),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      Scratch& scratch = scratches.local();
                      for (std::uint32_t v = r.begin(); v != r.end(); ++v) {
                        collect_neighbourhood_sources(a.graph, a.mesh.positions.data(), n, v,
                                                      radii.neighbourhood.data(), scales, scratch.walk,
                                                      scratch.sources);
                        // Summed in scale order, as the reference accumulates its map.
                        for (int s = 0; s < scales; ++s) {
                          const auto& src = scratch.sources.samples[s];
                          const SampleField field{points.data(), curvature.data(), scales, s};
                          const ASideMoments moments =
                              a_side_moments(src.data(), src.size(), scratch.sources.first_on_sphere[s], v,
                                             scale_constants[s], field, scratch.samples);
                          ld_sum[v] += local_distortion(src.data(), src.size(), v, moments,
                                                        scale_constants[s], field, scratch.samples,
                                                        /*c1_in_scratch=*/true);
                        }
                      }
                    });
  return finish_direction(ld_sum, scales, mld);
}

namespace {
// The symmetric score with `test` prepared but perhaps without its AABB tree. Only the ref -> test
// direction projects onto the test mesh, so the tree (about 50 ms of serial CGAL work on lionstatue)
// is built on one core while the curvature fields and the test -> ref direction use the others.
Msdm2Result score(const Msdm2Reference& reference, const Msdm2Mesh& test, bool want_maps) {
  const Msdm2Mesh& ref = reference.prepared();
  const int scales = reference.options().scales;
  // An exact copy has no distortion. The reference's closest-point ties say otherwise on meshes whose
  // separate fans or components share vertex positions (lionstatue 0.0154 and teapot 0.0557 against
  // themselves, in both implementations): a vertex can be matched to a coincident copy whose
  // curvature differs. Only exact copies are caught; a near-copy keeps that floor, as in the reference.
  if (ref.mesh.positions == test.mesh.positions && ref.mesh.faces == test.mesh.faces) {
    Msdm2Result none;
    if (want_maps) {
      none.test_map = test.to_input_vertices(std::vector<double>(test.mesh.num_vertices(), 0.0));
      none.ref_map = ref.to_input_vertices(std::vector<double>(ref.mesh.num_vertices(), 0.0));
    }
    return none;
  }
  tbb::task_group tree;
  tree.run([&] { test.projector(); });

  // test -> ref uses radii from the test mesh's L on both meshes, ref -> test the reference's. The
  // test's fields for both directions come from one walk per vertex (shared when the L agree).
  const Msdm2Radii test_radii = msdm2_radii(test.largest_side, scales);
  const Msdm2Radii ref_radii = msdm2_radii(ref.largest_side, scales);
  const bool same_length = ref.largest_side == test.largest_side;
  std::vector<double> radii = test_radii.curvature;
  std::vector<double> lengths(scales, test.largest_side);
  if (!same_length) {
    radii.insert(radii.end(), ref_radii.curvature.begin(), ref_radii.curvature.end());
    lengths.resize(2 * scales, ref.largest_side);
  }
  // Independent pieces run side by side, so neither waits at the other's last, partly idle chunks.
  std::vector<Field> test_fields, ref_at_test;
  tbb::parallel_invoke([&] { test_fields = curvature_of(test, radii, lengths); },
                       [&] { ref_at_test = reference.curvature(test_radii.curvature, test.largest_side); });
  const std::vector<Field> test_at_test(test_fields.begin(), test_fields.begin() + scales);
  const std::vector<Field> test_at_ref(test_fields.end() - scales, test_fields.end());
  const std::vector<Field> ref_at_ref = reference.curvature(ref_radii.curvature, ref.largest_side);

  Msdm2Result result;
  auto test_to_ref = [&] {
    result.test_to_ref = msdm2_direction(test, ref, test_radii, test_at_test, ref_at_test,
                                         want_maps ? &result.test_map : nullptr);
  };
  auto ref_to_test = [&] {
    result.ref_to_test = msdm2_direction(ref, test, ref_radii, ref_at_ref, test_at_ref,
                                         want_maps ? &result.ref_map : nullptr, reference.samples());
  };
  // The ref -> test direction starts as soon as the tree is there; waiting on the group also lends
  // this thread to the test -> ref direction's chunks meanwhile.
  tree.run(test_to_ref);
  tree.wait();
  ref_to_test();
  result.symmetric = (result.test_to_ref + result.ref_to_test) / 2;
  // The split's vertex copies count in the means but are not vertices of the caller's meshes, and
  // unreferenced input vertices take no part.
  if (want_maps) {
    result.test_map = test.to_input_vertices(result.test_map);
    result.ref_map = ref.to_input_vertices(result.ref_map);
  }
  return result;
}
}  // namespace

Msdm2Result msdm2(const Msdm2Reference& reference, const Mesh& test, bool want_maps) {
  const Msdm2Mesh prepared(test, /*build_tree=*/false);
  return score(reference, prepared, want_maps);
}

Msdm2Result msdm2(const Msdm2Reference& reference, const Msdm2Mesh& test, bool want_maps) {
  return score(reference, test, want_maps);
}

Msdm2Result msdm2(const Mesh& reference, const Mesh& test, bool want_maps, Msdm2Options options) {
  // Both sides are independent until the directions: prepare them concurrently.
  std::unique_ptr<Msdm2Reference> ref;
  std::unique_ptr<Msdm2Mesh> prepared_test;
  // A one-off comparison walks the reference's neighbourhoods once either way: caching them would
  // only add the cost of storing them.
  options.sample_cache_bytes = 0;
  // The test's tree is left to score(), where it overlaps the curvature and the test -> ref direction.
  tbb::parallel_invoke([&] { ref = std::make_unique<Msdm2Reference>(reference, options); },
                       [&] { prepared_test = std::make_unique<Msdm2Mesh>(test, /*build_tree=*/false); });
  return score(*ref, *prepared_test, want_maps);
}

}  // namespace jt::metric
