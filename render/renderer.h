// Offscreen, deterministic, supersampled renders of glTF assets and bare meshes, for scoring a tune
// candidate against its original with an image metric (ColorVideoVDP).
//
// Visibility: opaque scenes are rasterized (render/rasterizer.h: a z-buffer at the sample points
// below, exact on shared edges), each pixel shading each triangle it sees once at the centroid of
// the samples that triangle covers, as MSAA does; scenes with MASK or BLEND surfaces, and every
// scene with RenderSettings::ray_cast, are ray cast, each sample shaded on its own. The two agree
// to ColorVideoVDP 9.9 JOD or more on every view of the shared assets and meshes
// (tests/tuner/raster_agreement_test.cpp); the rasterizer is about twice as fast (bench_render).
//
// Ray casting: Embree 3 (CPU ray casting of primary rays), chosen over Mesa offscreen OpenGL (OSMesa or
// EGL surfaceless on llvmpipe) because
//  - determinism: every pixel is a pure function of its own rays. Embree only answers "which
//    triangle does this ray hit first"; the hit point, barycentrics, texture lookups and shading are
//    computed here in plain C++ (the hit re-derived in double precision from the triangle's corners),
//    so neither thread count, scheduling nor Embree's SIMD width changes a byte. llvmpipe JIT-compiles
//    shaders for the host CPU (FMA or not, vector width), and its rasterisation rules and MSAA
//    resolve belong to the Mesa version installed, so bytes could differ between machines.
//  - speed: the BVH over 100K triangles builds in tens of milliseconds, coherent primary rays are
//    traced a tile at a time (rtcIntersect1M), shading runs once per sample with no overdraw, and
//    the work splits into independent tiles for TBB. Measured (tests/bench/bench_render): a
//    100K-triangle 1920x1080 view with 2x2 samples costs about 0.35 s of CPU (0.2 s of it shading,
//    the rest Embree), i.e. under 0.2 s on two free cores; 0.4-0.8 s wall while two other builds
//    shared the two cores.
//  - analytic checks: a ray cast is exactly "the surface seen through this sample point", so a
//    rendered sphere can be compared with the closed form sample by sample, with no rasterisation
//    rule, depth-buffer precision or driver state between them.
//
// Image formation: each pixel averages samples_per_side x samples_per_side rays through a regular
// grid of sub-pixel centres (a box filter); each sample's linear colour is clamped to [0, 1] (what a
// framebuffer keeps of it) before the average, which is encoded to 8-bit sRGB (IEC 61966-2-1),
// rounded to nearest. No tone mapping. What is drawn of an asset: render/scene.h.
//
// Shading (all in linear RGB): three.js's MeshStandardMaterial / MeshPhysicalMaterial (0.187) as
// GLTFLoader sets them up, under a key light and a hemisphere light and no environment map:
//   base = baseColorFactor * baseColorTexture (sRGB-decoded) * COLOR_0 (rgb).
//   m = metallic, r = max(roughness, 0.045) (factor * texture's G; metallic * its B), alpha = r^2,
//   s = KHR_materials_specular's specularFactor (1 without it), n = the shading normal (vertex normals
//   interpolated, perturbed by the normal map in the tangent frame; the geometric normal for
//   primitives without NORMAL; flipped towards the viewer on the back of double-sided triangles).
//   Every texture slot reads its own texCoord with its own KHR_texture_transform. Textures are
//   sampled as WebGL samples them (render/texture.h): trilinearly from mipmaps, the level set by
//   the pixel's footprint (where the rays through the next pixels right and down meet the
//   triangle's plane, the same for every sample of a pixel, as a GPU's derivatives are), bilinearly
//   at full resolution where magnified or where the sampler has no mipmaps. The MASK alpha test
//   (ray cast) reads the base colour's full resolution.
//   Key light: directional, from camera-space direction (1, 2, 3) normalised (right, up, towards
//   the viewer), intensity E = 2/pi; hemisphere light about the camera's up axis, sky 1.5/pi white,
//   ground 1.5/pi * 0x444444 (sRGB). In three.js terms: DirectionalLight(0xffffff, 2) at (1, 2, 3) in
//   camera space aimed at the camera, HemisphereLight(0xffffff, 0x444444, 1.5) positioned at the
//   camera's up (tests/web/render_agreement.test.mjs draws with exactly these, and checks the two
//   renderers agree).
//   f0d = 0.04 s, f90 = (1 - m) s + m, f0 = (1 - m) f0d + m base, (A, B) = DFG(r, n.v) (render/dfg.h),
//   Fr(f0) = f0 (1 - g) + f90 g with g = (1 - v.h)^5 (Schlick; three.js's F_Schlick fits it by
//   2^((-5.55473 v.h - 6.98316) v.h), under 0.004 away).
//   Direct:  E * (n.l) * [ (1 - m) base (1 - Fr(f0d)) + pi * Fr(f0) * D * Vis * (1 + f0 (1/(A+B) - 1)) ]
//     for n.l > 0, D = GGX: alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2),
//     Vis = height-correlated Smith: 0.5 / (n.l sqrt((n.v)^2 (1 - alpha^2) + alpha^2)
//                                          + n.v sqrt((n.l)^2 (1 - alpha^2) + alpha^2)),
//     the last factor giving back the energy of multiple scattering (Turquin 2019, as three.js).
//   Hemisphere: ao (1 - m) base (1 - Fss - Fms Ems) H(n), H(x) = ground + (sky - ground) (1 + x.up) / 2,
//     Fss = f0d A + f90 B, Ems = 1 - A - B, Favg = f0d + (1 - f0d) / 21, Fms = Fss Favg / (1 - Ems Favg)
//     (Fdez-Aguera's multiple scattering, three.js's computeMultiscattering). three.js has no radiance
//     to reflect without an environment map, so the hemisphere lights the diffuse layer only: metals
//     show the key light's highlight and are dark elsewhere, in both renderers.
//     ao = 1 + strength (occlusionTexture.R - 1) (1 without one): as three.js's aoMap, occlusion
//     darkens the indirect (hemisphere) light only, never the key light.
//   Emission: + emissiveFactor * emissiveStrength (KHR_materials_emissive_strength) *
//     emissiveTexture (sRGB-decoded), unlit, as three.js adds totalEmissiveRadiance.
//   Not modelled: three.js's geometryRoughness (a roughness increase from screen-space normal
//   derivatives, about 0 on smooth surfaces).
//   With specular = 0 and m = 0 this is exactly Lambert: base (E max(0, n.l) + H(n)), which the
//   analytic sphere test checks (tolerance 3/255 per channel at pixels two or more pixels inside the
//   silhouette; silhouette area within 1% of the disc's).
//   Background: white (the reference renders' background).
//
// Alpha (glTF 2.0 §3.9.4), alpha = baseColorFactor.a * baseColorTexture.a * COLOR_0.a (1 for VEC3):
//   OPAQUE ignores alpha. MASK: a hit whose alpha is below alphaCutoff (default 0.5) is passed
//   through, as three.js's alphaTest discards the fragment. BLEND: the ray goes on through every
//   blended surface (the nearest BlendLayers::kMax = 8 before the closest opaque hit are kept), and
//   each is composited over what is behind it back to front, c = a * layer + (1 - a) * c, on
//   sRGB-ENCODED values (three.js blends in the 8-bit sRGB canvas it draws to, not in linear light).
//   Where the ordering differs from three.js: three.js draws opaque objects first, then transparent
//   objects sorted per object (by the depth of its bounding sphere's centre, back to front), each object's
//   triangles in index order, back faces before front faces when double-sided, and writes no depth
//   for them (GLTFLoader sets depthWrite false); here the blended surfaces of every sample are
//   ordered by their own distance. The two agree wherever no two blended surfaces overlap in a pixel
//   or their objects' order is their per-pixel order.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/scene.h"

