#include "render/rasterizer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace jt::render {
namespace {

constexpr int kTilePixels = 16;

// A point in sample space (x right, y down, sample (a, b) centred at (a + 0.5, b + 0.5)) with its
// 1 / depth along the view axis.
struct ScreenPoint {
  double x, y, w;
};

// Camera-space coordinates: along right, up and forward (the depth).
struct CameraPoint {
  double x, y, z;
};

// One edge in its canonical orientation (endpoints sorted by x, then y), so the two triangles that
// share it evaluate bit-identical values.
struct Edge {
  double ax, ay, dx, dy;
  double at(double px, double py) const { return dx * (py - ay) - dy * (px - ax); }
};

Edge canonical_edge(const ScreenPoint& p, const ScreenPoint& q) {
  const bool keep = p.x < q.x || (p.x == q.x && p.y < q.y);
  const ScreenPoint& a = keep ? p : q;
  const ScreenPoint& b = keep ? q : p;
  return {a.x, a.y, b.x - a.x, b.y - a.y};
}

// A triangle ready to scan: its edges, the side of each edge it lies on (+1: where the canonical
// edge function is positive), the 1 / depth of the vertex opposite each edge, and its sample box.
struct ScanTriangle {
  Edge edge[3];
  double side[3];
  double w[3];
  std::uint32_t id;
  int a0, b0, a1, b1;  // inclusive sample-index box, inside the image
};

class Projector {
 public:
  Projector(const Camera& cam, int samples_per_side)
      : cam_(cam),
        sx_(0.5 * cam.width * samples_per_side),
        sy_(0.5 * cam.height * samples_per_side),
        columns_(cam.width * samples_per_side),
        rows_(cam.height * samples_per_side) {}

  CameraPoint to_camera(const Eigen::Vector3f& p) const {
    const Eigen::Vector3d q = p.cast<double>() - cam_.eye;
    return {q.dot(cam_.right), q.dot(cam_.up), q.dot(cam_.forward)};
  }
  // The sample-space point the ray through it would be generated at (renderer.cpp's sample grid).
  ScreenPoint to_screen(const CameraPoint& c) const {
    const double X = c.x / (c.z * cam_.tan_half_x), Y = c.y / (c.z * cam_.tan_half_y);
    return {(X + 1.0) * sx_, (1.0 - Y) * sy_, 1.0 / c.z};
  }
  int columns() const { return columns_; }
  int rows() const { return rows_; }

 private:
  const Camera& cam_;
  double sx_, sy_;
  int columns_, rows_;
};

// Adds the triangle (a, b, c) to `out` unless it is degenerate on screen or covers no sample centre.
void add_scan_triangle(const ScreenPoint& a, const ScreenPoint& b, const ScreenPoint& c, std::uint32_t id,
                       const Projector& proj, std::vector<ScanTriangle>& out) {
  const ScreenPoint v[3] = {a, b, c};
  ScanTriangle t;
  t.id = id;
  for (int k = 0; k < 3; ++k) {
    const ScreenPoint& p = v[(k + 1) % 3];
    const ScreenPoint& q = v[(k + 2) % 3];
    t.edge[k] = canonical_edge(p, q);
    const double opposite = t.edge[k].at(v[k].x, v[k].y);
    if (!(opposite != 0.0) || !std::isfinite(opposite)) return;  // degenerate (or NaN) on screen
    t.side[k] = opposite > 0 ? 1.0 : -1.0;
    t.w[k] = v[k].w;
  }
  const double min_x = std::min({a.x, b.x, c.x}), max_x = std::max({a.x, b.x, c.x});
  const double min_y = std::min({a.y, b.y, c.y}), max_y = std::max({a.y, b.y, c.y});
  // Sample a is centred at a + 0.5: the covered columns are ceil(min - 0.5) .. floor(max - 0.5).
  const double lo_x = std::max(std::ceil(min_x - 0.5), 0.0),
               hi_x = std::min(std::floor(max_x - 0.5), proj.columns() - 1.0);
  const double lo_y = std::max(std::ceil(min_y - 0.5), 0.0),
               hi_y = std::min(std::floor(max_y - 0.5), proj.rows() - 1.0);
  if (!(lo_x <= hi_x) || !(lo_y <= hi_y)) return;
  t.a0 = int(lo_x), t.a1 = int(hi_x), t.b0 = int(lo_y), t.b1 = int(hi_y);
  out.push_back(t);
}

// Clips the triangle to z >= near in camera space and adds what is left (one or two triangles).
void add_clipped(const CameraPoint (&c)[3], double near, std::uint32_t id, const Projector& proj,
                 std::vector<ScanTriangle>& out) {
  std::array<CameraPoint, 4> poly;
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const CameraPoint& p = c[k];
    const CameraPoint& q = c[(k + 1) % 3];
    const bool p_in = p.z >= near, q_in = q.z >= near;
    if (p_in) poly[std::size_t(n++)] = p;
    if (p_in != q_in) {
      const double t = (near - p.z) / (q.z - p.z);
      poly[std::size_t(n++)] = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), near};
    }
  }
  if (n < 3) return;
  const ScreenPoint s0 = proj.to_screen(poly[0]);
  for (int k = 1; k + 1 < n; ++k)
    add_scan_triangle(s0, proj.to_screen(poly[std::size_t(k)]), proj.to_screen(poly[std::size_t(k + 1)]), id,
                      proj, out);
}

