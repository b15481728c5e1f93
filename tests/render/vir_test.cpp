// VIR (engine/render/vir_points.h) on lavapipe, under validation: its maps
// against MVR's of the same frame (watertight, depth within tolerance), every
// splat method and both point generators bit-identical, overflow reported and
// recovered, degenerate and NaN triangles ignored, cached points skipped in the
// plan, and the same bits across runs (the thread-count half is the ctest pair
// vir_determinism_lp1/lp2).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

#include "gpu/testing/gpu_test_fixture.h"
#include "points/splat/buffer_splat.h"
#include "points/splat/splat_pipelines.h"
#include "splat_native/native_splat.h"
#include "render/asset_scene.h"
#include "frame/frame_loop.h"
#include "scene/asset.h"
#include "vir_coverage.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 90;
const std::string kScene = std::string(PENUMBRA_CONTENT_DIR) + "/scene_10k.gltf";

ShadowSettings vir_settings(uint32_t views = 8, uint32_t resolution = 256) {
  ShadowSettings s;
  s.technique = ShadowTechnique::Vir;
  s.views = views;
  s.resolution = resolution;
  return s;
}

// The native C++ splat (tools/splat_native) of the frame's own points into the
// frame's own views, with the GPU splat's one-texel rule at `density` (0: none):
// a reference for the GPU splats that shares none of their code.
std::vector<float> native_maps(FrameLoop& loop, uint32_t resolution, float density) {
  (void)loop.point_stats();  // waits for the frame and reads its counters: how many points there are
  points::VirPoints& vir = loop.area_shadows().vir();
  const glm::dvec3 camera(loop.packet().world.camera_position);
  std::vector<glm::vec4> splatted;
  for (const points::VirPoints::SetPoints& set : vir.read_points(0)) {
    const glm::vec3 offset(set.origin - camera);
    for (const glm::uvec4& p : set.points)
      splatted.emplace_back(glm::uintBitsToFloat(glm::uvec3(p)) + offset, 1.0f);
  }
  const std::vector<shader::ShadowView>& views = loop.packet().area.views;
  std::vector<tools::FactoredView> factored;
  for (const shader::ShadowView& v : views) factored.push_back({v.frame_eye, v.tangent_map, v.frame_right.w});
  tools::FactoredSplatInput input{splatted, glm::vec3(views.at(0).frame_right), glm::vec3(views[0].frame_up),
                                  glm::vec3(views[0].axis), factored, resolution, density};
  std::vector<uint32_t> depth(views.size() * size_t{resolution} * resolution);
  tools::clear_depths(depth);
  tools::native_splat(input, depth, 2);
  std::vector<float> maps(depth.size());
  for (size_t i = 0; i < depth.size(); ++i) maps[i] = std::bit_cast<float>(depth[i]);
  return maps;
}

// Texels covered by one map and not the other, and the largest depth
// difference where both are.
struct MapDifference {
  size_t coverage = 0;
  float depth = 0.0f;
};

MapDifference difference(const std::vector<float>& a, const std::vector<float>& b) {
  MapDifference d;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (std::isinf(a[i]) != std::isinf(b[i])) ++d.coverage;
    else if (!std::isinf(a[i])) d.depth = std::max(d.depth, std::abs(a[i] - b[i]));
  }
  return d;
}

class VirTest : public GpuTest {
 protected:
  std::unique_ptr<FrameLoop> make_loop(const ShadowSettings& settings, std::shared_ptr<const scene::Asset> asset = {}) {
    FrameLoopOptions options;
    options.width = kWidth;
    options.height = kHeight;
    if (asset)
      options.scene_asset = std::move(asset);
    else
      options.scene_path = kScene;
    options.shadow_settings = settings;
    options.captures.push_back("visibility");
    options.captures.push_back("shadow_maps");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }
  // The maps of one frame (the first: the pose of frame 0 in every loop).
  static std::vector<float> maps_of(FrameLoop& loop) {
    const Status status = loop.render_offscreen();
    EXPECT_TRUE(status.ok()) << status.error().message;
    return test_support::captured_floats(loop, "shadow_maps");
  }
};

using vir_testing::compare_coverage;
using vir_testing::Coverage;

