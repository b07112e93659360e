#include "codecs/draco_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "support/test_support.h"

namespace {

using jt::Mesh;
using jt::codecs::EncodeOptions;

// A sphere squashed and moved off the origin, so the bounding box is not a cube at 0.
Mesh test_mesh(int levels) {
  Mesh m = jt::make_icosphere(1.0, levels);
  for (auto& p : m.positions) p = jt::Vec3(3.0 * p.x() + 10.0, 1.5 * p.y() - 4.0, p.z() + 0.25);
  return m;
}

// Every vertex of `a` has one in `b` within `tol` on each axis (brute force: test meshes are small).
std::size_t vertices_without_partner(const Mesh& a, const Mesh& b, double tol) {
  std::size_t missing = 0;
  for (const auto& p : a.positions) {
    bool found = false;
    for (const auto& q : b.positions)
      if ((p - q).cwiseAbs().maxCoeff() <= tol) {
        found = true;
        break;
      }
    missing += found ? 0 : 1;
  }
  return missing;
}

TEST(DracoCodec, DecodedPositionsLieWithinHalfAQuantizationStep) {
  const Mesh mesh = test_mesh(3);  // 642 vertices
  const double side = mesh.bbox().largest_side();
  for (const int qp : {4, 6, 8, 11, 14, 18}) {
    SCOPED_TRACE("qp " + std::to_string(qp));
    EncodeOptions o;
    o.qp = qp;
    const auto e = jt::codecs::encode(mesh, o);
    const double half_step = 0.5 * side / (std::pow(2.0, qp) - 1.0);
    const double tol = half_step + 1e-6 * side;  // float32 storage of the decoded values
    EXPECT_EQ(vertices_without_partner(mesh, e.decoded, tol), 0u);
    EXPECT_EQ(vertices_without_partner(e.decoded, mesh, tol), 0u);
    // Below half a step the check would fail for coarse qp: it is not vacuous.
    if (qp <= 6) {
      EXPECT_GT(vertices_without_partner(mesh, e.decoded, 0.25 * half_step), 0u);
    }
    EXPECT_LE(e.decoded.num_vertices(), mesh.num_vertices());
    EXPECT_EQ(e.decoded.num_faces() + e.collapsed_faces, mesh.num_faces());
    if (qp >= 11) {
      EXPECT_EQ(e.collapsed_faces, 0u);
      EXPECT_EQ(e.decoded.num_vertices(), mesh.num_vertices());
      EXPECT_EQ(e.decoded.num_faces(), mesh.num_faces());
    }
    EXPECT_EQ(e.qp, qp);
    EXPECT_EQ(e.drc_bytes, e.drc.size());
    EXPECT_GT(e.glb_bytes, e.drc_bytes);  // the GLB carries the same bitstream plus its JSON
    EXPECT_GE(e.encode_seconds, 0.0);
    EXPECT_GE(e.decode_seconds, 0.0);
  }
}

TEST(DracoCodec, BytesGrowWithQp) {
  const Mesh mesh = test_mesh(5);  // 10242 vertices
  std::vector<jt::codecs::Encoded> sweep;
  for (int qp = 6; qp <= 16; ++qp) {
    EncodeOptions o;
    o.qp = qp;
    sweep.push_back(jt::codecs::encode(mesh, o));
  }
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    EXPECT_EQ(sweep[i].qp, int(6 + i));
    if (i == 0) continue;
    EXPECT_GT(sweep[i].drc_bytes, sweep[i - 1].drc_bytes) << "qp " << sweep[i].qp;
    EXPECT_GT(sweep[i].glb_bytes, sweep[i - 1].glb_bytes) << "qp " << sweep[i].qp;
  }
  const std::size_t raw = jt::codecs::uncompressed_glb_size(mesh);
  // float32 positions and uint32 indices alone: 12 bytes per vertex, 12 per face.
  EXPECT_GE(raw, 12 * mesh.num_vertices() + 12 * mesh.num_faces());
  EXPECT_LT(sweep.back().glb_bytes, raw);
}

TEST(DracoCodec, SpeedTradesBytes) {
  const Mesh mesh = test_mesh(5);
  EncodeOptions slow, fast;
  slow.speed = 0;
  fast.speed = 10;
  EXPECT_LT(jt::codecs::encode(mesh, slow).drc_bytes, jt::codecs::encode(mesh, fast).drc_bytes);
}

