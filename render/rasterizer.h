// Which triangle each sample of a view sees, found by z-buffer rasterization instead of ray casting.
//
// The samples are the ray caster's (renderer.h): samples_per_side x samples_per_side per pixel on a
// regular grid of sub-pixel centres, so a sample's answer can be checked against the ray through it.
// A triangle covers a sample when the sample lies inside its three edges in screen space; the
// closest covering triangle (largest 1/depth, interpolated linearly in screen space, which is exact
// for a perspective projection) wins, and an exact tie goes to the lower triangle index.
//
// Watertight and deterministic:
//  - each edge's function is evaluated in double precision in one canonical orientation (its
//    endpoints sorted), so the two triangles that share an edge compute bit-identical values with
//    opposite signs, and a sample exactly on the edge is given to exactly one of them by the
//    top-left rule (D3D10 / OpenGL rasterization rules): no gaps, no double cover;
//  - the image is cut into tiles, each tile resolved by one task over the triangles binned to it in
//    index order, so the result is a function of the scene and camera alone, whatever the threads.
// Single-sided triangles (Scene::triangles[0, single_sided)) seen from behind are culled, by the
// same test the ray caster applies (the ray direction against the triangle's own e1 x e2). Triangles
// crossing the plane just in front of the eye are clipped to it (Sutherland-Hodgman), keeping their
// index: the ray caster sees everything in front of the eye, so nothing nearer is dropped that a
// ray would hit but a sliver of 1e-6 of the view distance.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "render/camera.h"
#include "render/scene.h"

namespace jt::render {

struct Visibility {
  static constexpr std::uint32_t kNone = 0xffffffffu;  // no triangle: the background
  int width = 0, height = 0, samples_per_side = 1;
  // Per sample: pixel-major, rows from the top; the samples of pixel (x, y) are contiguous, row by
  // row: index ((y * width + x) * s + j) * s + i for sub-sample column i and row j, s = samples_per_side.
  std::vector<std::uint32_t> triangle;
  std::uint32_t at(int x, int y, int i, int j) const {
    const std::size_t s = std::size_t(samples_per_side);
    return triangle[((std::size_t(y) * std::size_t(width) + std::size_t(x)) * s + std::size_t(j)) * s +
                    std::size_t(i)];
  }
};

// Throws std::invalid_argument on a camera or sample count the renderer would refuse.
Visibility rasterize(const Scene& scene, const Camera& camera, int samples_per_side);

// The resolved samples of one tile of pixels, [x0, x1) x [y0, y1): the triangle seen by sub-sample
// (i, j) of pixel (x, y) is at(x, y, i, j). Valid only during the call it is handed to.
struct SampleTile {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0, samples_per_side = 1;
  const std::uint32_t* ids = nullptr;  // rows of sample ids from the tile's first sample
  std::size_t stride = 0;              // ids per sample row
  bool empty = false;                  // no triangle reaches the tile: every id is Visibility::kNone
  std::uint32_t at(int x, int y, int i, int j) const {
    const int s = samples_per_side;
    return ids[std::size_t((y - y0) * s + j) * stride + std::size_t((x - x0) * s + i)];
  }
};

// The same visibility, handed over a tile at a time as each tile is resolved (concurrently, from
// TBB's threads), so a renderer can shade it while it is in cache and no image-sized buffer of
// samples is ever allocated. Every pixel of the image is in exactly one tile.
void rasterize_tiles(const Scene& scene, const Camera& camera, int samples_per_side,
                     const std::function<void(const SampleTile&)>& each_tile);

}  // namespace jt::render