// Watertight: every texel MVR's rasterizer covers, VIR's points cover too
// (measured: 0 holes of 171,405 covered texels, 8 views at 256^2). Depth: where
// both cover a texel they agree within 1e-3 (NDC) but at silhouettes, where a
// texel counts as covered when any point lands in it (the dissertation's
// Fig. 6.2: point coverage is fatter than rasterization's), so the near surface
// takes texels whose centres MVR sees on the far one: measured 1.07 % of
// texels, bound 2 %.
TEST_F(VirTest, MapsAreWatertightAndCloseToMvrsDepth) {
  ShadowSettings mvr_settings = vir_settings();
  mvr_settings.technique = ShadowTechnique::Mvr;
  auto mvr = make_loop(mvr_settings);
  auto vir = make_loop(vir_settings());
  ASSERT_TRUE(mvr && vir);
  const std::vector<float> a = maps_of(*mvr), b = maps_of(*vir);
  ASSERT_EQ(a.size(), size_t{8} * 256 * 256);
  ASSERT_EQ(a.size(), b.size());
  const Coverage c = compare_coverage(a, b, 1e-3f);
  std::printf("covered %llu texels, holes %llu, %llu of %llu further apart than 1e-3 (max %.2g)\n",
              static_cast<unsigned long long>(c.covered), static_cast<unsigned long long>(c.holes),
              static_cast<unsigned long long>(c.far_off), static_cast<unsigned long long>(c.both), c.max_difference);
  EXPECT_GT(c.covered, 10000u);
  EXPECT_EQ(c.holes, 0u);
  EXPECT_LE(static_cast<double>(c.far_off), 0.02 * static_cast<double>(c.both));
  std::printf("%s\n", describe(vir->point_stats()).c_str());

  // The broken variant: a level four times too coarse for the maps leaves holes,
  // and the check sees them.
  ShadowSettings coarse = vir_settings();
  coarse.vir.lod = 2;
  auto broken = make_loop(coarse);
  ASSERT_TRUE(broken);
  const Coverage bad = compare_coverage(a, maps_of(*broken), 1e-3f);
  std::printf("level 2 into 256^2 maps: %llu holes\n", static_cast<unsigned long long>(bad.holes));
  EXPECT_GT(bad.holes, c.covered / 10);
}

