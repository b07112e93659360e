#include "render/renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/image_codec.h"
#include "render/accelerator.h"
#include "render/dfg.h"
#include "render/rasterizer.h"

namespace jt::render {
namespace {

constexpr int kTile = 16;
constexpr float kPi = 3.14159265358979323846f;

using V3 = Eigen::Vector3f;

// What shading needs about the lights for one view, in world space.
struct ViewLights {
  V3 key_dir, up;
  float key, sky, ground;
  const Eigen::Vector2f* dfg = dfg_table();
  // A ray direction's change from one pixel to the next, right and down: how textures find the
  // pixel's footprint (both paths use the pixel's, as a GPU does with its samples).
  Eigen::Vector3d pixel_dx = Eigen::Vector3d::Zero(), pixel_dy = Eigen::Vector3d::Zero();
};

// Barycentrics (at p1, at p2) where the ray org + t dir meets the plane of (p0, p1, p2), not clamped
// to the triangle: the neighbouring pixels' rays, for texture footprints. False when the ray runs
// along the plane.
inline bool plane_barycentrics(const Eigen::Vector3d& p0, const Eigen::Vector3d& e1,
                               const Eigen::Vector3d& e2, const Eigen::Vector3d& org,
                               const Eigen::Vector3d& dir, double& u, double& v) {
  const Eigen::Vector3d pv = dir.cross(e2);
  const double det = e1.dot(pv);
  if (!(std::abs(det) > 1e-300)) return false;
  const Eigen::Vector3d tv = org - p0, qv = tv.cross(e1);
  u = tv.dot(pv) / det;
  v = dir.dot(qv) / det;
  return std::isfinite(u) && std::isfinite(v);
}

inline V3 hemisphere(const ViewLights& lights, const V3& dir) {
  const float w = 0.5f * (1.f + std::clamp(dir.dot(lights.up), -1.f, 1.f));
  return V3::Constant(lights.ground + (lights.sky - lights.ground) * w);
}

// Where the rays through the next pixels, right and down, meet a triangle's plane (as barycentrics):
// the pixel's footprint, shared by every texture slot of one shading. Not valid for an untextured
// material or a ray along the plane.
struct PixelFootprint {
  bool valid = false;
  double dx_u = 0, dx_v = 0, dy_u = 0, dy_v = 0;
};

PixelFootprint pixel_footprint(const ViewLights& lights, const Material& mat, const Eigen::Vector3d& eye,
                               const Eigen::Vector3d& dir, const Eigen::Vector3d& p0,
                               const Eigen::Vector3d& e1, const Eigen::Vector3d& e2) {
  PixelFootprint f;
  bool textured = false;
  for (int k = 0; k < kTextureSlots && !textured; ++k) textured = mat.slot(k).valid();
  if (textured)
    f.valid = plane_barycentrics(p0, e1, e2, eye, dir + lights.pixel_dx, f.dx_u, f.dx_v) &&
              plane_barycentrics(p0, e1, e2, eye, dir + lights.pixel_dy, f.dy_u, f.dy_v);
  return f;
}

// The footprint on one slot's texture coordinates of triangle `tri` hit at barycentrics (w0, w1, w2).
UvFootprint uv_footprint(const Scene& s, std::uint32_t tri, int slot, const PixelFootprint& pixel, float w0,
                         float w1, float w2) {
  UvFootprint f;
  if (!pixel.valid) {
    // Seen edge-on: the footprint is unbounded, which reads the coarsest level.
    f.dx = Eigen::Vector2f::Constant(std::numeric_limits<float>::infinity());
    return f;
  }
  const auto& t = s.triangles[tri];
  const auto& uv = s.uv[slot];
  auto at = [&](double u, double v) {
    return Eigen::Vector2f(float(1 - u - v) * uv[t[0]] + float(u) * uv[t[1]] + float(v) * uv[t[2]]);
  };
  const Eigen::Vector2f here = w0 * uv[t[0]] + w1 * uv[t[1]] + w2 * uv[t[2]];
  f.dx = at(pixel.dx_u, pixel.dx_v) - here;
  f.dy = at(pixel.dy_u, pixel.dy_v) - here;
  return f;
}

// The surface seen by one ray, shaded. `dir` is the ray direction (not unit), `tri` the hit triangle.
V3 shade(const Scene& s, const ViewLights& lights, const Eigen::Vector3d& eye, const Eigen::Vector3d& dir,
         std::uint32_t tri, float embree_u, float embree_v) {
  const auto& t = s.triangles[tri];
  const Eigen::Vector3d p0 = s.positions[t[0]].cast<double>(), p1 = s.positions[t[1]].cast<double>(),
                        p2 = s.positions[t[2]].cast<double>();
  const ExactHit hit = exact_hit(p0, p1, p2, eye, dir, embree_u, embree_v);
  const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0;
  const float w1 = float(hit.u), w2 = float(hit.v), w0 = 1.f - w1 - w2;
  const Material& mat = s.materials->materials[s.triangle_material[tri]];
  const V3 view = -dir.cast<float>().normalized();

  V3 ng = e1.cross(e2).cast<float>();
  ng = ng.squaredNorm() > 0 ? V3(ng.normalized()) : view;
  const bool back = ng.dot(view) < 0;  // only double-sided triangles reach here from behind
  V3 n = s.triangle_flat[tri] ? ng : V3(w0 * s.normals[t[0]] + w1 * s.normals[t[1]] + w2 * s.normals[t[2]]);
  if (n.squaredNorm() < 1e-20f) n = ng;
  n.normalize();
  if (back) n = -n;

  auto uv_at = [&](int slot) {
    const auto& uv = s.uv[slot];
    return Eigen::Vector2f(w0 * uv[t[0]] + w1 * uv[t[1]] + w2 * uv[t[2]]);
  };
  const PixelFootprint pixel = pixel_footprint(lights, mat, eye, dir, p0, e1, e2);
  auto footprint = [&](int slot) { return uv_footprint(s, tri, slot, pixel, w0, w1, w2); };
  const auto& images = s.materials->images;
  if (mat.normal.valid() && !s.triangle_flat[tri]) {
    const Eigen::Vector4f t4 = w0 * s.tangents[t[0]] + w1 * s.tangents[t[1]] + w2 * s.tangents[t[2]];
    V3 tan = t4.head<3>();
    tan -= n * n.dot(tan);
    if (tan.squaredNorm() > 1e-12f) {
      tan.normalize();
      // Handedness is per vertex; a triangle whose corners disagree takes the majority by weight.
      const float hand = t4.w() < 0 ? -1.f : 1.f;
      const V3 bit = n.cross(tan) * hand;
      const Eigen::Vector2f uv = uv_at(kNormalSlot);
      const Eigen::Vector4f c = sample_texture(images[std::size_t(mat.normal.image)], mat.normal, uv,
                                               footprint(kNormalSlot), false);
      const V3 m((2 * c.x() - 1) * mat.normal_scale, (2 * c.y() - 1) * mat.normal_scale, 2 * c.z() - 1);
      const V3 nm = tan * m.x() + bit * m.y() + n * m.z();
      if (nm.squaredNorm() > 1e-12f) n = nm.normalized();
    }
  }

  const Eigen::Vector4f color = w0 * s.colors[t[0]] + w1 * s.colors[t[1]] + w2 * s.colors[t[2]];
  V3 base = mat.base_color_factor.head<3>().cwiseProduct(color.head<3>());
  if (mat.base_color.valid()) {
    const Eigen::Vector2f uv = uv_at(kBaseColorSlot);
    const Eigen::Vector4f c = sample_texture(images[std::size_t(mat.base_color.image)], mat.base_color, uv,
                                             footprint(kBaseColorSlot), true);
    base = base.cwiseProduct(c.head<3>());
  }
  float metallic = mat.metallic, roughness = mat.roughness;
  if (mat.metallic_roughness.valid()) {
    const Eigen::Vector2f uv = uv_at(kMetallicRoughnessSlot);
    const Eigen::Vector4f c =
        sample_texture(images[std::size_t(mat.metallic_roughness.image)], mat.metallic_roughness, uv,
                       footprint(kMetallicRoughnessSlot), false);
    roughness *= c.y();
    metallic *= c.z();
  }
  metallic = std::clamp(metallic, 0.f, 1.f);
  // three.js's floor on roughness (Filament's minimum perceptual roughness): the GGX peak of a
  // mirror would be a spike narrower than any sample grid sees.
  roughness = std::clamp(roughness, 0.045f, 1.f);
  const float alpha = roughness * roughness, a2 = alpha * alpha;
  const float spec = mat.specular;
  const V3 diffuse = base * (1.f - metallic);
  // Specular reflectance at normal and grazing incidence: the dielectric's (KHR_materials_specular
  // scales both) and the blend towards the metal's base colour.
  const float f0_dielectric = 0.04f * spec, f90 = (1.f - metallic) * spec + metallic;
  const V3 f0 = V3::Constant((1.f - metallic) * f0_dielectric) + metallic * base;

  const float nv = std::max(n.dot(view), 1e-4f);
  const Eigen::Vector2f ab = dfg(lights.dfg, roughness, std::min(nv, 1.f));
  V3 out = V3::Zero();
  const V3& l = lights.key_dir;
  const float nl = n.dot(l);
  if (nl > 0) {
    const V3 h = (l + view).normalized();
    const float nh = std::max(n.dot(h), 0.f), vh = std::max(view.dot(h), 0.f);
    const float q = nh * nh * (a2 - 1.f) + 1.f;
    const float d = a2 / (kPi * q * q);
    const float vis =
        0.5f / (nl * std::sqrt(nv * nv * (1.f - a2) + a2) + nv * std::sqrt(nl * nl * (1.f - a2) + a2));
    // Schlick's (1 - v.h)^5; three.js's F_Schlick uses a spherical-Gaussian fit of it,
    // 2^((-5.55473 v.h - 6.98316) v.h), which differs by under 0.004 and costs an exp2 per sample.
    const float f1 = 1.f - vh, f2 = f1 * f1, fresnel = f2 * f2 * f1;
    const V3 f = f0 * (1.f - fresnel) + V3::Constant(f90 * fresnel);
    const float f_dielectric = f0_dielectric * (1.f - fresnel) + f90 * fresnel;
    // Energy lost to multiple scattering between microfacets, given back tinted by f0.
    const V3 compensation = V3::Ones() + f0 * (1.f / std::max(ab.x() + ab.y(), 1e-4f) - 1.f);
    out += lights.key * nl * (diffuse * (1.f - f_dielectric) + kPi * d * vis * f.cwiseProduct(compensation));
  }
  // The hemisphere light is irradiance only (three.js has no environment radiance to reflect): it
  // reaches the diffuse layer less what the specular lobe's single and multiple scattering take.
  const float single = f0_dielectric * ab.x() + f90 * ab.y();
  const float e_ms = 1.f - (ab.x() + ab.y());
  const float f_avg = f0_dielectric + (1.f - f0_dielectric) / 21.f;
  const float multiple = single * f_avg / (1.f - e_ms * f_avg) * e_ms;
  float ao = 1.f;
  if (mat.occlusion.valid()) {
    const Eigen::Vector2f uv = uv_at(kOcclusionSlot);
    const float texel = sample_texture(images[std::size_t(mat.occlusion.image)], mat.occlusion, uv,
                                       footprint(kOcclusionSlot), false)
                            .x();
    ao = 1.f + mat.occlusion_strength * (texel - 1.f);
  }
  out += (ao * (1.f - single - multiple)) * diffuse.cwiseProduct(hemisphere(lights, n));
  if (mat.emissive_factor.squaredNorm() > 0) {
    V3 emitted = mat.emissive_factor;
    if (mat.emissive.valid()) {
      const Eigen::Vector2f uv = uv_at(kEmissiveSlot);
      emitted = emitted.cwiseProduct(sample_texture(images[std::size_t(mat.emissive.image)], mat.emissive, uv,
                                                    footprint(kEmissiveSlot), true)
                                         .head<3>());
    }
    out += emitted;
  }
  return out;
}

// 8-bit sRGB by search in the linear values where the rounded code changes: exactly
// round(255 * srgb(linear)) without a pow per channel per pixel.
struct SrgbEncoder {
  float threshold[256];  // threshold[k]: the smallest linear value encoded as k (k >= 1)
  SrgbEncoder() {
    threshold[0] = -1e30f;
    for (int k = 1; k < 256; ++k) {
      // Bisection on the encoder itself, so the table agrees with linear_to_srgb + rounding.
      float lo = 0.f, hi = 1.f;
      for (int it = 0; it < 60; ++it) {
        const float mid = 0.5f * (lo + hi);
        if (std::lround(255.f * linear_to_srgb(mid)) >= k)
          hi = mid;
        else
          lo = mid;
      }
      threshold[k] = hi;
    }
    fill_buckets();
  }
  // bucket[b]: the code of linear value b / kBuckets. The steepest stretch of the curve (255 x 12.92
  // codes per unit near black) moves under one code per bucket, so a value's code is its bucket's
  // or a step or two above it: the same answer as a search over all 256 thresholds, in a few
  // comparisons instead of eight dependent ones (this runs three times per pixel).
  static constexpr int kBuckets = 8192;
  std::uint8_t bucket[kBuckets + 1];
  void fill_buckets() {
    for (int b = 0; b <= kBuckets; ++b) bucket[b] = search(float(b) / kBuckets);
  }
  std::uint8_t search(float linear) const {
    int k = 0;
    for (int step = 128; step > 0; step >>= 1)
      if (threshold[k + step] <= linear) k += step;
    return std::uint8_t(k);
  }
  std::uint8_t operator()(float linear) const {
    if (!(linear > 0.f)) return search(linear);  // negative, zero or NaN: as the search answers
    if (linear >= 1.f) return search(linear);
    int k = bucket[int(linear * kBuckets)];
    while (k < 255 && threshold[k + 1] <= linear) ++k;
    return std::uint8_t(k);
  }
};

const SrgbEncoder& encoder() {
  static const SrgbEncoder e;
  return e;
}

}  // namespace

Eigen::Vector3d Lighting::key_direction(const Camera& cam) {
  return (1.0 * cam.right + 2.0 * cam.up - 3.0 * cam.forward).normalized();
}

double Lighting::ground() { return kSky * double(srgb_to_linear_table()[0x44]); }

namespace {

void check_arguments(const Scene& scene, const Camera& cam, int ss) {
  if (ss < 1 || ss > 8) throw std::invalid_argument("render: samples_per_side must be 1..8");
  if (cam.width < 1 || cam.height < 1 || cam.width > 16384 || cam.height > 16384)
    throw std::invalid_argument("render: image size must be 1..16384 pixels a side");
  if (!scene.accel) throw std::invalid_argument("render: the scene was not made by build_scene");
}

// Per-thread buffers for one tile's rays, reused tile after tile: no allocation in the pixel loop.
struct TileRays {
  std::vector<RTCRayHit> rays;
  std::vector<BlendLayers> layers;  // one per ray when the scene has BLEND triangles
};

// Traces every sample ray of every pixel of the image, a 16x16 tile at a time in parallel (TBB),
// and hands each pixel's rays (pixel-major, ss * ss of them, sub-sample rows from the top) and
// their blend layers (null without BLEND triangles) to `pixel(x, y, rays, layers)`.
template <typename PixelFn>
void trace_image(const Scene& scene, const Camera& cam, int ss, const PixelFn& pixel) {
  const int tiles_x = (cam.width + kTile - 1) / kTile, tiles_y = (cam.height + kTile - 1) / kTile;
  const std::size_t max_rays = std::size_t(kTile) * kTile * std::size_t(ss) * std::size_t(ss);
  const Accelerator& accel = ray_accelerator(scene);
  const bool blend = accel.has_blend;
  tbb::enumerable_thread_specific<TileRays> buffers([max_rays, blend] {
    TileRays t;
    t.rays.resize(max_rays);
    if (blend) t.layers.resize(max_rays);
    return t;
  });
  const Eigen::Vector3f org = cam.eye.cast<float>();
  const double inv_ss = 1.0 / ss;
  const unsigned per_pixel = unsigned(ss * ss);
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y), [&](const tbb::blocked_range<int>& range) {
    TileRays& buf = buffers.local();
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
      const int x1 = std::min(x0 + kTile, cam.width), y1 = std::min(y0 + kTile, cam.height);
      unsigned n = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          for (int j = 0; j < ss; ++j)
            for (int i = 0; i < ss; ++i) {
              const double sx = (x + (i + 0.5) * inv_ss) / cam.width * 2.0 - 1.0;
              const double sy = 1.0 - (y + (j + 0.5) * inv_ss) / cam.height * 2.0;
              const Eigen::Vector3d d =
                  cam.forward + sx * cam.tan_half_x * cam.right + sy * cam.tan_half_y * cam.up;
              RTCRayHit& r = buf.rays[n];
              r.ray.org_x = org.x(), r.ray.org_y = org.y(), r.ray.org_z = org.z();
              r.ray.dir_x = float(d.x()), r.ray.dir_y = float(d.y()), r.ray.dir_z = float(d.z());
              r.ray.tnear = 0.f;
              r.ray.tfar = std::numeric_limits<float>::infinity();
              r.ray.time = 0.f;
              r.ray.mask = 0xffffffffu;
              r.ray.id = n;  // the alpha filter's index into the blend layers
              r.ray.flags = 0;
              r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
              r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
              if (blend) buf.layers[n].clear();
              ++n;
            }
      intersect(accel, buf.rays.data(), n, blend ? buf.layers.data() : nullptr);
      unsigned k = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x, k += per_pixel)
          pixel(x, y, buf.rays.data() + k, blend ? buf.layers.data() + k : nullptr);
    }
  });
}

