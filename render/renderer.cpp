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

namespace jt::render {
namespace {

constexpr int kTile = 16;
constexpr float kPi = 3.14159265358979323846f;

using V3 = Eigen::Vector3f;

// What shading needs about the lights for one view, in world space.
struct ViewLights {
  V3 key_dir, up;
  float key, sky, ground;
};

inline V3 hemisphere(const ViewLights& lights, const V3& dir) {
  const float w = 0.5f * (1.f + std::clamp(dir.dot(lights.up), -1.f, 1.f));
  return V3::Constant(lights.ground + (lights.sky - lights.ground) * w);
}

// The surface seen by one ray, shaded. `dir` is the ray direction (not unit), `tri` the hit triangle.
V3 shade(const Scene& s, const ViewLights& lights, const Eigen::Vector3d& eye, const Eigen::Vector3d& dir,
         std::uint32_t tri, float embree_u, float embree_v) {
  const auto& t = s.triangles[tri];
  const Eigen::Vector3d p0 = s.positions[t[0]].cast<double>(), p1 = s.positions[t[1]].cast<double>(),
                        p2 = s.positions[t[2]].cast<double>();
  // Barycentrics re-derived in double (Moller-Trumbore), so they do not depend on which of Embree's
  // SIMD kernels found the hit.
  const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0, pv = dir.cross(e2);
  const double det = e1.dot(pv);
  double bu = embree_u, bv = embree_v;
  if (std::abs(det) > 1e-300) {
    const Eigen::Vector3d tv = eye - p0;
    bu = tv.dot(pv) / det;
    bv = dir.dot(tv.cross(e1)) / det;
  }
  bu = std::clamp(bu, 0.0, 1.0);
  bv = std::clamp(bv, 0.0, 1.0);
  if (bu + bv > 1.0) {
    const double k = 1.0 / (bu + bv);
    bu *= k;
    bv *= k;
  }
  const float w1 = float(bu), w2 = float(bv), w0 = 1.f - w1 - w2;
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
      const Eigen::Vector2f uv = uv_at(1);
      const Eigen::Vector4f c = sample_bilinear(images[std::size_t(mat.normal.image)], mat.normal.wrap_s,
                                                mat.normal.wrap_t, uv.x(), uv.y(), false);
      const V3 m((2 * c.x() - 1) * mat.normal_scale, (2 * c.y() - 1) * mat.normal_scale, 2 * c.z() - 1);
      const V3 nm = tan * m.x() + bit * m.y() + n * m.z();
      if (nm.squaredNorm() > 1e-12f) n = nm.normalized();
    }
  }

  V3 base = mat.base_color_factor.head<3>().cwiseProduct(w0 * s.colors[t[0]] + w1 * s.colors[t[1]] +
                                                         w2 * s.colors[t[2]]);
  if (mat.base_color.valid()) {
    const Eigen::Vector2f uv = uv_at(0);
    const Eigen::Vector4f c =
        sample_bilinear(images[std::size_t(mat.base_color.image)], mat.base_color.wrap_s,
                        mat.base_color.wrap_t, uv.x(), uv.y(), true);
    base = base.cwiseProduct(c.head<3>());
  }
  float metallic = mat.metallic, roughness = mat.roughness;
  if (mat.metallic_roughness.valid()) {
    const Eigen::Vector2f uv = uv_at(2);
    const Eigen::Vector4f c =
        sample_bilinear(images[std::size_t(mat.metallic_roughness.image)], mat.metallic_roughness.wrap_s,
                        mat.metallic_roughness.wrap_t, uv.x(), uv.y(), false);
    roughness *= c.y();
    metallic *= c.z();
  }
  metallic = std::clamp(metallic, 0.f, 1.f);
  // alpha below 1e-3 would make the GGX peak a numerical spike narrower than any sample grid sees.
  const float alpha = std::max(roughness * roughness, 1e-3f), a2 = alpha * alpha;
  const float spec = mat.specular;
  const V3 diffuse = base * (1.f - metallic);