// Serial, partially parallel (with and without the accumulation buffer), fully
// parallel, the geometry-shader splat, both point generators, and the compute
// splats with and without the read before the atomic min: the same maps, bit
// for bit (the raster generator against the compute one's own grids).
TEST_F(VirTest, EverySplatMethodAndGeneratorGivesTheSameMaps) {
  auto reference_loop = make_loop(vir_settings(40, 128));
  ASSERT_TRUE(reference_loop);
  const std::vector<float> reference = maps_of(*reference_loop);
  // The reference against the native C++ splat of the same points, so that a
  // bug every GPU method shares fails too. The two round differently (the
  // GPU's compiler may fuse multiply-adds), so a point within a rounding of a
  // texel edge or of the one-texel radius may land on one side in one of them.
  const MapDifference native = difference(reference, native_maps(*reference_loop, 128, vir_settings().vir.density));
  std::printf("against the native splat: coverage differs in %zu of %zu texels, depth by at most %.3g\n",
              native.coverage, reference.size(), native.depth);
  // Measured on lavapipe: 0 texels, depths equal to the bit.
  const size_t tolerance = reference.size() / 20000;
  EXPECT_LE(native.coverage, tolerance);
  EXPECT_LT(native.depth, 1e-6f);
  // The comparison sees a wrong rule: the native splat without the GPU's one-texel radius.
  const MapDifference unfiltered = difference(reference, native_maps(*reference_loop, 128, 0.0f));
  std::printf("without the one-texel radius: %zu texels differ\n", unfiltered.coverage);
  EXPECT_GT(unfiltered.coverage, 10 * tolerance);  // measured: 739
  struct Variant {
    const char* name;
    SplatMethod splat;
    uint32_t k;
    bool accumulate;
    PointGenerator generator;
    bool buffer = false;  // VirSettings::splat_buffer
    SplatRead read = SplatRead::Auto;
  };
  const Variant variants[] = {
      {"serial", SplatMethod::Serial, 1, false, PointGenerator::Compute},
      {"serial+acc", SplatMethod::Serial, 1, true, PointGenerator::Compute},
      {"partial:7", SplatMethod::Partial, 7, false, PointGenerator::Compute},
      {"partial:7+acc", SplatMethod::Partial, 7, true, PointGenerator::Compute},
      {"gs (32 + 8 views)", SplatMethod::GeometryShader, 0, false, PointGenerator::Compute},
      {"raster generator", SplatMethod::Parallel, 0, false, PointGenerator::Raster},
      {"parallel+buf", SplatMethod::Parallel, 0, false, PointGenerator::Compute, true},
      {"partial:7+buf", SplatMethod::Partial, 7, false, PointGenerator::Compute, true},
      {"parallel, read first", SplatMethod::Parallel, 0, false, PointGenerator::Compute, false, SplatRead::ReadFirst},
      {"parallel, atomic only", SplatMethod::Parallel, 0, false, PointGenerator::Compute, false, SplatRead::AtomicOnly},
      {"serial, read first", SplatMethod::Serial, 1, false, PointGenerator::Compute, false, SplatRead::ReadFirst},
      {"parallel+buf, read first", SplatMethod::Parallel, 0, false, PointGenerator::Compute, true, SplatRead::ReadFirst},
      {"parallel+buf, atomic only", SplatMethod::Parallel, 0, false, PointGenerator::Compute, true,
       SplatRead::AtomicOnly},
  };
  // The raster generator lays the triangles' own grids only (no light-plane
  // lattice): its reference is the compute generator's with the lattice off.
  ShadowSettings grids = vir_settings(40, 128);
  grids.vir.lattice = false;
  auto grid_loop = make_loop(grids);
  ASSERT_TRUE(grid_loop);
  const std::vector<float> grid_reference = maps_of(*grid_loop);
  for (const Variant& v : variants) {
    ShadowSettings s = vir_settings(40, 128);
    s.vir.splat = v.splat;
    s.vir.views_per_traversal = v.k;
    s.vir.accumulate = v.accumulate;
    s.vir.generator = v.generator;
    s.vir.splat_buffer = v.buffer;
    s.vir.splat_read = v.read;
    auto loop = make_loop(s);
    ASSERT_TRUE(loop) << v.name;
    const std::vector<float> maps = maps_of(*loop);
    const std::vector<float>& expected = v.generator == PointGenerator::Raster ? grid_reference : reference;
    ASSERT_EQ(maps.size(), expected.size()) << v.name;
    size_t differ = 0;
    for (size_t i = 0; i < maps.size(); ++i)
      differ += std::memcmp(&maps[i], &expected[i], sizeof(float)) != 0;
    std::printf("%s: %zu texels differ\n", v.name, differ);
    EXPECT_EQ(differ, 0u) << v.name;
  }
}

// The storage-buffer maps across several bindings (40 layers of 1024^2 are
// 160 MiB, over lavapipe's 128 MiB maxStorageBufferRange: two chunks) give the
// image array's maps bit for bit; the binding arithmetic follows the device's
// limit, and a view count past the bindings is refused (the splat falls back).
TEST_F(VirTest, StorageBufferMapsSpanSeveralBindings) {
  auto splat = points::BufferSplat::create(device(), 1);
  ASSERT_TRUE(splat.ok()) << splat.error().message;
  const uint64_t range = device().limits.maxStorageBufferRange;
  const uint32_t per_chunk = splat.value()->layers_per_chunk(1024);
  EXPECT_EQ(per_chunk, range / (1024u * 1024u * 4u));
  EXPECT_TRUE(splat.value()->fits(per_chunk * PENUMBRA_SPLAT_BUFFER_CHUNKS, 1024));
  EXPECT_FALSE(splat.value()->fits(per_chunk * PENUMBRA_SPLAT_BUFFER_CHUNKS + 1, 1024));
  const uint32_t views = 40;
  if (uint64_t{views} * 1024 * 1024 * 4 <= range) GTEST_SKIP() << "one binding holds 40 layers of 1024^2 here";
  // Room for every point in the first frame: an overflow drops points in whatever order they
  // were appended, which would differ between the two loops.
  ShadowSettings image_settings = vir_settings(views, 1024);
  image_settings.vir.point_capacity = 1u << 23;
  auto image_loop = make_loop(image_settings);
  ShadowSettings buffered = image_settings;
  buffered.vir.splat_buffer = true;
  auto buffer_loop = make_loop(buffered);
  ASSERT_TRUE(image_loop && buffer_loop);
  const std::vector<float> a = maps_of(*image_loop), b = maps_of(*buffer_loop);
  ASSERT_EQ(a.size(), b.size());
  size_t differ = 0, covered = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    differ += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
    covered += std::isfinite(a[i]) && a[i] < 1.0f;
  }
  std::printf("%zu texels covered, %zu differ\n", covered, differ);
  EXPECT_GT(covered, 100000u);
  EXPECT_EQ(differ, 0u);
}

