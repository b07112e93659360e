#include "render/accelerator.h"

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

void add_geometry(Accelerator& acc, std::size_t first, std::size_t count, bool cull) {
  if (count == 0) return;
  RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, acc.vertices.data(), 0,
                             3 * sizeof(float), (acc.vertices.size() - 1) / 3);
  rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, acc.indices.data() + 3 * first, 0,
                             3 * sizeof(std::uint32_t), count);
  if (cull) {
    rtcSetGeometryUserData(g, &acc);
    rtcSetGeometryIntersectFilterFunction(g, cull_back_faces);
  }
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(acc.scene, g, cull ? 0 : 1);
  rtcReleaseGeometry(g);
}

}  // namespace

Accelerator::~Accelerator() {
  if (scene) rtcReleaseScene(scene);
}

void build_accelerator(Scene& s) {
  auto acc = std::make_shared<Accelerator>();
  acc->vertices.reserve(3 * s.positions.size() + 1);
  for (const Eigen::Vector3f& p : s.positions)
    acc->vertices.insert(acc->vertices.end(), {p.x(), p.y(), p.z()});
  acc->vertices.push_back(0.f);  // Embree may load 16 bytes at the last vertex
  acc->indices.reserve(3 * s.triangles.size());
  for (const auto& t : s.triangles) acc->indices.insert(acc->indices.end(), t.begin(), t.end());
  acc->single_sided = s.single_sided;
  acc->scene = rtcNewScene(device());
  check("create a scene");
  // ROBUST: no arithmetic shortcuts, so rays do not slip through the shared edges of neighbours
  // (background specks inside an object would read as geometric errors to the metric).
  rtcSetSceneFlags(acc->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(acc->scene, RTC_BUILD_QUALITY_MEDIUM);
  add_geometry(*acc, 0, s.single_sided, true);
  add_geometry(*acc, s.single_sided, s.triangles.size() - s.single_sided, false);
  rtcCommitScene(acc->scene);
  check("build its acceleration structure");
  s.accel = std::move(acc);
}

void intersect(const Accelerator& accel, RTCRayHit* rays, unsigned n) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  // Primary rays of a tile are coherent; the flag lets Embree trace them as packets.
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect1M(accel.scene, &ctx, rays, n, sizeof(RTCRayHit));
}

}  // namespace jt::render