// The plane in front of the eye that triangles are clipped to: a millionth of the way to the far
// side of the scene's bounding sphere, so that it removes nothing a viewer could see.
double near_plane(const Scene& scene, const Camera& cam) {
  const double reach = (scene.center - cam.eye).norm() + scene.radius;
  return std::max(reach, 1e-30) * 1e-6;
}

std::vector<ScanTriangle> prepare(const Scene& scene, const Camera& cam, const Projector& proj) {
  std::vector<CameraPoint> cp(scene.positions.size());
  for (std::size_t i = 0; i < cp.size(); ++i) cp[i] = proj.to_camera(scene.positions[i]);
  const double near = near_plane(scene, cam);
  std::vector<ScanTriangle> out;
  out.reserve(scene.triangles.size());
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const auto& tri = scene.triangles[t];
    if (t < scene.single_sided) {
      // The ray caster's rule (accelerator.cpp): culled when the ray direction and e1 x e2 do not
      // oppose; every ray to a point of the triangle's plane has the sign of (p0 - eye).n.
      const Eigen::Vector3f& p0 = scene.positions[tri[0]];
      const Eigen::Vector3f n = (scene.positions[tri[1]] - p0).cross(scene.positions[tri[2]] - p0);
      if ((p0.cast<double>() - cam.eye).dot(n.cast<double>()) >= 0) continue;
    }
    const CameraPoint c[3] = {cp[tri[0]], cp[tri[1]], cp[tri[2]]};
    if (c[0].z < near && c[1].z < near && c[2].z < near) continue;
    if (c[0].z >= near && c[1].z >= near && c[2].z >= near) {
      add_scan_triangle(proj.to_screen(c[0]), proj.to_screen(c[1]), proj.to_screen(c[2]), std::uint32_t(t),
                        proj, out);
    } else {
      add_clipped(c, near, std::uint32_t(t), proj, out);
    }
  }
  return out;
}

// Per tile, the indices into the scan list of the triangles whose box touches it, in list order
// (which is triangle order): a counting pass, then a fill.
struct Bins {
  int tiles_x = 0, tiles_y = 0, tile_samples = 0;
  std::vector<std::size_t> first;  // tiles + 1 offsets
  std::vector<std::uint32_t> items;
};

Bins bin(const std::vector<ScanTriangle>& tris, const Projector& proj, int samples_per_side) {
  Bins b;
  b.tile_samples = kTilePixels * samples_per_side;
  b.tiles_x = (proj.columns() + b.tile_samples - 1) / b.tile_samples;
  b.tiles_y = (proj.rows() + b.tile_samples - 1) / b.tile_samples;
  const std::size_t tiles = std::size_t(b.tiles_x) * std::size_t(b.tiles_y);
  std::vector<std::size_t> count(tiles + 1, 0);
  for (const ScanTriangle& t : tris)
    for (int ty = t.b0 / b.tile_samples; ty <= t.b1 / b.tile_samples; ++ty)
      for (int tx = t.a0 / b.tile_samples; tx <= t.a1 / b.tile_samples; ++tx)
        ++count[std::size_t(ty) * std::size_t(b.tiles_x) + std::size_t(tx)];
  b.first.assign(tiles + 1, 0);
  for (std::size_t i = 0; i < tiles; ++i) b.first[i + 1] = b.first[i] + count[i];
  b.items.resize(b.first[tiles]);
  std::vector<std::size_t> next(b.first.begin(), b.first.end() - 1);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const ScanTriangle& t = tris[i];
    for (int ty = t.b0 / b.tile_samples; ty <= t.b1 / b.tile_samples; ++ty)
      for (int tx = t.a0 / b.tile_samples; tx <= t.a1 / b.tile_samples; ++tx)
        b.items[next[std::size_t(ty) * std::size_t(b.tiles_x) + std::size_t(tx)]++] = std::uint32_t(i);
  }
  return b;
}