// The ray's blend layers in front of its closest hit (or all of them on a miss).
int layers_in_front(const RTCRayHit& r, const BlendLayers& l) {
  if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID) return l.count;
  int n = 0;
  while (n < l.count && l.t[n] < double(r.ray.tfar)) ++n;
  return n;
}

V3 clamp01(const V3& c) { return c.cwiseMax(0.f).cwiseMin(1.f); }
V3 encode_srgb(const V3& c) { return {linear_to_srgb(c.x()), linear_to_srgb(c.y()), linear_to_srgb(c.z())}; }
V3 decode_srgb(const V3& c) { return {srgb_to_linear(c.x()), srgb_to_linear(c.y()), srgb_to_linear(c.z())}; }

void store_pixel(RgbImage& img, const SrgbEncoder& encode, int x, int y, const V3& linear) {
  std::uint8_t* px = img.rgb.data() + 3 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x));
  px[0] = encode(linear.x());
  px[1] = encode(linear.y());
  px[2] = encode(linear.z());
}

// The ray through sub-pixel point (x + fx, y + fy) of the view, in float as the ray caster
// generates it, then widened: the rasterized and ray-cast paths shade from identical rays.
Eigen::Vector3d ray_direction(const Camera& cam, double px, double py) {
  const double sx = px / cam.width * 2.0 - 1.0, sy = 1.0 - py / cam.height * 2.0;
  const Eigen::Vector3d d = cam.forward + sx * cam.tan_half_x * cam.right + sy * cam.tan_half_y * cam.up;
  return d.cast<float>().cast<double>();
}