// The storage-buffer maps go with the compute splats only: with the
// geometry-shader splat or the accumulation buffer the settings are refused.
TEST_F(VirTest, StorageBufferMapsRefuseTheSplatsTheyCannotServe) {
  auto loop = make_loop(vir_settings());
  ASSERT_TRUE(loop);
  ShadowSettings s = vir_settings();
  s.vir.splat_buffer = true;
  EXPECT_TRUE(loop->set_shadow_settings(s).ok());
  s.vir.splat = SplatMethod::GeometryShader;
  const Status gs = loop->set_shadow_settings(s);
  ASSERT_FALSE(gs.ok());
  EXPECT_NE(gs.error().message.find("splat_buffer"), std::string::npos) << gs.error().message;
  s.vir.splat = SplatMethod::Serial;
  s.vir.accumulate = true;
  EXPECT_FALSE(loop->set_shadow_settings(s).ok());
}

// A capacity too small: the overflow is counted, nothing is written out of
// bounds (the validation layer and ASan watch), and the next frame has room.
TEST_F(VirTest, OverflowIsReportedAndTheCapacityGrows) {
  ShadowSettings s = vir_settings();
  s.vir.point_capacity = 1000;
  s.vir.grow_capacity = false;
  auto fixed = make_loop(s);
  ASSERT_TRUE(fixed);
  maps_of(*fixed);
  const points::PointStats& full = fixed->point_stats();
  std::printf("capacity 1000: %s\n", describe(full).c_str());
  EXPECT_GT(full.static_set.overflow(), 0u);
  EXPECT_EQ(full.static_set.points(0), 1000u);

  s.vir.grow_capacity = true;
  s.vir.first_frame_room = false;  // from point_capacity, not from R
  auto growing = make_loop(s);
  ASSERT_TRUE(growing);
  maps_of(*growing);
  EXPECT_GT(growing->point_stats().static_set.overflow(), 0u) << "the first frame still overflows";
  maps_of(*growing);  // made again, with room
  const points::PointStats& grown = growing->point_stats();
  EXPECT_EQ(grown.static_set.overflow(), 0u) << describe(grown);
  EXPECT_GT(grown.static_set.capacity, 1000u);
  EXPECT_EQ(grown.static_set.generations, 2u);
}

// The first frame has room for its points (first_frame_points: R^2 views'
// worth), so it is complete and the same in every run: two loops' first
// frames give the same maps. At 8 views, 1024^2 and density 2, without the
// hybrid, the static set needs more than the default capacity of 1 M points;
// the broken variant, sized from point_capacity alone, overflows.
TEST_F(VirTest, TheFirstFrameHasRoomForItsPoints) {
  ShadowSettings s = vir_settings(8, 1024);
  s.vir.density = 2.0f;
  auto first = make_loop(s);
  auto again = make_loop(s);
  ASSERT_TRUE(first && again);
  const std::vector<float> maps = maps_of(*first);
  const points::PointStats& stats = first->point_stats();
  std::printf("first frame: %s\n", describe(stats).c_str());
  EXPECT_EQ(stats.overflow(), 0u);
  EXPECT_GT(stats.static_set.points(0), uint64_t{s.vir.point_capacity}) << "the case the default would not hold";
  EXPECT_TRUE(maps == maps_of(*again));

  s.vir.first_frame_room = false;
  auto small = make_loop(s);
  ASSERT_TRUE(small);
  maps_of(*small);
  EXPECT_GT(small->point_stats().static_set.overflow(), 0u) << "the check sees an overflowing first frame";
}

