// How finely a view reads each image (render::texel_reads): on a plane facing the camera
// every pixel covers the same patch of texture, so the answer has a closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/gltf_asset.h"
#include "render/renderer.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"

namespace {

using jt::render::Camera;

// textured_grid's plane spans 1 x 1 world units in z = 0, facing +z; its texture is 64 texels across.
constexpr double kTexels = 64;

struct FrontView {
  jt::render::Scene scene;
  Camera cam;
};

FrontView front_view(const jt::GltfAsset& asset, double degrees) {
  FrontView v{jt::render::build_scene(asset), {}};
  const jt::render::Bounds box = jt::render::drawn_bounds(v.scene);
  jt::render::ViewingCondition viewing;
  viewing.distance = viewing.distance_for_visual_angle(degrees, box.half_largest_side());
  v.cam = jt::render::frame_camera(box, {0, 0}, viewing);
  return v;
}

// One pixel's width on the plane z = 0, in world units: the next pixel's ray, one step of
// 2 tan(half fov) / width along the camera's right, meets the plane that much farther on.
double pixel_on_plane(const Camera& cam) { return cam.eye.z() * 2.0 * cam.tan_half_x / cam.width; }

TEST(TexelFootprints, APlaneFacingTheCameraIsReadAtItsTexelsPerPixel) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::textured_grid(dir.path(), 4).path.string());
  for (double degrees : {2.0, 6.0, 20.0}) {
    const FrontView v = front_view(asset, degrees);
    const std::vector<jt::render::TexelReads> reads = jt::render::texel_reads(v.scene, v.cam);
    ASSERT_EQ(reads.size(), 1u);
    const double expected = kTexels * pixel_on_plane(v.cam);
    EXPECT_NEAR(reads[0].finest, expected, 1e-3 * expected) << degrees << " degrees";
    // Every pixel reads it alike (one histogram bin), so every quantile is that footprint.
    for (double q : {0.0, 0.01, 0.5, 0.99}) EXPECT_DOUBLE_EQ(reads[0].quantile(q), reads[0].finest) << q;
    // The plane covers about (1 / pixel)^2 pixels, its texture at most 4 of them in the 8 x 8 grid
    // of footprint bins, and no sampler here lacks mipmaps.
    const double covered = 1.0 / (pixel_on_plane(v.cam) * pixel_on_plane(v.cam));
    EXPECT_NEAR(double(reads[0].pixels), covered, 0.05 * covered + 4 / pixel_on_plane(v.cam));
    EXPECT_EQ(reads[0].unfiltered, 0u);
  }
  // Seen smaller, each pixel covers more texels.
  const FrontView far = front_view(asset, 2), near = front_view(asset, 20);
  EXPECT_GT(jt::render::texel_reads(far.scene, far.cam)[0].finest,
            4 * jt::render::texel_reads(near.scene, near.cam)[0].finest);
}

TEST(TexelFootprints, QuantilesSplitTheReadsOfTwoViewsAddedTogether) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::textured_grid(dir.path(), 4).path.string());
  const FrontView far = front_view(asset, 3), near = front_view(asset, 12);
  jt::render::TexelReads both = jt::render::texel_reads(far.scene, far.cam)[0];
  const jt::render::TexelReads near_reads = jt::render::texel_reads(near.scene, near.cam)[0];
  const std::uint64_t far_pixels = both.pixels;
  both.add(near_reads);
  EXPECT_EQ(both.pixels, far_pixels + near_reads.pixels);
  EXPECT_EQ(both.finest, near_reads.finest);
  // The near view has (12/3)^2 = 16 times the far view's pixels, all of them finer.
  const double near_share = double(near_reads.pixels) / double(both.pixels);
  EXPECT_LT(both.quantile(0.5 * near_share), 1.01 * near_reads.finest);
  EXPECT_GT(both.quantile(near_share + 0.5 * (1 - near_share)), 3 * near_reads.finest);
}

TEST(TexelFootprints, ASamplerWithoutMipmapsAlwaysReadsLevelZero) {
  jt::test::TempDir dir;
  jt::GltfAsset asset = jt::read_gltf_asset(jt::test::textured_grid(dir.path(), 4).path.string());
  asset.doc["samplers"][0]["minFilter"] = 9729;  // LINEAR: no mipmaps
  const FrontView v = front_view(asset, 2);
  const jt::render::TexelReads reads = jt::render::texel_reads(v.scene, v.cam)[0];
  EXPECT_EQ(reads.finest, 0.0);
  EXPECT_GT(reads.unfiltered, 0u);
  EXPECT_EQ(reads.unfiltered, reads.pixels);
  EXPECT_EQ(reads.quantile(0.5), std::numeric_limits<double>::infinity());
}

TEST(TexelFootprints, AnImageNoPixelReadsIsInfinitelyCoarse) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::textured_grid(dir.path(), 4).path.string());
  FrontView v = front_view(asset, 6);
  // Turned away: the camera looks from behind the single-sided plane, so nothing is drawn.
  v.cam = jt::render::frame_camera(jt::render::drawn_bounds(v.scene), {180, 0}, [&] {
    jt::render::ViewingCondition viewing;
    viewing.distance = 10;
    return viewing;
  }());
  const jt::render::TexelReads reads = jt::render::texel_reads(v.scene, v.cam)[0];
  EXPECT_EQ(reads.finest, std::numeric_limits<double>::infinity());
  EXPECT_EQ(reads.pixels, 0u);
}

}  // namespace
