// Draco decoding of untrusted streams: valid ones decode, a stream that would run for seconds is cut
// off, and no decoding work (child process or thread) outlives the call.
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/draco_convert.h"
#include "core/draco_mesh_wire.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"
#include "core/primitives.h"
#include "support/test_support.h"

namespace {

int threads_of_this_process() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Threads:", 0) == 0) return std::stoi(line.substr(8));
  return -1;
}

// True when this process has no child left, not even an unreaped (zombie) one.
bool no_child_processes() { return waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD; }

TEST(DracoDecode, ValidStreamDecodesAndLeavesNoChild) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 2);
  const std::vector<std::uint8_t> drc = jt::drc_bytes(sphere);
  const std::unique_ptr<draco::Mesh> dm =
      jt::decode_draco_mesh(std::string_view(reinterpret_cast<const char*>(drc.data()), drc.size()), "s.drc");
  ASSERT_TRUE(dm);
  EXPECT_EQ(dm->num_faces(), sphere.faces.size());
  EXPECT_TRUE(no_child_processes());
}

TEST(DracoDecode, RejectedStreamGivesDracosReason) {
  const std::vector<std::uint8_t> drc = jt::drc_bytes(jt::make_icosphere(1.0, 1));
  std::string cut(drc.begin(), drc.begin() + static_cast<std::ptrdiff_t>(drc.size() / 2));
  try {
    jt::decode_draco_mesh(cut, "cut.drc");
    FAIL() << "a stream cut in half decoded";
  } catch (const jt::MeshIoError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("cut.drc: Draco decode failed: ", 0), 0u) << what;
  }
  EXPECT_TRUE(no_child_processes());
}

// The fuzz-found stream makes Draco allocate 256 MB and loop ~2^31 times (about 5 s in Release).
// Before, the decoding thread was abandoned at the limit and kept its memory and CPU; one process
// reading several such files (batch, fuzzing) piled them up until it ran out of memory.
TEST(DracoDecode, StreamThatWouldRunForSecondsIsCutOffAndLeavesNoWorkBehind) {
  const std::string bytes = jt::read_file_bytes(std::string(JODTUNE_SOURCE_DIR) +
                                                "/tests/fuzz/regressions/drc-slow-texcoord-orientations.drc");
  ASSERT_FALSE(bytes.empty());
  const int threads_before = threads_of_this_process();
  try {
    jt::decode_draco_mesh(bytes, "slow.drc");
    FAIL() << "the slow stream decoded";
  } catch (const jt::MeshIoError& e) {
    EXPECT_NE(std::string(e.what()).find("did not finish within"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(no_child_processes());
  EXPECT_EQ(threads_of_this_process(), threads_before);
}

// The child hands its mesh over as wire bytes: every attribute, its stream id and its point mapping
// must come back as they were.
TEST(DracoMeshWire, RoundTripKeepsEveryAttributeAndMapping) {
  jt::Mesh m = jt::make_icosphere(1.0, 1);
  for (const jt::Vec3& p : m.positions) m.normals.push_back(p.cast<float>());
  m.normal_faces = m.faces;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {  // per-corner texcoords: a seam at every corner
    for (int k = 0; k < 3; ++k) m.texcoords.push_back(jt::Vec2f(float(f) / 100.0f, float(k)));
    m.texcoord_faces.push_back({std::uint32_t(3 * f), std::uint32_t(3 * f + 1), std::uint32_t(3 * f + 2)});
  }
  const std::unique_ptr<draco::Mesh> original = jt::to_draco_mesh(m);
  original->attribute(1)->set_unique_id(7);  // ids in a stream need not follow attribute order
  const std::string wire = jt::draco_mesh_to_wire(*original);
  const std::unique_ptr<draco::Mesh> back = jt::draco_mesh_from_wire(wire, "wire");
  ASSERT_EQ(back->num_points(), original->num_points());
  ASSERT_EQ(back->num_faces(), original->num_faces());
  ASSERT_EQ(back->num_attributes(), original->num_attributes());
  for (int a = 0; a < original->num_attributes(); ++a) {
    const draco::PointAttribute &x = *original->attribute(a), &y = *back->attribute(a);
    EXPECT_EQ(y.attribute_type(), x.attribute_type());
    EXPECT_EQ(y.unique_id(), x.unique_id());
    EXPECT_EQ(y.data_type(), x.data_type());
    EXPECT_EQ(y.num_components(), x.num_components());
    EXPECT_EQ(y.size(), x.size());
    for (std::uint32_t p = 0; p < original->num_points(); ++p) {
      const auto vx = x.mapped_index(draco::PointIndex(p)), vy = y.mapped_index(draco::PointIndex(p));
      ASSERT_EQ(vy, vx);
      ASSERT_EQ(std::memcmp(y.GetAddress(vy), x.GetAddress(vx), x.byte_stride()), 0);
    }
  }
  EXPECT_NE(back->GetAttributeByUniqueId(7), nullptr);
  const jt::Mesh a = jt::from_draco_mesh(*original), b = jt::from_draco_mesh(*back);
  EXPECT_EQ(b.positions, a.positions);
  EXPECT_EQ(b.faces, a.faces);
  EXPECT_EQ(b.texcoords, a.texcoords);
  EXPECT_EQ(b.texcoord_faces, a.texcoord_faces);
  EXPECT_EQ(b.normals, a.normals);

  for (const std::size_t cut : {std::size_t(0), std::size_t(5), wire.size() / 2, wire.size() - 1})
    EXPECT_THROW(jt::draco_mesh_from_wire(std::string_view(wire).substr(0, cut), "wire"), jt::MeshIoError)
        << cut;
  EXPECT_THROW(jt::draco_mesh_from_wire(wire + "x", "wire"), jt::MeshIoError);
}

}  // namespace