// Opaque scenes: visibility by z-buffer (render/rasterizer.h) at the ray caster's sample points,
// then each pixel shades each triangle it sees once, at the centroid of the samples that triangle
// covers (inside the triangle, as the samples are: what MSAA's centroid sampling does), weighted
// by their number. Interior pixels cost one shading instead of samples_per_side^2. Each pixel's
// clamped linear colours are averaged and encoded as the ray-cast path does.
void render_rasterized(const Scene& scene, const Camera& cam, int ss, const ViewLights& lights, const V3& bg,
                       const Eigen::Vector3d& eye, RgbImage& img) {
  constexpr int kMaxSamples = 64;  // 8 x 8, the most RenderSettings allows
  const int n = ss * ss;
  const float inv_n = 1.f / float(n);
  const SrgbEncoder& encode = encoder();
  auto store = [&](int x, int y, const V3& linear) { store_pixel(img, encode, x, y, linear); };
  // The background pixel, encoded once: most of a view is background.
  const std::uint8_t bg_bytes[3] = {encode(bg.x()), encode(bg.y()), encode(bg.z())};
  auto store_background = [&](int x, int y) {
    std::uint8_t* px = img.rgb.data() + 3 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x));
    px[0] = bg_bytes[0], px[1] = bg_bytes[1], px[2] = bg_bytes[2];
  };

  rasterize_tiles(scene, cam, ss, [&](const SampleTile& tile) {
    std::uint32_t seen[kMaxSamples];
    int count[kMaxSamples];
    double sum_i[kMaxSamples], sum_j[kMaxSamples];
    if (tile.empty) {
      for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) store_background(x, y);
      return;
    }
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        const std::uint32_t first = tile.at(x, y, 0, 0);
        bool uniform = true;
        for (int j = 0; j < ss && uniform; ++j)
          for (int i = 0; i < ss; ++i)
            if (tile.at(x, y, i, j) != first) {
              uniform = false;
              break;
            }
        if (uniform) {
          // One surface (or none) under every sample: their centroid is the pixel's centre.
          if (first == Visibility::kNone) {
            store_background(x, y);
          } else {
            const Eigen::Vector3d d = ray_direction(cam, x + 0.5, y + 0.5);
            store(x, y, clamp01(shade(scene, lights, eye, d, first, 1.f / 3, 1.f / 3)));
          }
          continue;
        }
        int distinct = 0;
        for (int j = 0; j < ss; ++j)
          for (int i = 0; i < ss; ++i) {
            const std::uint32_t id = tile.at(x, y, i, j);
            int k = 0;
            while (k < distinct && seen[k] != id) ++k;
            if (k == distinct) {
              seen[k] = id;
              count[k] = 0;
              sum_i[k] = sum_j[k] = 0;
              ++distinct;
            }
            ++count[k];
            sum_i[k] += i + 0.5;
            sum_j[k] += j + 0.5;
          }
        V3 sum = V3::Zero();
        for (int k = 0; k < distinct; ++k) {
          if (seen[k] == Visibility::kNone) {
            sum += float(count[k]) * bg;
            continue;
          }
          const double fx = sum_i[k] / (count[k] * ss), fy = sum_j[k] / (count[k] * ss);
          const Eigen::Vector3d d = ray_direction(cam, x + fx, y + fy);
          // Barycentrics come from exact_hit; (1/3, 1/3) is only its fallback for a degenerate triangle.
          sum += float(count[k]) * clamp01(shade(scene, lights, eye, d, seen[k], 1.f / 3, 1.f / 3));
        }
        store(x, y, sum * inv_n);
      }
  });
}

}  // namespace