  const float nv = std::max(n.dot(view), 1e-4f);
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
    const float f1 = 1.f - vh, f2 = f1 * f1, f5 = f2 * f2 * f1;
    const float fd = spec * (0.04f + 0.96f * f5);
    const V3 fm = base + (V3::Ones() - base) * f5;
    const V3 f = V3::Constant((1.f - metallic) * fd) + metallic * fm;
    out += lights.key * nl * (diffuse * (1.f - fd) + kPi * d * vis * f);
  }
  const V3 r = 2.f * n.dot(view) * n - view;
  const V3 ambient_diffuse = diffuse * (1.f - 0.04f * spec);
  const V3 ambient_spec = V3::Constant((1.f - metallic) * 0.04f * spec) + metallic * base;
  out +=
      ambient_diffuse.cwiseProduct(hemisphere(lights, n)) + ambient_spec.cwiseProduct(hemisphere(lights, r));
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
  }
  std::uint8_t operator()(float linear) const {
    int k = 0;
    for (int step = 128; step > 0; step >>= 1)
      if (threshold[k + step] <= linear) k += step;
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

RgbImage render(const Scene& scene, const Camera& cam, const RenderSettings& settings) {
  const int ss = settings.samples_per_side;
  if (ss < 1 || ss > 8) throw std::invalid_argument("render: samples_per_side must be 1..8");
  if (cam.width < 1 || cam.height < 1 || cam.width > 16384 || cam.height > 16384)
    throw std::invalid_argument("render: image size must be 1..16384 pixels a side");
  if (!scene.accel) throw std::invalid_argument("render: the scene has no acceleration structure");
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

  const int tiles_x = (img.width + kTile - 1) / kTile, tiles_y = (img.height + kTile - 1) / kTile;
  const std::size_t max_rays = std::size_t(kTile) * kTile * std::size_t(ss) * std::size_t(ss);
  // Ray buffers are per thread and reused tile after tile: no allocation in the pixel loop.
  tbb::enumerable_thread_specific<std::vector<RTCRayHit>> buffers(
      [max_rays] { return std::vector<RTCRayHit>(max_rays); });
  const Eigen::Vector3f bg = settings.background;
  const Eigen::Vector3f org = cam.eye.cast<float>();
  const float inv_ss = 1.f / float(ss);
  const SrgbEncoder& encode = encoder();

  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y), [&](const tbb::blocked_range<int>& range) {
    std::vector<RTCRayHit>& rays = buffers.local();
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
      const int x1 = std::min(x0 + kTile, img.width), y1 = std::min(y0 + kTile, img.height);
      unsigned n = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          for (int j = 0; j < ss; ++j)
            for (int i = 0; i < ss; ++i) {
              const double sx = (x + (i + 0.5) * inv_ss) / img.width * 2.0 - 1.0;
              const double sy = 1.0 - (y + (j + 0.5) * inv_ss) / img.height * 2.0;
              const Eigen::Vector3d d =
                  cam.forward + sx * cam.tan_half_x * cam.right + sy * cam.tan_half_y * cam.up;
              RTCRayHit& r = rays[n++];
              r.ray.org_x = org.x(), r.ray.org_y = org.y(), r.ray.org_z = org.z();
              r.ray.dir_x = float(d.x()), r.ray.dir_y = float(d.y()), r.ray.dir_z = float(d.z());
              r.ray.tnear = 0.f;
              r.ray.tfar = std::numeric_limits<float>::infinity();
              r.ray.time = 0.f;
              r.ray.mask = 0xffffffffu;
              r.ray.id = 0;
              r.ray.flags = 0;
              r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
              r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            }
      intersect(*scene.accel, rays.data(), n);
      unsigned k = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          Eigen::Vector3f sum = Eigen::Vector3f::Zero();
          for (int q = 0; q < ss * ss; ++q, ++k) {
            const RTCRayHit& r = rays[k];
            if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
              sum += bg;
              continue;
            }
            // The ray's direction as a double, exactly as generated, for the double-precision hit.
            const Eigen::Vector3d d(r.ray.dir_x, r.ray.dir_y, r.ray.dir_z);
            sum += shade(scene, lights, org.cast<double>(), d,
                         scene.accel->triangle(r.hit.geomID, r.hit.primID), r.hit.u, r.hit.v);
          }
          sum *= inv_ss * inv_ss;
          std::uint8_t* px = img.rgb.data() + 3 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x));
          px[0] = encode(sum.x());
          px[1] = encode(sum.y());
          px[2] = encode(sum.z());
        }
    }
  });
  return img;
}

void write_png(const std::string& path, const RgbImage& image) {
  jt::Image8 out{image.width, image.height, 3, image.rgb};
  jt::write_png(path, out);
}

}  // namespace jt::render
