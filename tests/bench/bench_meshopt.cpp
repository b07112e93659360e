// Decode time of one primitive, Draco (KHR_draco_mesh_compression) against meshoptimizer
// (EXT_meshopt_compression), on a generated sphere of about 100K triangles carrying every kind of
// attribute (tests/support/test_primitives.h), at comparable bits (positions 14, normals 10,
// texture coordinates 12, colours 8); the streams' bytes are reported as counters.
#include <benchmark/benchmark.h>

#include "codecs/draco_primitive_codec.h"
#include "codecs/meshopt_primitive_codec.h"
#include "core/draco_convert.h"
#include "core/draco_primitive.h"
#include "support/test_primitives.h"

namespace {

const jt::PrimitiveGeometry& sphere() {
  static const jt::PrimitiveGeometry g = jt::test::seamed_sphere(224, 224);  // 99 904 triangles
  return g;
}

void BM_DracoDecodePrimitive(benchmark::State& state) {
  jt::codecs::PrimitiveBits bits;
  bits.position = 14;
  bits.normal = 10;
  bits.tangent = 10;
  bits.weights = 8;
  bits.speed = int(state.range(0));
  const jt::codecs::EncodedPrimitive e = jt::codecs::encode_primitive(sphere(), bits);
  std::vector<jt::VertexAttribute> templates;
  for (const auto& [semantic, id] : e.attribute_ids) {
    (void)id;
    jt::VertexAttribute t = *e.decoded.find(semantic);
    t.values.clear();
    templates.push_back(t);
  }
  const std::string_view bytes(reinterpret_cast<const char*>(e.stream.data()), e.stream.size());
  for (auto _ : state) {
    const auto dm = jt::decode_draco_mesh(bytes, "bench");
    benchmark::DoNotOptimize(jt::primitive_from_draco(*dm, e.attribute_ids, templates, "bench"));
  }
  state.counters["stream_bytes"] = double(e.stream.size());
  state.counters["triangles"] = double(sphere().num_triangles());
}
BENCHMARK(BM_DracoDecodePrimitive)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_MeshoptDecodePrimitive(benchmark::State& state) {
  jt::codecs::MeshoptBits bits;
  bits.position = 14;
  bits.normal = 10;
  bits.tangent = 10;
  const jt::codecs::MeshoptEncoded e = jt::codecs::encode_meshopt_primitive(sphere(), bits);
  std::vector<jt::VertexAttribute> shapes = e.decoded.attributes;
  for (jt::VertexAttribute& s : shapes) s.values.clear();
  for (auto _ : state) benchmark::DoNotOptimize(jt::codecs::decode_meshopt_primitive(e.views, shapes));
  state.counters["stream_bytes"] = double(e.stream_bytes());
  state.counters["triangles"] = double(sphere().num_triangles());
}
BENCHMARK(BM_MeshoptDecodePrimitive)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
