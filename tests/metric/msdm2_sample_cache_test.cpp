// Msdm2SampleCache must not change any value: the ref -> test direction with the cached reference
// side is bit-identical to the one that walks the neighbourhoods again.
#include "metric/msdm2/msdm2_sample_cache.h"

#include <gtest/gtest.h>

#include <random>

#include "core/primitives.h"
#include "metric/msdm2/msdm2.h"
#include "support/test_support.h"

namespace {

using jt::test::with_uniform_noise;

TEST(Msdm2SampleCache, CachedDirectionIsBitIdentical) {
  const jt::Mesh ref = with_uniform_noise(jt::make_torus(1.0, 0.35, 96, 48), 0.002, 3);
  const jt::metric::Msdm2Reference cached(ref);
  jt::metric::Msdm2Options no_cache;
  no_cache.sample_cache_bytes = 0;
  const jt::metric::Msdm2Reference walked(ref, no_cache);
  ASSERT_NE(cached.samples(), nullptr);
  EXPECT_GT(cached.samples()->num_samples(), ref.num_vertices());
  EXPECT_EQ(walked.samples(), nullptr);
  for (unsigned seed : {1u, 2u}) {
    const jt::Mesh test = with_uniform_noise(ref, 0.004, seed);
    const auto a = jt::metric::msdm2(cached, test, true);
    const auto b = jt::metric::msdm2(walked, test, true);
    EXPECT_GT(a.ref_to_test, 0.0);
    // The scores' parallel sum splits the same way every run, so they are the same bits too.
    EXPECT_EQ(a.ref_to_test, b.ref_to_test);
    EXPECT_EQ(a.test_to_ref, b.test_to_ref);
    ASSERT_EQ(a.ref_map.size(), b.ref_map.size());
    for (std::size_t v = 0; v < a.ref_map.size(); ++v) ASSERT_EQ(a.ref_map[v], b.ref_map[v]) << v;
  }
}

}  // namespace