RgbImage render(const Scene& scene, const Camera& cam, const RenderSettings& settings) {
  const int ss = settings.samples_per_side;
  check_arguments(scene, cam, ss);
  RgbImage img;
  img.width = cam.width;
  img.height = cam.height;
  img.rgb.resize(std::size_t(img.width) * std::size_t(img.height) * 3);

  ViewLights lights;
  lights.key_dir = Lighting::key_direction(cam).cast<float>();
  lights.up = cam.up.cast<float>();
  lights.key = float(Lighting::kKey);
  lights.sky = float(Lighting::kSky);
  lights.ground = float(Lighting::ground());
  lights.pixel_dx = (2.0 * cam.tan_half_x / cam.width) * cam.right;
  lights.pixel_dy = (-2.0 * cam.tan_half_y / cam.height) * cam.up;

  const Eigen::Vector3f bg = clamp01(settings.background);
  const Eigen::Vector3d eye = cam.eye.cast<float>().cast<double>();
  const float inv_n = 1.f / float(ss * ss);
  const SrgbEncoder& encode = encoder();
  auto store = [&](int x, int y, const V3& linear) { store_pixel(img, encode, x, y, linear); };
  if (!settings.ray_cast && scene.first_alpha == scene.triangles.size()) {
    render_rasterized(scene, cam, ss, lights, bg, eye, img);
    return img;
  }
  const Accelerator& accel = ray_accelerator(scene);
  trace_image(scene, cam, ss, [&](int x, int y, const RTCRayHit* rays, const BlendLayers* layers) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (int q = 0; q < ss * ss; ++q) {
      const RTCRayHit& r = rays[q];
      // The ray's direction as a double, exactly as generated, for the double-precision hit.
      const Eigen::Vector3d d(r.ray.dir_x, r.ray.dir_y, r.ray.dir_z);
      // Each sample is clamped to what the display shows before the box filter averages, as a
      // framebuffer stores every sample.
      V3 c = r.hit.geomID == RTC_INVALID_GEOMETRY_ID
                 ? bg
                 : clamp01(shade(scene, lights, eye, d, accel.triangle(r.hit.geomID, r.hit.primID), r.hit.u,
                                 r.hit.v));
      const int front = layers ? layers_in_front(r, layers[q]) : 0;
      if (front > 0) {
        // Blended over what is behind, back to front, on sRGB-encoded values: three.js blends in
        // the 8-bit sRGB framebuffer it draws to.
        V3 e = encode_srgb(c);
        for (int k = front - 1; k >= 0; --k) {
          const float a = std::min(layers[q].alpha[k], 1.f);
          const V3 layer = clamp01(shade(scene, lights, eye, d, layers[q].triangle[k], 0.f, 0.f));
          e = a * encode_srgb(layer) + (1.f - a) * e;
        }
        c = decode_srgb(e);
      }
      sum += c;
    }
    store(x, y, sum * inv_n);
  });
  return img;
}

