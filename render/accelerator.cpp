#include "render/accelerator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace jt::render {
namespace {

// One device for the process: creating one costs milliseconds and sets up Embree's thread pool, and
// every scene can share it. It is never released because scenes may outlive any owner we could pick.
RTCDevice device() {
  static RTCDevice dev = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw std::runtime_error("render: cannot create the Embree device");
    return d;
  }();
  return dev;
}

void check(const char* what) {
  const RTCError err = rtcGetDeviceError(device());
  if (err != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("render: Embree failed to ") + what + " (error " +
                             std::to_string(int(err)) + ")");
}

// Rejects hits on the back of single-sided triangles, judged from the triangle's own corners (not
// Embree's Ng) so the rule does not depend on Embree's normal convention.
void cull_back_faces(const RTCFilterFunctionNArguments* args) {
  const auto* acc = static_cast<const Accelerator*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const std::uint32_t* t = acc->indices.data() + 3 * std::size_t(prim);
    const float* p0 = acc->vertices.data() + 3 * std::size_t(t[0]);
    const float* p1 = acc->vertices.data() + 3 * std::size_t(t[1]);
    const float* p2 = acc->vertices.data() + 3 * std::size_t(t[2]);
    const float e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const float e2[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const float n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                        e1[0] * e2[1] - e1[1] * e2[0]};
    const float d = n[0] * RTCRayN_dir_x(args->ray, args->N, i) +
                    n[1] * RTCRayN_dir_y(args->ray, args->N, i) + n[2] * RTCRayN_dir_z(args->ray, args->N, i);
    if (d >= 0) args->valid[i] = 0;
  }
}

struct LayerContext {
  RTCIntersectContext base;  // first, so Embree's context pointer is this struct's
  BlendLayers* layers;
};

// MASK and BLEND triangles: back faces of single-sided ones culled, MASK hits below the cutoff
// passed through, BLEND hits listed (nearest kMax kept, each triangle once) and passed through.
void alpha_filter(const RTCFilterFunctionNArguments* args) {
  const auto* acc = static_cast<const Accelerator*>(args->geometryUserPtr);
  BlendLayers* layers = reinterpret_cast<const LayerContext*>(args->context)->layers;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const std::uint32_t tri = std::uint32_t(acc->first_alpha) + prim;
    const Material& mat = acc->materials->materials[acc->alpha_material[prim]];
    const std::uint32_t* t = acc->indices.data() + 3 * std::size_t(tri);
    const auto corner = [&](int k) {
      const float* p = acc->vertices.data() + 3 * std::size_t(t[k]);
      return Eigen::Vector3d(p[0], p[1], p[2]);
    };
    const Eigen::Vector3d p0 = corner(0), p1 = corner(1), p2 = corner(2);
    const Eigen::Vector3d dir(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                              RTCRayN_dir_z(args->ray, args->N, i));
    if (!mat.double_sided && (p1 - p0).cross(p2 - p0).dot(dir) >= 0) {
      args->valid[i] = 0;
      continue;
    }
    const Eigen::Vector3d org(RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                              RTCRayN_org_z(args->ray, args->N, i));
    const ExactHit h =
        exact_hit(p0, p1, p2, org, dir, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i));
    const float alpha = surface_alpha(*acc, prim, float(h.u), float(h.v));
    if (mat.alpha_mode == AlphaMode::Mask) {
      if (alpha < mat.alpha_cutoff) args->valid[i] = 0;
      continue;
    }
    args->valid[i] = 0;  // BLEND: look further
    if (!layers || !(alpha > 0)) continue;
    BlendLayers& l = layers[RTCRayN_id(args->ray, args->N, i)];
    // One surface is one layer: a ray through the edge two triangles of a surface share meets both
    // at the same distance (Embree's robust mode reports each), and blending it twice would double
    // its opacity along every edge of a tessellated glass.
    bool listed = false;
    for (int k = 0; k < l.count; ++k)
      listed = listed || l.triangle[k] == tri ||
               (acc->alpha_material[l.triangle[k] - acc->first_alpha] == acc->alpha_material[prim] &&
                std::abs(l.t[k] - h.t) <= 1e-6 * std::abs(h.t));
    if (listed) continue;
    // Insertion by (t, triangle), so the order does not depend on the order of the offers.
    int at = l.count;
    while (at > 0 && (l.t[at - 1] > h.t || (l.t[at - 1] == h.t && l.triangle[at - 1] > tri))) --at;
    if (at >= BlendLayers::kMax) continue;
    const int last = std::min(l.count, BlendLayers::kMax - 1);
    for (int k = last; k > at; --k) {
      l.t[k] = l.t[k - 1];
      l.triangle[k] = l.triangle[k - 1];
      l.alpha[k] = l.alpha[k - 1];
    }
    l.t[at] = h.t;
    l.triangle[at] = tri;
    l.alpha[at] = alpha;
    l.count = std::min(l.count + 1, BlendLayers::kMax);
  }
}

