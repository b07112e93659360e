// FMPD against the authors' MATLAB implementation on every pair of the shared reference CSV.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/mesh_io.h"
#include "metric/fmpd/fmpd.h"
#include "metric/geometry/gaussian_curvature.h"
#include "support/test_support.h"

namespace jt::metric {
namespace {

struct Row {
  std::string reference, distorted;
  double fmpd = 0.0;
};

std::vector<Row> read_reference_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) header.push_back(cell);
  }
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << path << ": no column " << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t ref_col = column("reference"), dist_col = column("distorted"), fmpd_col = column("fmpd");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (cells.size() <= std::max({ref_col, dist_col, fmpd_col}) || cells[fmpd_col] == "NA") continue;
    rows.push_back({cells[ref_col], cells[dist_col], std::stod(cells[fmpd_col])});
  }
  return rows;
}

// The README's claim: every pair agrees with the authors' output to the CSV's nine printed decimals,
// i.e. within half a unit of the last one (absolute; FMPD is in [0, 1]). Measured: at most 4.64e-10
// (lionstatue draco_qp9), so the differences are the CSV's rounding.
constexpr double kAgreement = 5e-10;

TEST(FmpdReferenceValues, EveryPairAgreesWithTheAuthorsImplementationAsTheReadmeStates) {
  JT_REQUIRE_SHARED();
  const auto dir = test::shared_dir() / "reference";
  const std::vector<Row> rows = read_reference_csv(dir / "msdm2_fmpd_reference.csv");
  ASSERT_FALSE(rows.empty());

  std::map<std::string, std::unique_ptr<FmpdReference>>
      references;  // one per reference mesh, as the tuner does
  double worst_abs = -1.0;
  std::string worst;
  for (const Row& row : rows) {
    auto& ref = references[row.reference];
    if (!ref)
      ref = std::make_unique<FmpdReference>(
          load_mesh((test::shared_dir() / "meshes" / row.reference).string()).mesh);
    const double got = fmpd(*ref, load_mesh((dir / row.distorted).string()).mesh).value;
    const double error = std::abs(got - row.fmpd);
    EXPECT_LE(error, kAgreement) << std::setprecision(12) << row.distorted << ": " << got << " vs "
                                 << row.fmpd;
    if (error > worst_abs) {
      worst_abs = error;
      worst = row.distorted;
    }
  }
  std::cout << "[ fmpd     ] " << rows.size() << " pairs; worst " << worst << ": |error| "
            << std::setprecision(3) << worst_abs << " (bar " << kAgreement << ")\n";
}

TEST(FmpdReferenceValues, LionstatueHasEdgesSharedTheSameWay) {
  // The directed-edge rule must find every vertex on an edge with one face, plus the endpoints of
  // the edges two faces traverse the same way, which lionstatue.obj has and a one-face-edge rule
  // misses (getting this wrong moves its FMPD by up to 0.7%).
  JT_REQUIRE_SHARED();
  const Mesh m = load_mesh((test::shared_dir() / "meshes" / "lionstatue.obj").string()).mesh;
  const std::vector<std::uint8_t> directed = directed_boundary_vertices(m, build_vertex_corners(m));

  std::vector<std::uint64_t> edges;  // undirected keys, sorted: runs of one are one-face edges
  for (const Tri& f : m.faces)
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t a = std::min(f[i], f[(i + 1) % 3]), b = std::max(f[i], f[(i + 1) % 3]);
      edges.push_back(a << 32 | b);
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::uint8_t> one_face(m.positions.size(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) one_face[edges[i] >> 32] = one_face[edges[i] & 0xffffffffu] = 1;
    i = j;
  }
  std::size_t only_directed = 0, only_one_face = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    only_directed += directed[v] && !one_face[v];
    only_one_face += one_face[v] && !directed[v];
  }
  EXPECT_EQ(only_one_face, 0u);
  EXPECT_GT(only_directed, 0u);
  EXPECT_LE(only_directed, 8u);  // endpoints of its 4 same-way edges
}

}  // namespace
}  // namespace jt::metric