std::vector<std::int32_t> material_ids(const Scene& scene, const Camera& cam) {
  check_arguments(scene, cam, 1);
  const Accelerator& accel = ray_accelerator(scene);
  std::vector<std::int32_t> ids(std::size_t(cam.width) * std::size_t(cam.height), -1);
  trace_image(scene, cam, 1, [&](int x, int y, const RTCRayHit* rays, const BlendLayers* layers) {
    const RTCRayHit& r = rays[0];
    std::int32_t id = -1;
    if (layers && layers_in_front(r, *layers) > 0)
      id = std::int32_t(scene.triangle_material[layers->triangle[0]]);
    else if (r.hit.geomID != RTC_INVALID_GEOMETRY_ID)
      id = std::int32_t(scene.triangle_material[accel.triangle(r.hit.geomID, r.hit.primID)]);
    ids[std::size_t(y) * std::size_t(cam.width) + std::size_t(x)] = id;
  });
  return ids;
}

void TexelReads::add(const TexelReads& other) {
  finest = std::min(finest, other.finest);
  pixels += other.pixels;
  unfiltered += other.unfiltered;
  for (int b = 0; b < kBins; ++b) log2_rho[std::size_t(b)] += other.log2_rho[std::size_t(b)];
}

double TexelReads::quantile(double q) const {
  const std::uint64_t mipmapped = pixels - unfiltered;
  if (mipmapped == 0) return std::numeric_limits<double>::infinity();
  const double target = std::clamp(q, 0.0, 1.0) * double(mipmapped);
  std::uint64_t below = 0;
  for (int b = 0; b < kBins; ++b) {
    if (double(below + log2_rho[std::size_t(b)]) > target || b == kBins - 1)
      return std::max(finest, std::exp2(double(kMinLog2) + double(b) / kBinsPerOctave));
    below += log2_rho[std::size_t(b)];
  }
  return std::numeric_limits<double>::infinity();
}