// A mesh of degenerate triangles (a point, a line, NaN and Inf vertices) makes
// no points; the counters say why.
TEST_F(VirTest, DegenerateAndNanTrianglesMakeNoPoints) {
  auto asset = std::make_shared<scene::Asset>();
  asset->source_name = "degenerate";
  scene::Mesh mesh;
  scene::Primitive primitive;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  primitive.positions = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0},        // a point
                         {0, 0, 0}, {1, 0, 0}, {2, 0, 0},        // a line
                         {nan, 0, 0}, {1, 0, 0}, {0, 0, 1},      // NaN
                         {inf, 0, 0}, {1, 0, 0}, {0, 0, 1}};     // Inf
  primitive.normals.assign(primitive.positions.size(), glm::vec3(0, 1, 0));
  for (uint32_t i = 0; i < primitive.positions.size(); ++i) primitive.indices.push_back(i);
  mesh.primitives.push_back(primitive);
  asset->meshes.push_back(mesh);
  scene::Node node;
  node.mesh = 0;
  asset->nodes.push_back(node);
  scene::Node light;
  light.name = "light";
  light.translation = {0.0f, 3.0f, 0.0f};
  light.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  light.area_light = 0;
  asset->nodes.push_back(light);
  scene::AreaLight area;
  area.name = "light";
  area.width = area.height = 1.0f;
  asset->area_lights.push_back(area);
  asset->scene_roots = {0, 1};
  auto loop = make_loop(vir_settings(), asset);
  ASSERT_TRUE(loop);
  maps_of(*loop);
  const points::PointStats& stats = loop->point_stats();
  std::printf("%s; degenerate %llu\n", describe(stats).c_str(),
              static_cast<unsigned long long>(stats.static_set.degenerate));
  EXPECT_EQ(stats.static_set.triangles, 4u);
  EXPECT_EQ(stats.static_set.degenerate, 4u);
  for (uint32_t level = 0; level < stats.static_set.levels; ++level) EXPECT_EQ(stats.static_set.appended[level], 0u);
}

// Static geometry under a still light: its points are made once and the plan
// lists the pass as skipped; moving the light makes them again.
TEST_F(VirTest, StaticPointsAreCachedUntilTheLightMoves) {
  auto loop = make_loop(vir_settings());
  ASSERT_TRUE(loop);
  maps_of(*loop);
  EXPECT_NE(loop->plan_text().find("] vir_points_static (declared"), std::string::npos);
  maps_of(*loop);
  const std::string plan = loop->plan_text();
  EXPECT_EQ(plan.find("] vir_points_static (declared"), std::string::npos) << plan;
  EXPECT_NE(plan.find("vir_points_static (system shadow_points): static meshes and light unchanged"), std::string::npos) << plan;
  EXPECT_NE(plan.find("] vir_points_dynamic (declared"), std::string::npos) << "the characters walk";
  loop->registry().get<AreaLight>(loop->scene().light).shape.center.x += 0.5f;
  maps_of(*loop);
  EXPECT_NE(loop->plan_text().find("] vir_points_static (declared"), std::string::npos) << "the light moved";
  EXPECT_EQ(loop->point_stats().static_set.generations, 2u);
}

// The same frame twice gives the same visibility bits, although threads race
// for the append counters and culling cells (the culling winner is the
// smallest key, not the first thread). With PENUMBRA_VIR_DETERMINISM_OUT set,
// the hash goes to that file for the cross-thread-count comparison.
TEST_F(VirTest, DeterminismAcrossRunsAndThreads) {
  auto first = make_loop(vir_settings(16, 256));
  auto second = make_loop(vir_settings(16, 256));
  ASSERT_TRUE(first && second);
  ASSERT_TRUE(first->render_offscreen().ok() && second->render_offscreen().ok());
  const std::vector<float> a = test_support::captured_floats(*first, "visibility"), b = test_support::captured_floats(*second, "visibility");
  const std::vector<float> maps = test_support::captured_floats(*first, "shadow_maps");
  EXPECT_EQ(a, b);
  EXPECT_EQ(maps, test_support::captured_floats(*second, "shadow_maps"));
  uint64_t hash = 1469598103934665603ull;
  for (const std::vector<float>* v : {&a, &maps})
    for (float f : *v) {
      uint32_t bits;
      std::memcpy(&bits, &f, sizeof(bits));
      hash = (hash ^ bits) * 1099511628211ull;
    }
  std::printf("vir %016llx\n", static_cast<unsigned long long>(hash));
  if (const char* path = std::getenv("PENUMBRA_VIR_DETERMINISM_OUT")) {
    std::ofstream out(path, std::ios::trunc);
    out << std::hex << hash << "\n";
    EXPECT_TRUE(out.good()) << path;
  }
}

