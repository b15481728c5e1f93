// Spatial-coherence culling (VirSettings::coherence_culling; the
// dissertation's Fig. 5.13): of the candidates that land in one cull cell,
// only the nearest is kept. It must cull something on the demo's scene, and
// the maps must stay watertight against MVR's with it; a culling that became
// a no-op (or culled too much) fails here.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "gpu/testing/gpu_test_fixture.h"
#include "frame/frame_loop.h"
#include "vir_coverage.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

const std::string kScene = std::string(PENUMBRA_CONTENT_DIR) + "/scene_10k.gltf";

class VirCullingTest : public GpuTest {
 protected:
  // The first frame's maps (8 views at 256^2) and, for VIR, its point counts.
  struct Frame {
    std::vector<float> maps;
    points::PointStats stats;
  };
  Frame render(ShadowTechnique technique, bool culling) {
    FrameLoopOptions options;
    options.width = 160;
    options.height = 90;
    options.scene_path = kScene;
    ShadowSettings s;
    s.technique = technique;
    s.views = 8;
    s.resolution = 256;
    s.vir.coherence_culling = culling;
    options.shadow_settings = s;
    options.captures.push_back("shadow_maps");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    if (!loop.ok()) return {};
    const Status status = loop.value()->render_offscreen();
    EXPECT_TRUE(status.ok()) << status.error().message;
    return {test_support::captured_floats(*loop.value(), "shadow_maps"), loop.value()->point_stats()};
  }
};

uint64_t culled(const points::PointStats& s) {
  uint64_t culled = 0;
  for (const points::PointSetStats* set : s.sets()) culled += set->culled.at(0);
  return culled;
}

TEST_F(VirCullingTest, CullsCandidatesAndKeepsTheMapsWatertight) {
  const Frame mvr = render(ShadowTechnique::Mvr, true);
  const Frame on = render(ShadowTechnique::Vir, true);
  const Frame off = render(ShadowTechnique::Vir, false);
  ASSERT_FALSE(mvr.maps.empty());
  ASSERT_EQ(on.maps.size(), mvr.maps.size());
  ASSERT_EQ(off.maps.size(), mvr.maps.size());
  const uint64_t points_on = on.stats.splatted_points(), points_off = off.stats.splatted_points();
  std::printf("culling on: %llu points, %llu culled; off: %llu points, %llu culled\n",
              static_cast<unsigned long long>(points_on), static_cast<unsigned long long>(culled(on.stats)),
              static_cast<unsigned long long>(points_off), static_cast<unsigned long long>(culled(off.stats)));
  EXPECT_EQ(culled(off.stats), 0u);
  // Measured: 41,875 of 107,451 culled (39 %), and every culled one is a point fewer.
  EXPECT_GT(culled(on.stats), points_off / 4) << "culling must take a real share of the candidates";
  EXPECT_EQ(points_on + culled(on.stats), points_off);
  for (const Frame* f : {&on, &off}) {
    const vir_testing::Coverage c = vir_testing::compare_coverage(mvr.maps, f->maps, 1e-3f);
    std::printf("%s: %llu holes of %llu texels MVR covers\n", f == &on ? "on" : "off",
                static_cast<unsigned long long>(c.holes), static_cast<unsigned long long>(c.covered));
    EXPECT_GT(c.covered, 10000u);
    EXPECT_EQ(c.holes, 0u);
  }
}

}  // namespace
}  // namespace penumbra::render