TEST(DracoCodec, NormalsAndTexcoordsSurviveAtTheirOwnBits) {
  Mesh mesh = jt::make_icosphere(1.0, 3);
  for (const auto& p : mesh.positions) {
    mesh.normals.push_back(p.cast<float>());
    mesh.texcoords.emplace_back(float(0.5 + 0.5 * p.x()), float(0.5 + 0.5 * p.y()));
  }
  mesh.normal_faces = mesh.faces;
  mesh.texcoord_faces = mesh.faces;
  EncodeOptions o;
  o.qt = 10;
  const auto e = jt::codecs::encode(mesh, o);
  ASSERT_TRUE(e.decoded.has_normals());
  ASSERT_TRUE(e.decoded.has_texcoords());
  EXPECT_EQ(e.decoded.num_faces(), mesh.num_faces());
  // Each decoded corner's uv matches its decoded position's uv formula within the uv step.
  const double uv_tol = 1.0 / (std::pow(2.0, o.qt) - 1.0) + 2.0 / (std::pow(2.0, o.qp) - 1.0);
  for (std::size_t f = 0; f < e.decoded.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const jt::Vec3& p = e.decoded.positions[e.decoded.faces[f][k]];
      const jt::Vec2f& uv = e.decoded.texcoords[e.decoded.texcoord_faces[f][k]];
      ASSERT_NEAR(uv.x(), 0.5 + 0.5 * p.x(), uv_tol);
      ASSERT_NEAR(uv.y(), 0.5 + 0.5 * p.y(), uv_tol);
      const jt::Vec3f& n = e.decoded.normals[e.decoded.normal_faces[f][k]];
      ASSERT_GT(n.cast<double>().normalized().dot(p.normalized()), 0.99);
    }
}

TEST(DracoCodec, RejectsBadOptionsAndEmptyMeshes) {
  const Mesh mesh = test_mesh(1);
  for (const auto& bad :
       {EncodeOptions{0}, EncodeOptions{31}, EncodeOptions{11, 0}, EncodeOptions{11, 10, 31},
        EncodeOptions{11, 10, 12, 8, 11}, EncodeOptions{11, 10, 12, 8, -1}})
    EXPECT_THROW(jt::codecs::encode(mesh, bad), std::invalid_argument);
  EXPECT_THROW(jt::codecs::encode(Mesh(), EncodeOptions()), std::runtime_error);
  jt::test::TempDir dir;
  EXPECT_THROW(jt::codecs::write_encoded(mesh, {}, dir.file("x.obj").string()), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.obj")));
}

TEST(DracoCodec, WrittenDrcAndGlbReadBackAsTheDecodedMesh) {
  Mesh mesh = test_mesh(4);
  for (const auto& p : mesh.positions) mesh.texcoords.emplace_back(float(0.1 * p.x()), float(0.2 * p.y()));
  mesh.texcoord_faces = mesh.faces;
  jt::test::TempDir dir;
  for (const int qp : {6, 11, 16}) {
    SCOPED_TRACE("qp " + std::to_string(qp));
    EncodeOptions o;
    o.qp = qp;
    const auto e = jt::codecs::encode(mesh, o);
    const auto glb = dir.file("m" + std::to_string(qp) + ".glb"),
               drc = dir.file("m" + std::to_string(qp) + ".drc");
    jt::codecs::write_encoded(mesh, o, glb.string());
    jt::codecs::write_encoded(mesh, o, drc.string());
    EXPECT_EQ(std::filesystem::file_size(glb), e.glb_bytes);
    EXPECT_EQ(std::filesystem::file_size(drc), e.drc_bytes);
    for (const auto& path : {glb, drc}) {
      const auto loaded = jt::load_mesh(path.string());
      EXPECT_EQ(loaded.mesh.num_vertices(), e.decoded.num_vertices());
      EXPECT_EQ(loaded.mesh.num_faces(), e.decoded.num_faces());
      // The same Draco settings give the same decoded geometry in both containers.
      const jt::BBox a = loaded.mesh.bbox(), b = e.decoded.bbox();
      EXPECT_LE((a.min - b.min).cwiseAbs().maxCoeff(), 1e-6);
      EXPECT_LE((a.max - b.max).cwiseAbs().maxCoeff(), 1e-6);
      // Texture coordinates come back the same way up from both containers.
      ASSERT_TRUE(loaded.mesh.has_texcoords());
      for (std::size_t f = 0; f < loaded.mesh.num_faces(); f += 97)
        for (int k = 0; k < 3; ++k) {
          const jt::Vec3& p = loaded.mesh.positions[loaded.mesh.faces[f][k]];
          const jt::Vec2f& uv = loaded.mesh.texcoords[loaded.mesh.texcoord_faces[f][k]];
          // Positions are off by up to half a step (coarse at qp 6), texture coordinates by theirs.
          const double tol = 0.2 * 0.5 * mesh.bbox().largest_side() / ((1 << qp) - 1) + 2e-3;
          EXPECT_NEAR(uv.x(), 0.1 * p.x(), tol);
          EXPECT_NEAR(uv.y(), 0.2 * p.y(), tol);
        }
    }
  }
}

}  // namespace