// Scans one row of samples [a0, a1] at height py: where the triangle covers a sample centre and
// is nearer than what the row holds, it takes the sample. A sample exactly on an edge belongs to
// the triangle on the edge's positive side: for the canonical orientation that is one consistent
// half-plane rule, like the top-left rule, so shared edges and shared vertices are covered exactly
// once. Each edge value is dx (py - ay) - dy (px - ax) in that order of operations for every
// triangle, which is what makes a shared edge's values bit-identical.
inline void scan_row(const ScanTriangle& t, int a0, int a1, double py, double* depth, std::uint32_t* ids) {
  double row[3];
  bool negative_side[3];  // on the edge (value 0) counts as inside only on the positive side
  for (int k = 0; k < 3; ++k) {
    row[k] = t.edge[k].dx * (py - t.edge[k].ay);
    negative_side[k] = t.side[k] < 0;
  }
  for (int a = a0; a <= a1; ++a) {
    const double px = a + 0.5;
    const double e0 = (row[0] - t.edge[0].dy * (px - t.edge[0].ax)) * t.side[0];
    const double e1 = (row[1] - t.edge[1].dy * (px - t.edge[1].ax)) * t.side[1];
    const double e2 = (row[2] - t.edge[2].dy * (px - t.edge[2].ax)) * t.side[2];
    const bool out = (e0 < 0) | (e1 < 0) | (e2 < 0) | ((e0 == 0) & negative_side[0]) |
                     ((e1 == 0) & negative_side[1]) | ((e2 == 0) & negative_side[2]);
    if (out) continue;
    const double sum = e0 + e1 + e2;
    if (!(sum > 0)) continue;
    const double w = (e0 * t.w[0] + e1 * t.w[1] + e2 * t.w[2]) / sum;
    const std::size_t s = std::size_t(a - a0);
    // Strictly nearer only: an exact tie keeps the earlier (lower-index) triangle.
    if (w > depth[s]) {
      depth[s] = w;
      ids[s] = t.id;
    }
  }
}

void check_arguments(const Camera& cam, int ss) {
  if (ss < 1 || ss > 8) throw std::invalid_argument("render: samples_per_side must be 1..8");
  if (cam.width < 1 || cam.height < 1 || cam.width > 16384 || cam.height > 16384)
    throw std::invalid_argument("render: image size must be 1..16384 pixels a side");
}

}  // namespace

void rasterize_tiles(const Scene& scene, const Camera& cam, int samples_per_side,
                     const std::function<void(const SampleTile&)>& each_tile) {
  const int ss = samples_per_side;
  check_arguments(cam, ss);

  const Projector proj(cam, ss);
  const std::vector<ScanTriangle> tris = prepare(scene, cam, proj);
  const Bins bins = bin(tris, proj, ss);
  const int ts = bins.tile_samples;
  // One depth and id buffer per thread, reused tile after tile: no allocation per tile or sample.
  struct TileBuffers {
    std::vector<double> depth;
    std::vector<std::uint32_t> ids;
  };
  tbb::enumerable_thread_specific<TileBuffers> buffers([ts] {
    const std::size_t n = std::size_t(ts) * std::size_t(ts);
    return TileBuffers{std::vector<double>(n), std::vector<std::uint32_t>(n)};
  });

  const int tiles = bins.tiles_x * bins.tiles_y;
  tbb::parallel_for(0, tiles, [&](int tile) {
    const int tx = tile % bins.tiles_x, ty = tile / bins.tiles_x;
    const int a_lo = tx * ts, b_lo = ty * ts;
    const int a_hi = std::min(a_lo + ts, proj.columns()) - 1, b_hi = std::min(b_lo + ts, proj.rows()) - 1;
    TileBuffers& buf = buffers.local();
    const bool empty = bins.first[std::size_t(tile)] == bins.first[std::size_t(tile) + 1];
    if (!empty) std::fill(buf.depth.begin(), buf.depth.end(), -std::numeric_limits<double>::infinity());
    std::fill(buf.ids.begin(), buf.ids.end(), Visibility::kNone);
    for (std::size_t k = bins.first[std::size_t(tile)]; k < bins.first[std::size_t(tile) + 1]; ++k) {
      const ScanTriangle& t = tris[bins.items[k]];
      const int a0 = std::max(t.a0, a_lo), a1 = std::min(t.a1, a_hi);
      const int b0 = std::max(t.b0, b_lo), b1 = std::min(t.b1, b_hi);
      for (int b = b0; b <= b1; ++b) {
        const std::size_t row = std::size_t(b - b_lo) * std::size_t(ts) + std::size_t(a0 - a_lo);
        scan_row(t, a0, a1, b + 0.5, buf.depth.data() + row, buf.ids.data() + row);
      }
    }
    SampleTile out;
    out.x0 = a_lo / ss;
    out.y0 = b_lo / ss;
    out.x1 = (a_hi + 1) / ss;
    out.y1 = (b_hi + 1) / ss;
    out.samples_per_side = ss;
    out.ids = buf.ids.data();
    out.stride = std::size_t(ts);
    out.empty = empty;
    each_tile(out);
  });
}

Visibility rasterize(const Scene& scene, const Camera& cam, int samples_per_side) {
  const int ss = samples_per_side;
  Visibility vis;
  vis.width = cam.width;
  vis.height = cam.height;
  vis.samples_per_side = ss;
  check_arguments(cam, ss);
  vis.triangle.resize(std::size_t(cam.width) * std::size_t(cam.height) * std::size_t(ss) * std::size_t(ss));
  rasterize_tiles(scene, cam, ss, [&](const SampleTile& tile) {
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x)
        for (int j = 0; j < ss; ++j)
          for (int i = 0; i < ss; ++i)
            vis.triangle[((std::size_t(y) * std::size_t(vis.width) + std::size_t(x)) * std::size_t(ss) +
                          std::size_t(j)) *
                             std::size_t(ss) +
                         std::size_t(i)] = tile.at(x, y, i, j);
  });
  return vis;
}

}  // namespace jt::render
