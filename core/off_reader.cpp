// Object File Format: [ST][C][N]OFF header, counts, vertex lines, face lines "n i0 ... [colour]".
// Vertex lines may carry a colour (COFF, or extra values in plain OFF); integer-style colours
// (any channel above 1) are scaled from 0..255.
#include "core/mesh_readers.h"
#include "core/text_scan.h"

namespace jt {

Mesh read_off(std::string_view bytes, const std::string& name, CleanReport& report) {
  detail::TextCursor in(bytes, name);
  in.skip_space_and_comments();
  std::string_view key = in.token();
  bool has_t = false, has_c = false, has_n = false;
  if (key.size() >= 2 && key.substr(0, 2) == "ST") has_t = true, key.remove_prefix(2);
  if (!key.empty() && key[0] == 'C') has_c = true, key.remove_prefix(1);
  if (!key.empty() && key[0] == 'N') has_n = true, key.remove_prefix(1);
  if (key != "OFF") in.fail("not an OFF file (expected 'OFF', 'COFF', 'NOFF' or 'STOFF' header)");
  std::int64_t nv = 0, nf = 0, ne = 0;
  in.skip_space_and_comments();
  if (!in.read_int(nv) || nv < 0) in.expected("the vertex count");
  in.skip_space_and_comments();
  if (!in.read_int(nf) || nf < 0) in.expected("the face count");
  in.skip_space_and_comments();
  if (!in.read_int(ne)) in.expected("the edge count");
  const std::size_t left = static_cast<std::size_t>(in.end() - in.pos());
  // A vertex needs at least "0 0 0\n" and a face "3 0 1 2\n": counts the bytes cannot back are lies.
  if (static_cast<std::uint64_t>(nv) > left / 6 || static_cast<std::uint64_t>(nf) > left / 8)
    in.fail("header counts " + std::to_string(nv) + " vertices / " + std::to_string(nf) + " faces but only " +
            std::to_string(left) + " bytes follow");
  if (nv > static_cast<std::int64_t>(UINT32_MAX - 1)) in.fail("too many vertices");

  Mesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(nv));
  std::size_t colored = 0;
  float max_channel = 0.0f;
  for (std::int64_t i = 0; i < nv; ++i) {
    in.skip_space_and_comments();
    double p[3];
    for (double& c : p)
      if (!in.read_double(c)) in.expected("3 vertex coordinates");
    mesh.positions.emplace_back(p[0], p[1], p[2]);
    double extra[12];
    int n = 0;
    while (n < 12 && in.read_double(extra[n])) ++n;
    int k = 0;
    if (has_n) {
      if (n < 3) in.expected("a vertex normal (NOFF)");
      k += 3;  // per-vertex OFF normals are not kept: the metrics recompute them
    }
    const int rest = n - k - (has_t ? 2 : 0);
    if (has_c && rest < 3) in.expected("a vertex colour (COFF)");
    if (rest >= 3) {
      if (mesh.colors.size() < mesh.positions.size())
        mesh.colors.resize(mesh.positions.size(), Vec3f::Zero());
      mesh.colors.back() = Vec3f(float(extra[k]), float(extra[k + 1]), float(extra[k + 2]));
      max_channel = std::max({max_channel, mesh.colors.back().maxCoeff()});
      ++colored;
    }
    if (!in.at_eol()) in.expected("end of vertex line");
  }
  if (colored != mesh.positions.size()) mesh.colors.clear();
  if (max_channel > 1.0f)
    for (Vec3f& c : mesh.colors) c /= 255.0f;

  for (std::int64_t f = 0; f < nf; ++f) {
    in.skip_space_and_comments();
    std::int64_t n;
    if (!in.read_int(n)) in.expected("a face corner count");
    if (n < 3) in.fail("face with " + std::to_string(n) + " corners (at least 3 needed)");
    if (static_cast<std::uint64_t>(n) > static_cast<std::uint64_t>(in.end() - in.pos()) / 2)
      in.fail("face corner count " + std::to_string(n) + " exceeds the rest of the file");
    std::int64_t first = 0, prev = 0;
    for (std::int64_t k = 0; k < n; ++k) {
      std::int64_t idx;
      if (!in.read_int(idx)) in.expected("a vertex index");
      if (idx < 0 || idx >= nv)
        in.fail("vertex index " + std::to_string(idx) + " out of range (" + std::to_string(nv) +
                " vertices)");
      if (k == 0) first = idx;
      if (k >= 2) mesh.faces.push_back({std::uint32_t(first), std::uint32_t(prev), std::uint32_t(idx)});
      prev = idx;
    }
    if (n > 3) ++report.triangulated_polygons;
    double ignored;
    while (in.read_double(ignored)) {
    }  // optional face colour
    if (!in.at_eol()) in.expected("end of face line");
  }
  in.skip_space_and_comments();
  if (!in.at_end()) in.expected("end of file after " + std::to_string(nf) + " faces");
  return mesh;
}

}  // namespace jt