void add_geometry(Accelerator& acc, std::size_t first, std::size_t count, unsigned id) {
  if (count == 0) return;
  RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, acc.vertices.data(), 0,
                             3 * sizeof(float), (acc.vertices.size() - 1) / 3);
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, acc.indices.data() + 3 * first, 0,
                             3 * sizeof(std::uint32_t), count);
  if (id != 1) {
    rtcSetGeometryUserData(g, &acc);
    rtcSetGeometryIntersectFilterFunction(g, id == 0 ? cull_back_faces : alpha_filter);
  }
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(acc.scene, g, id);
  rtcReleaseGeometry(g);
}

}  // namespace

Accelerator::~Accelerator() {
  if (scene) rtcReleaseScene(scene);
}

std::shared_ptr<const Accelerator> build_accelerator(const Scene& s) {
  auto acc = std::make_shared<Accelerator>();
  acc->vertices.reserve(3 * s.positions.size() + 1);
  for (const Eigen::Vector3f& p : s.positions)
    acc->vertices.insert(acc->vertices.end(), {p.x(), p.y(), p.z()});
  acc->vertices.push_back(0.f);  // Embree may load 16 bytes at the last vertex
  acc->indices.reserve(3 * s.triangles.size());
  for (const auto& t : s.triangles) acc->indices.insert(acc->indices.end(), t.begin(), t.end());
  acc->single_sided = s.single_sided;
  acc->first_alpha = s.first_alpha;
  acc->materials = s.materials;
  for (std::size_t k = s.first_alpha; k < s.triangles.size(); ++k) {
    const auto& t = s.triangles[k];
    acc->alpha_material.push_back(s.triangle_material[k]);
    acc->alpha_uv.push_back(
        {s.uv[kBaseColorSlot][t[0]], s.uv[kBaseColorSlot][t[1]], s.uv[kBaseColorSlot][t[2]]});
    acc->alpha_color.push_back({s.colors[t[0]].w(), s.colors[t[1]].w(), s.colors[t[2]].w()});
    acc->has_blend =
        acc->has_blend || s.materials->materials[s.triangle_material[k]].alpha_mode == AlphaMode::Blend;
  }
  acc->scene = rtcNewScene(device());
  check("create a scene");
  // ROBUST: no arithmetic shortcuts, so rays do not slip through the shared edges of neighbours
  // (background specks inside an object would read as geometric errors to the metric).
  rtcSetSceneFlags(acc->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(acc->scene, RTC_BUILD_QUALITY_MEDIUM);
  add_geometry(*acc, 0, s.single_sided, 0);
  add_geometry(*acc, s.single_sided, s.first_alpha - s.single_sided, 1);
  add_geometry(*acc, s.first_alpha, s.triangles.size() - s.first_alpha, 2);
  rtcCommitScene(acc->scene);
  check("build its acceleration structure");
  return acc;
}

const Accelerator& ray_accelerator(const Scene& s) {
  if (!s.accel) throw std::invalid_argument("render: the scene has no acceleration structure");
  std::call_once(s.accel->built, [&] { s.accel->accel = build_accelerator(s); });
  return *s.accel->accel;
}

void intersect(const Accelerator& accel, RTCRayHit* rays, unsigned n, BlendLayers* layers) {
  LayerContext ctx;
  rtcInitIntersectContext(&ctx.base);
  // Primary rays of a tile are coherent; the flag lets Embree trace them as packets.
  ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  ctx.layers = layers;
  rtcIntersect1M(accel.scene, &ctx.base, rays, n, sizeof(RTCRayHit));
}

float surface_alpha(const Accelerator& accel, std::size_t k, float w1, float w2) {
  const Material& mat = accel.materials->materials[accel.alpha_material[k]];
  const float w0 = 1.f - w1 - w2;
  const auto& c = accel.alpha_color[k];
  float alpha = mat.base_color_factor.w() * (w0 * c[0] + w1 * c[1] + w2 * c[2]);
  if (mat.base_color.valid()) {
    const auto& uv = accel.alpha_uv[k];
    const Eigen::Vector2f at = w0 * uv[0] + w1 * uv[1] + w2 * uv[2];
    alpha *= sample_bilinear(accel.materials->images[std::size_t(mat.base_color.image)],
                             mat.base_color.wrap_s, mat.base_color.wrap_t, at.x(), at.y(), true)
                 .w();
  }
  return alpha;
}

}  // namespace jt::render