// The sampling-rate view (Fig. 5.4) of view 0: at the views' own level the
// texels the rasterizer covers hold one point (black) or more (cyan), none
// without (red); at level 2, four times too coarse, red takes over. Counts of
// each colour are compared, not an image: they are the view's meaning.
struct SamplingColours {
  size_t ideal = 0, under = 0, over = 0, empty = 0, outside = 0;
};
SamplingColours count_colours(const std::vector<uint8_t>& rgba) {
  SamplingColours c;
  for (size_t i = 0; i + 3 < rgba.size(); i += 4) {
    const uint8_t r = rgba[i], g = rgba[i + 1], b = rgba[i + 2];
    if (r == 0 && g == 0 && b == 0) ++c.ideal;
    else if (r > 200 && g < 60) ++c.under;
    else if (r < 60 && g > 200 && b > 200) ++c.over;
    else if (r > 240 && g > 240 && b > 240) ++c.empty;
    else ++c.outside;
  }
  return c;
}

TEST_F(VirTest, SamplingRateViewShowsUnderAndOversampling) {
  for (uint32_t lod : {0u, 2u}) {
    ShadowSettings s = vir_settings(4, 256);
    s.vir.sampling_view = 1;
    s.vir.lod = lod;
    auto loop = make_loop(s);
    ASSERT_TRUE(loop);
    ASSERT_TRUE(loop->set_capture("sampling_view").ok());
    ASSERT_TRUE(loop->render_offscreen().ok());
    const Result<Capture> capture = loop->capture("sampling_view");
    ASSERT_TRUE(capture) << capture.error().message;
    ASSERT_EQ(capture.value().desc.width, 256u);
    ASSERT_EQ(capture.value().desc.height, 256u);
    const std::vector<uint8_t>& view = capture.value().bytes;
    ASSERT_EQ(view.size(), size_t{256} * 256 * 4);
    const SamplingColours c = count_colours(view);
    std::printf("level %u: ideal %zu, under %zu, over %zu, empty %zu, points outside the raster coverage %zu\n", lod,
                c.ideal, c.under, c.over, c.empty, c.outside);
    const size_t covered = c.ideal + c.under + c.over;
    ASSERT_GT(covered, 10000u);
    if (lod == 0) {
      EXPECT_EQ(c.under, 0u) << "no covered texel without a point at the views' level";
      EXPECT_GT(c.over, c.ideal) << "density 1.5: most texels get two or more";
    } else {
      EXPECT_GT(c.under, covered / 2) << "level 2 has a sixteenth of the points";
    }
  }
}

// Settings the engine cannot honour are refused with the reason.
TEST_F(VirTest, BadSettingsAreRefused) {
  auto loop = make_loop(vir_settings());
  ASSERT_TRUE(loop);
  ShadowSettings s = vir_settings();
  s.vir.lod = PENUMBRA_MAX_POINT_LEVELS;
  const Status refused = loop->set_shadow_settings(s);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "vir.lod: " + std::to_string(PENUMBRA_MAX_POINT_LEVELS) + " is outside 0.." +
                                         std::to_string(PENUMBRA_MAX_POINT_LEVELS - 1));
  s = vir_settings();
  s.vir.levels = 9;
  EXPECT_FALSE(loop->set_shadow_settings(s).ok());
}


// SplatRead::Auto drops the read before the atomic min on CPU devices only
// (lavapipe, where both are a loop over the SIMD lanes); the explicit forms hold everywhere.
TEST(SplatReadTest, AutoReadsFirstExceptOnCpuDevices) {
  Device device;  // no handles: only the properties are read
  device.properties.deviceType = VK_PHYSICAL_DEVICE_TYPE_CPU;
  EXPECT_FALSE(points::reads_before_min(SplatRead::Auto, device));
  EXPECT_TRUE(points::reads_before_min(SplatRead::ReadFirst, device));
  for (const VkPhysicalDeviceType gpu : {VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU}) {
    device.properties.deviceType = gpu;
    EXPECT_TRUE(points::reads_before_min(SplatRead::Auto, device));
    EXPECT_FALSE(points::reads_before_min(SplatRead::AtomicOnly, device));
  }
}

}  // namespace
}  // namespace penumbra::render