std::vector<TexelReads> texel_reads(const Scene& scene, const Camera& cam) {
  check_arguments(scene, cam, 1);
  const Accelerator& accel = ray_accelerator(scene);
  const std::size_t images = scene.materials->images.size();
  ViewLights lights;
  lights.pixel_dx = (2.0 * cam.tan_half_x / cam.width) * cam.right;
  lights.pixel_dy = (-2.0 * cam.tan_half_y / cam.height) * cam.up;
  const Eigen::Vector3d eye = cam.eye.cast<float>().cast<double>();
  tbb::enumerable_thread_specific<std::vector<TexelReads>> reads(
      [images] { return std::vector<TexelReads>(images); });
  trace_image(scene, cam, 1, [&](int, int, const RTCRayHit* rays, const BlendLayers*) {
    const RTCRayHit& r = rays[0];
    if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID) return;
    const std::uint32_t tri = accel.triangle(r.hit.geomID, r.hit.primID);
    const Material& mat = scene.materials->materials[scene.triangle_material[tri]];
    const auto& t = scene.triangles[tri];
    const Eigen::Vector3d p0 = scene.positions[t[0]].cast<double>(),
                          p1 = scene.positions[t[1]].cast<double>(),
                          p2 = scene.positions[t[2]].cast<double>();
    const Eigen::Vector3d dir(r.ray.dir_x, r.ray.dir_y, r.ray.dir_z);
    const ExactHit hit = exact_hit(p0, p1, p2, eye, dir, r.hit.u, r.hit.v);
    const float w1 = float(hit.u), w2 = float(hit.v), w0 = 1.f - w1 - w2;
    const PixelFootprint pixel = pixel_footprint(lights, mat, eye, dir, p0, p1 - p0, p2 - p0);
    std::vector<TexelReads>& mine = reads.local();
    for (int k = 0; k < kTextureSlots; ++k) {
      const TextureRef& ref = mat.slot(k);
      if (!ref.valid()) continue;
      TexelReads& read = mine[std::size_t(ref.image)];
      if (!ref.mipmaps) {
        ++read.pixels;
        ++read.unfiltered;
        read.finest = 0.0;
        continue;
      }
      const double rho = std::sqrt(double(footprint_texels_squared(
          scene.materials->images[std::size_t(ref.image)], uv_footprint(scene, tri, k, pixel, w0, w1, w2))));
      if (std::isnan(rho)) continue;
      ++read.pixels;
      read.finest = std::min(read.finest, rho);
      const double bin =
          std::floor((std::log2(std::max(rho, 1e-300)) - TexelReads::kMinLog2) * TexelReads::kBinsPerOctave);
      ++read.log2_rho[std::size_t(std::clamp(bin, 0.0, double(TexelReads::kBins - 1)))];
    }
  });
  std::vector<TexelReads> out(images);
  for (const std::vector<TexelReads>& mine : reads)
    for (std::size_t i = 0; i < images; ++i) out[i].add(mine[i]);
  return out;
}

void write_png(const std::string& path, const RgbImage& image) {
  jt::Image8 out{image.width, image.height, 3, image.rgb};
  jt::write_png(path, out);
}

}  // namespace jt::render