namespace jt::render {

struct RenderSettings {
  int samples_per_side = 2;  // 1..8; 2 (4 samples per pixel) keeps 1080p views of 100K triangles fast
  Eigen::Vector3f background = {1, 1, 1};  // linear RGB
  // Visibility of opaque scenes: false, by z-buffer (render/rasterizer.h), each pixel shading each
  // triangle it sees once; true, by casting every sample's ray and shading every sample (the
  // reference the rasterized path is tested against). Scenes with MASK or BLEND triangles are
  // always ray cast: their visibility depends on the texture's alpha at every sample.
  bool ray_cast = false;
};

// 8-bit sRGB, rows from the top, 3 bytes per pixel.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + 3 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
  }
};

// The lights and the shading model above, as constants (for tests and documentation).
struct Lighting {
  static Eigen::Vector3d key_direction(const Camera& cam);  // unit, from the surface towards the light
  static constexpr double kKey = 2.0 / 3.14159265358979323846;
  static constexpr double kSky = 1.5 / 3.14159265358979323846;
  static double ground();  // kSky * srgb_to_linear(0x44)
};

// Renders one view. Parallel over 16x16-pixel tiles (TBB); each pixel's bytes depend only on the
// scene, the camera and the settings. Throws std::invalid_argument on bad settings or camera size.
RgbImage render(const Scene& scene, const Camera& camera, const RenderSettings& settings = {});

// Which material each pixel shows (one ray through the pixel centre, the same hit rules as
// render(): the nearest BLEND surface in front of the closest hit, else the closest hit), as an
// index into scene.materials->materials, row-major from the top; -1 where the ray meets nothing.
// For tests that compare colours per material with another renderer.
std::vector<std::int32_t> material_ids(const Scene& scene, const Camera& camera);

// How finely one image is read in a view (or several views, added up), for sizing images to a
// viewing distance: over the rays through pixel centres whose surface samples the image, rho
// (level-0 texels per pixel, the longer side of the pixel's footprint, from which render/texture.h
// sets the mipmap level) as its smallest value and a histogram of log2(rho). A pixel read at
// rho >= 2^k never reads above mipmap level k. Pixels that read the image through a sampler
// without mipmaps (level 0 whatever the footprint) are counted apart.
struct TexelReads {
  static constexpr int kBinsPerOctave = 8;
  static constexpr int kMinLog2 = -16, kMaxLog2 = 16;  // rho outside is counted in the end bins
  static constexpr int kBins = (kMaxLog2 - kMinLog2) * kBinsPerOctave;
  double finest = std::numeric_limits<double>::infinity();  // +infinity: no pixel reads it
  std::uint64_t pixels = 0;                                 // every pixel that reads it
  std::uint64_t unfiltered = 0;                             // of which through a sampler without mipmaps
  std::array<std::uint64_t, kBins> log2_rho{};              // the mipmapped reads
  void add(const TexelReads& other);
  // The rho below which a fraction q (0..1) of the mipmapped reads lie: the lower edge of the
  // histogram bin (1/8 octave) where that fraction is reached, or `finest` when that is larger;
  // +infinity when no read is mipmapped.
  double quantile(double q) const;
};
// One per image of scene.materials->images.
std::vector<TexelReads> texel_reads(const Scene& scene, const Camera& camera);

// Writes the image as an 8-bit RGB PNG (core/image_codec). Throws MeshIoError naming the path.
void write_png(const std::string& path, const RgbImage& image);

}  // namespace jt::render
