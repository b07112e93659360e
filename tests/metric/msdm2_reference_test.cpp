// Every pair of ../shared/reference/msdm2_fmpd_reference.csv against the values of the reference
// implementation (MEPP2's MSDM2 filter): each direction and the symmetric score within 1%.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "codecs/draco_codec.h"
#include "core/mesh_io.h"
#include "metric/msdm2/msdm2.h"
#include "support/test_support.h"

namespace {

struct Row {
  std::string reference, distorted;
  std::string dist_to_ref, ref_to_dist, symmetric;  // "NA" where the reference implementation crashed
};

std::vector<Row> read_rows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (cells.size() < 8) continue;
    rows.push_back({cells[0], cells[1], cells[5], cells[6], cells[7]});
  }
  return rows;
}

TEST(Msdm2Reference, EveryCsvPairWithinOnePercent) {
  JT_REQUIRE_SHARED();
  const auto shared = jt::test::shared_dir();
  const auto rows = read_rows(shared / "reference" / "msdm2_fmpd_reference.csv");
  ASSERT_GE(rows.size(), 30u);
  double worst = 0.0;
  std::string worst_what;
  std::size_t compared = 0;
  for (const Row& row : rows) {
    SCOPED_TRACE(row.distorted);
    const jt::Mesh ref = jt::load_mesh((shared / "meshes" / row.reference).string()).mesh;
    const jt::Mesh dist = jt::load_mesh((shared / "reference" / row.distorted).string()).mesh;
    // Through a prepared reference, as the tuner scores candidates: its ref -> test direction uses the
    // cached reference-side neighbourhoods (Msdm2SampleCache); the one-shot path walks them.
    const auto r = jt::metric::msdm2(jt::metric::Msdm2Reference(ref), dist);
    const std::pair<const std::string*, double> checks[] = {
        {&row.dist_to_ref, r.test_to_ref}, {&row.ref_to_dist, r.ref_to_test}, {&row.symmetric, r.symmetric}};
    const char* names[] = {"dist_to_ref", "ref_to_dist", "symmetric"};
    for (int i = 0; i < 3; ++i) {
      const double ours = checks[i].second;
      EXPECT_TRUE(std::isfinite(ours)) << names[i];
      EXPECT_GE(ours, 0.0);
      EXPECT_LE(ours, 1.0);
      if (*checks[i].first == "NA") continue;
      const double expected = std::stod(*checks[i].first);
      const double rel = std::abs(ours - expected) / expected;
      EXPECT_LT(rel, 0.01) << names[i] << ": ours " << ours << ", reference " << expected;
      // Stricter: the reference's six printed significant digits, to one unit in the last (the
      // printed symmetric score is the mean of unrounded values, so it may round the other way).
      const double unit = std::pow(10.0, std::floor(std::log10(expected)) - 5);
      EXPECT_LE(std::abs(ours - expected), unit)
          << names[i] << ": ours " << ours << ", reference " << expected;
      ++compared;
      if (rel > worst) {
        worst = rel;
        worst_what =
            row.distorted + " " + names[i] + ": ours " + std::to_string(ours) + " vs " + *checks[i].first;
      }
    }
  }
  EXPECT_GT(compared, 60u);
  std::cout << "[ msdm2 ] " << compared << " values compared; worst relative difference " << worst << " ("
            << worst_what << ")\n";
}

// A pair the CSV does not have, where Draco's 8-bit quantization welds human_woman into vertices at
// which a closed umbrella and open fans meet (53 non-manifold vertices). The reference's walks see
// only the umbrella their halfedge cycle covers; with every neighbour seen instead, MSDM2 was off by
// 9e-4. The expected values were measured with the reference implementation (MEPP2's filter, built
// from its sources) on this mesh written out as OBJ, printed to 17 digits. Three of its faces can
// be added only with fresh copies of all three corners (MEPP2's current loader); dropping them, as an
// older version of that loader did, gives 0.545275 and 0.476544 instead.
TEST(Msdm2Reference, PinchedVerticesOfDracoQp8AgreeWithTheReference) {
  JT_REQUIRE_SHARED();
  const jt::Mesh ref = jt::load_mesh((jt::test::shared_dir() / "meshes" / "human_woman.obj").string()).mesh;
  jt::codecs::EncodeOptions options;
  options.qp = 8;
  const jt::Mesh test = jt::codecs::encode(ref, options).decoded;
  const auto r = jt::metric::msdm2(jt::metric::Msdm2Reference(ref), test);
  EXPECT_NEAR(r.test_to_ref, 0.54575846609752543, 1e-8);
  EXPECT_NEAR(r.ref_to_test, 0.47664004964747647, 1e-8);
}

// lionstatue's split gives some vertices coincident copies (border vertices of other fans). A vertex
// can then be matched to a copy whose curvature differs, so the reference scores the mesh 0.0154
// against itself, and so do we against a copy moved by 1e-12. An exact copy scores 0.
TEST(Msdm2Reference, AnExactCopyScoresZeroDespiteCoincidentVertices) {
  JT_REQUIRE_SHARED();
  const jt::Mesh lion = jt::load_mesh((jt::test::shared_dir() / "meshes" / "lionstatue.obj").string()).mesh;
  jt::Mesh nudged = lion;
  nudged.positions[0].z() += 1e-12;
  const jt::metric::Msdm2Reference ref(lion);
  EXPECT_NEAR(jt::metric::msdm2(ref, nudged).symmetric, 0.0153874, 1e-6);
  const auto r = jt::metric::msdm2(ref, lion, true);
  EXPECT_EQ(r.symmetric, 0.0);
  EXPECT_EQ(r.test_to_ref, 0.0);
  EXPECT_EQ(r.ref_to_test, 0.0);
  ASSERT_EQ(r.test_map.size(), lion.num_vertices());
  for (double v : r.test_map) EXPECT_EQ(v, 0.0);
}

}  // namespace
