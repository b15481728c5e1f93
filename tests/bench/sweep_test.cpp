#include "bench/sweep.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sample_rows.h"

namespace penumbra::bench {
namespace {

namespace fs = std::filesystem;

Result<SweepOptions> parse(std::vector<std::string> args, const fs::path& ladder_dir = fs::path("/nonexistent")) {
  args.insert(args.begin(), "penumbra-bench");
  std::vector<const char*> argv;
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  return parse_sweep_options(static_cast<int>(argv.size()), argv.data(), ladder_dir);
}

// An existing (empty) file to pass as --scene: the parser checks scenes exist.
std::string scene_file(const std::string& name) {
  const std::string path = test::temp_path(name);
  std::ofstream(path) << "{}";
  return path;
}

std::string error_of(const std::vector<std::string>& args) {
  Result<SweepOptions> options = parse(args);
  EXPECT_FALSE(options.ok());
  return options.error().message;
}

TEST(SweepOptions, Defaults) {
  Result<SweepOptions> options = parse({});
  ASSERT_TRUE(options.ok()) << options.error().message;
  const SweepOptions& o = options.value();
  ASSERT_EQ(o.scenes.size(), 1u);
  EXPECT_EQ(fs::path(o.scenes[0]).filename(), "scene_10k.gltf");
  EXPECT_EQ(o.techniques, (std::vector<std::string>{"mvr", "pcss"}));
  EXPECT_EQ(o.views, (std::vector<uint32_t>{1, 8, 24, 32, 64, 96, 128, 256}));
  EXPECT_EQ(o.res, std::vector<uint32_t>{1024});
  EXPECT_EQ(o.pcss_samples, std::vector<uint32_t>{16});
  EXPECT_EQ(o.frames, 5u);
  EXPECT_EQ(o.warmup, 3u);
  EXPECT_EQ(o.width, 480u);
  EXPECT_EQ(o.height, 270u);
  EXPECT_EQ(o.gt_strata, 64u);
  EXPECT_DOUBLE_EQ(o.time_s, 0.5);
  EXPECT_EQ(o.out_dir, fs::path("bench-out"));
  EXPECT_EQ(o.cache_dir, fs::path("bench-out") / "gt-cache");
  EXPECT_TRUE(o.ground_truth);
  EXPECT_FALSE(o.validate);
  EXPECT_TRUE(o.help.empty());
  EXPECT_EQ(expand_sweep(o).size(), 9u);  // 8 views x 1 res for mvr, 1 for pcss
}

TEST(SweepOptions, EveryOption) {
  const std::string a = scene_file("a.gltf"), b = scene_file("b.gltf");
  Result<SweepOptions> options =
      parse({"--scene", a, "--scene", b, "--techniques", "mvr_layered", "--views", "4,16", "--res", "512,2048",
             "--pcss-samples", "8,32", "--frames", "7", "--warmup", "0", "--grid", "64x36", "--gt-strata", "16",
             "--time", "1.25", "--out", "/tmp/o", "--cache", "/tmp/c", "--device", "llvmpipe", "--validate",
             "--no-ground-truth"});
  ASSERT_TRUE(options.ok()) << options.error().message;
  const SweepOptions& o = options.value();
  EXPECT_EQ(o.scenes, (std::vector<std::string>{a, b}));
  EXPECT_EQ(o.techniques, std::vector<std::string>{"mvr_layered"});
  EXPECT_EQ(o.views, (std::vector<uint32_t>{4, 16}));
  EXPECT_EQ(o.res, (std::vector<uint32_t>{512, 2048}));
  EXPECT_EQ(o.pcss_samples, (std::vector<uint32_t>{8, 32}));
  EXPECT_EQ(o.frames, 7u);
  EXPECT_EQ(o.warmup, 0u);
  EXPECT_EQ(o.width, 64u);
  EXPECT_EQ(o.height, 36u);
  EXPECT_EQ(o.gt_strata, 16u);
  EXPECT_DOUBLE_EQ(o.time_s, 1.25);
  EXPECT_EQ(o.out_dir, fs::path("/tmp/o"));
  EXPECT_EQ(o.cache_dir, fs::path("/tmp/c"));
  EXPECT_EQ(o.device, "llvmpipe");
  EXPECT_TRUE(o.validate);
  EXPECT_FALSE(o.ground_truth);
}

TEST(SweepOptions, CacheFollowsOut) {
  Result<SweepOptions> options = parse({"--out", "results/x"});
  ASSERT_TRUE(options.ok());
  EXPECT_EQ(options.value().cache_dir, fs::path("results/x") / "gt-cache");
}

TEST(SweepOptions, QuickIsCiSized) {
  Result<SweepOptions> options = parse({"--quick", "--techniques", "pcss"});
  ASSERT_TRUE(options.ok()) << options.error().message;
  const SweepOptions& o = options.value();
  EXPECT_TRUE(o.quick);
  EXPECT_EQ(o.width, 160u);
  EXPECT_EQ(o.height, 90u);
  EXPECT_EQ(o.views, (std::vector<uint32_t>{1, 8}));
  EXPECT_EQ(o.res, std::vector<uint32_t>{256});
  EXPECT_EQ(o.frames, 2u);
  EXPECT_EQ(o.warmup, 1u);
  EXPECT_EQ(o.gt_strata, 8u);
  EXPECT_EQ(o.techniques, std::vector<std::string>{"pcss"});  // as given
}

TEST(SweepOptions, QuickKeepsExplicitOptions) {
  Result<SweepOptions> options = parse({"--quick", "--views", "4", "--frames", "3", "--grid", "8x8"});
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_EQ(options.value().views, std::vector<uint32_t>{4});
  EXPECT_EQ(options.value().frames, 3u);  // fewer than 5 is fine with --quick
  EXPECT_EQ(options.value().width, 8u);
  EXPECT_EQ(options.value().res, std::vector<uint32_t>{256});
}

TEST(SweepOptions, Help) {
  Result<SweepOptions> options = parse({"--help"});
  ASSERT_TRUE(options.ok());
  EXPECT_NE(options.value().help.find("--gt-strata"), std::string::npos);
}

TEST(SweepOptions, BadArgumentsAreOneLineErrors) {
  const std::vector<std::vector<std::string>> bad = {
      {"--frames", "3"},  {"--frames", "0"},          {"--grid", "480"},      {"--grid", "0x270"},
      {"--grid", "4x4x4"}, {"--views", "0"},          {"--views", "8,abc"},   {"--res", "-1"},
      {"--bogus"},        {"--scene", "/no/such.gltf"}, {"--gt-strata", "0"},
      {"--time", "soon"}};
  for (const auto& args : bad) {
    const std::string message = error_of(args);
    EXPECT_EQ(message.rfind("penumbra-bench: ", 0), 0u) << args[0] << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_NE(error_of({"--frames", "3"}).find("--quick"), std::string::npos);
  EXPECT_NE(error_of({"--grid", "480"}).find("WxH"), std::string::npos);
  EXPECT_NE(error_of({"--scene", "/no/such.gltf"}).find("/no/such.gltf"), std::string::npos);
}

TEST(SweepOptions, LadderNamesTheTargetWhenFilesAreMissing) {
  const fs::path dir = fs::path(test::temp_path("content"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Result<SweepOptions> options = parse({"--scene", "ladder"}, dir);
  ASSERT_FALSE(options.ok());
  EXPECT_NE(options.error().message.find("scene_10k.glb"), std::string::npos) << options.error().message;
  EXPECT_NE(options.error().message.find("cmake --build"), std::string::npos);
  EXPECT_NE(options.error().message.find("--target penumbra_content_ladder"), std::string::npos);
}

TEST(SweepOptions, LadderExpandsToFourScenes) {
  const fs::path dir = fs::path(test::temp_path("content"));
  fs::create_directories(dir);
  for (const char* level : {"10k", "100k", "500k", "2m"}) std::ofstream(dir / ("scene_" + std::string(level) + ".glb"));
  const std::string extra = scene_file("extra.gltf");
  const Result<SweepOptions> options = parse({"--scene", extra, "--scene", "ladder"}, dir);
  ASSERT_TRUE(options.ok()) << options.error().message;
  const std::vector<std::string> expected = {extra, (dir / "scene_10k.glb").string(), (dir / "scene_100k.glb").string(),
                                             (dir / "scene_500k.glb").string(), (dir / "scene_2m.glb").string()};
  EXPECT_EQ(options.value().scenes, expected);
}

TEST(SweepOptions, ShapeLadderExpandsToTheShapeScenesOnly) {
  const fs::path dir = fs::path(test::temp_path("content_shape"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* level : {"10k", "100k", "500k", "2m"}) {
    std::ofstream(dir / ("scene_" + std::string(level) + ".glb"));
    std::ofstream(dir / ("scene_" + std::string(level) + "_shape.glb"));
  }
  const Result<SweepOptions> options = parse({"--scene", "shape_ladder"}, dir);
  ASSERT_TRUE(options.ok()) << options.error().message;
  const std::vector<std::string> expected = {
      (dir / "scene_10k_shape.glb").string(), (dir / "scene_100k_shape.glb").string(),
      (dir / "scene_500k_shape.glb").string(), (dir / "scene_2m_shape.glb").string()};
  EXPECT_EQ(options.value().scenes, expected);
  fs::remove(dir / "scene_500k_shape.glb");
  const Result<SweepOptions> missing = parse({"--scene", "shape_ladder"}, dir);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("scene_500k_shape.glb"), std::string::npos) << missing.error().message;
}

TEST(ExpandSweep, CrossProductWherePcssIgnoresViewsAndMvrIgnoresSamples) {
  const std::string scene = scene_file("pillars.gltf");
  Result<SweepOptions> options = parse({"--scene", scene, "--techniques", "mvr,pcss", "--views", "1,8", "--res",
                                        "256,512", "--pcss-samples", "16,32", "--quick"});
  ASSERT_TRUE(options.ok()) << options.error().message;
  const std::vector<BenchConfig> configs = expand_sweep(options.value());
  ASSERT_EQ(configs.size(), 8u);
  struct Expected {
    const char* technique;
    uint32_t views, res, samples;
  };
  const Expected expected[] = {{"mvr", 1, 256, 16},  {"mvr", 1, 512, 16},  {"mvr", 8, 256, 16},
                               {"mvr", 8, 512, 16},  {"pcss", 1, 256, 16}, {"pcss", 1, 256, 32},
                               {"pcss", 1, 512, 16}, {"pcss", 1, 512, 32}};
  for (size_t i = 0; i < configs.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(configs[i].technique, expected[i].technique);
    EXPECT_EQ(configs[i].views, expected[i].views);
    EXPECT_EQ(configs[i].res, expected[i].res);
    if (is_pcss(configs[i].technique)) {
      EXPECT_EQ(configs[i].pcss_blocker_samples, expected[i].samples);
      EXPECT_EQ(configs[i].pcss_filter_samples, expected[i].samples);
    }
    EXPECT_EQ(configs[i].scene_path, scene);
    EXPECT_EQ(configs[i].width, 160u);
    EXPECT_EQ(configs[i].height, 90u);
    EXPECT_EQ(configs[i].warmup_frames, 1u);
    EXPECT_EQ(configs[i].timed_frames, 2u);
    EXPECT_DOUBLE_EQ(configs[i].time_s, 0.5);
  }
}

TEST(ExpandSweep, ScenesOutermostTechniquesInGivenOrder) {
  SweepOptions options;
  options.scenes = {"a.glb", "b.glb"};
  options.techniques = {"pcss", "mvr"};
  options.views = {32};
  options.res = {1024};
  options.pcss_samples = {16};
  const std::vector<BenchConfig> configs = expand_sweep(options);
  ASSERT_EQ(configs.size(), 4u);
  EXPECT_EQ(configs[0].scene_path + configs[0].technique, "a.glbpcss");
  EXPECT_EQ(configs[1].scene_path + configs[1].technique, "a.glbmvr");
  EXPECT_EQ(configs[2].scene_path + configs[2].technique, "b.glbpcss");
  EXPECT_EQ(configs[3].scene_path + configs[3].technique, "b.glbmvr");
}

TEST(ExpandSweep, PcssVariantsArePcss) {
  EXPECT_TRUE(is_pcss("pcss"));
  EXPECT_TRUE(is_pcss("pcss_poisson"));
  EXPECT_FALSE(is_pcss("mvr"));
  EXPECT_FALSE(is_pcss("mvr_layered"));
  EXPECT_EQ(scene_name("/x/y/scene_2m.glb"), "scene_2m");
}

}  // namespace
}  // namespace penumbra::bench

namespace penumbra::bench {
namespace {

// VIR's variants: every splat method and generator for each V and R; other
// techniques ignore them. Bad method names are one-line errors.
TEST(ExpandSweep, VirCrossesSplatMethodsAndGenerators) {
  Result<SweepOptions> options = parse({"--techniques", "mvr,vir", "--views", "8", "--res", "512", "--splat",
                                        "parallel,partial:4+acc,gs", "--vir", "compute,raster", "--vir-set",
                                        "density=2"});
  ASSERT_TRUE(options.ok()) << options.error().message;
  const std::vector<BenchConfig> configs = expand_sweep(options.value());
  ASSERT_EQ(configs.size(), 1u + 3u * 2u);
  EXPECT_EQ(configs[0].technique, "mvr");
  EXPECT_EQ(configs[0].splat, "parallel");
  EXPECT_EQ(configs[1].technique, "vir");
  EXPECT_EQ(configs[1].vir_generator, "compute");
  EXPECT_EQ(configs[2].splat, "partial:4+acc");
  EXPECT_EQ(configs[6].vir_generator, "raster");
  EXPECT_EQ(configs[6].splat, "gs");
  EXPECT_EQ(configs[6].vir_set, std::vector<std::string>{"density=2"});
  EXPECT_NE(error_of({"--splat", "partial:"}).find("--splat partial:"), std::string::npos);
  EXPECT_NE(error_of({"--splat", "gs+acc"}).find("--splat gs+acc"), std::string::npos);
  EXPECT_NE(error_of({"--vir", "mesh"}).find("--vir mesh"), std::string::npos);
  EXPECT_TRUE(valid_splat("partial:12+acc"));
  EXPECT_FALSE(valid_splat("partial:0"));
  // The storage-buffer maps: with the compute splats, not with gs or the accumulation buffer.
  EXPECT_TRUE(valid_splat("parallel+buf"));
  EXPECT_TRUE(valid_splat("serial+buf"));
  EXPECT_TRUE(valid_splat("partial:8+buf"));
  EXPECT_FALSE(valid_splat("gs+buf"));
  EXPECT_FALSE(valid_splat("partial:8+acc+buf"));
  EXPECT_FALSE(valid_splat("+buf"));
}

}  // namespace
}  // namespace penumbra::bench
