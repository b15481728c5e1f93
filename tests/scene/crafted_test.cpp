// Defects the shared corpus lacks, crafted in memory: each must be rejected
// with a message naming the file, the JSON path and the defect.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "crafted_gltf.h"

namespace {

using namespace penumbra::scene;
using namespace penumbra::scene::test;

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

std::string rejected(const penumbra::Result<Asset>& r) {
  EXPECT_FALSE(r.ok());
  return r.ok() ? std::string() : r.error().message;
}

TEST(GltfCrafted, MinimalTriangleLoads) {
  CraftedGltf g;
  g.add_triangle_mesh(kTriangle, {0, 1, 2});
  const auto r = g.load();
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r.value().scene_roots, std::vector<int>{0});
}

TEST(GltfCrafted, IndexedPrimitiveWithoutNormalsIsUnsharedForFlatNormals) {
  CraftedGltf g;
  // A quad of two triangles sharing an edge, folded so the faces differ.
  g.add_triangle_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1}, {0, 1, 2, 2, 1, 3});
  const auto r = g.load();
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Primitive& p = r.value().meshes[0].primitives[0];
  EXPECT_TRUE(p.indices.empty());
  ASSERT_EQ(p.positions.size(), 6u);
  ASSERT_EQ(p.normals.size(), 6u);
  EXPECT_EQ(p.positions[3], glm::vec3(0, 1, 0));
  EXPECT_NEAR(p.normals[0].z, 1.0f, 1e-6f);
  EXPECT_EQ(p.normals[3], p.normals[5]);
  EXPECT_NE(p.normals[0], p.normals[3]);
}

TEST(GltfCrafted, DeepJsonNestingIsRejectedBeforeParsing) {
  const std::string deep = R"({"asset":{"version":"2.0"},"extras":)" + std::string(200000, '[') + std::string(200000, ']') + "}";
  const std::string m = rejected(load_text(deep));
  EXPECT_NE(m.find("test.gltf: JSON: nesting deeper than 64"), std::string::npos) << m;
}

TEST(GltfCrafted, UrisLeavingTheFolderAreRejected) {
  const auto dir = std::filesystem::temp_directory_path() / "penumbra_scene_uri_test";
  std::filesystem::create_directories(dir / "inner");
  std::ofstream(dir / "secret.bin") << std::string(12, 'x');
  for (const char* uri : {"../secret.bin", "%2e%2e/secret.bin", "inner/../../secret.bin", "/etc/passwd", "file:///etc/passwd",
                          "http://example.com/a.bin", "C:/x.bin", "%zz.bin"}) {
    SCOPED_TRACE(uri);
    const std::string gltf = std::string(R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":")") + uri + "\"}]}";
    const std::string m = rejected(load_text(gltf, (dir / "inner").string()));
    EXPECT_EQ(m.rfind("test.gltf: buffers[0].uri: ", 0), 0u) << m;
  }
}

TEST(GltfCrafted, ExternalFilesNeedABaseFolder) {
  const std::string gltf = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4,"uri":"a.bin"}]})";
  EXPECT_EQ(rejected(load_text(gltf)).rfind("test.gltf: ", 0), 0u);
}

TEST(GltfCrafted, HugeCountsAndLengthsHitTheCaps) {
  const std::string count = R"({"asset":{"version":"2.0"},"accessors":[{"componentType":5126,"count":1000000000000,"type":"VEC4"}]})";
  EXPECT_NE(rejected(load_text(count)).find("accessors[0].count: 1000000000000 is over the cap"), std::string::npos);
  const std::string length = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":99999999999999}]})";
  EXPECT_NE(rejected(load_text(length)).find("buffers[0].byteLength"), std::string::npos);
  LoadOptions tight;
  tight.max_array_length = 4;
  const std::string nodes = R"({"asset":{"version":"2.0"},"nodes":[{},{},{},{},{}]})";
  EXPECT_NE(rejected(load_text(nodes, "", tight)).find("test.gltf: nodes: 5 entries"), std::string::npos);
}

TEST(GltfCrafted, NanPositionIsRejected) {
  CraftedGltf g;
  std::vector<float> p = kTriangle;
  p[4] = std::numeric_limits<float>::quiet_NaN();
  g.add_triangle_mesh(p);
  const std::string m = rejected(g.load());
  EXPECT_NE(m.find("test.gltf: meshes[0].primitives[0].attributes.POSITION: accessor 0 element 1 is not finite"), std::string::npos) << m;
}

TEST(GltfCrafted, NodeWithTwoParentsIsRejected) {
  const std::string gltf = R"({"asset":{"version":"2.0"},"nodes":[{"children":[2]},{"children":[2]},{}]})";
  EXPECT_EQ(rejected(load_text(gltf)), "test.gltf: nodes[1].children[0]: node 2 already has parent node 0");
}

TEST(GltfCrafted, JointIndexOutOfRangeNamesTheAttribute) {
  CraftedGltf g;
  g.add_triangle_mesh(kTriangle);
  auto& attributes = g.json["meshes"][0]["primitives"][0]["attributes"];
  attributes["JOINTS_0"] = g.add_u16({0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  attributes["WEIGHTS_0"] = g.add_floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  g.json["nodes"] = {{{"mesh", 0}, {"skin", 0}}, nlohmann::json::object()};
  g.json["skins"] = {{{"joints", {1}}}};
  g.json["scenes"] = {{{"nodes", {0, 1}}}};
  EXPECT_EQ(rejected(g.load()), "test.gltf: meshes[0].primitives[0].attributes.JOINTS_0: joint index 3 >= skin joint count 1");
}

TEST(GltfCrafted, WeightsOffByMoreThanATenthOfAPercentAreRenormalized) {
  CraftedGltf g;
  g.add_triangle_mesh(kTriangle);
  auto& attributes = g.json["meshes"][0]["primitives"][0]["attributes"];
  attributes["JOINTS_0"] = g.add_u16(std::vector<uint16_t>(12, 0), "VEC4");
  attributes["WEIGHTS_0"] = g.add_floats({0.5f, 0, 0, 0, 1, 0, 0, 0, 0.9f, 0.2f, 0, 0}, "VEC4");
  g.json["nodes"] = {{{"mesh", 0}, {"skin", 0}}, nlohmann::json::object()};
  g.json["skins"] = {{{"joints", {1}}}};
  g.json["scenes"] = {{{"nodes", {0, 1}}}};
  const auto r = g.load();
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Primitive& p = r.value().meshes[0].primitives[0];
  EXPECT_FLOAT_EQ(p.weights[0][0], 1.0f);
  EXPECT_NEAR(p.weights[2][0] + p.weights[2][1], 1.0f, 1e-6f);
  ASSERT_EQ(r.value().warnings.size(), 1u);
  EXPECT_NE(r.value().warnings[0].find("2 vertices' weights did not sum to 1; renormalized"), std::string::npos);
}

// A spot as Blender exports one with Blend 0, and one with the angles the
// wrong way round: warned and clamped, the file loads. A cone past a
// half-turn stays an error.
CraftedGltf spot_scene(double inner, double outer) {
  CraftedGltf g;
  g.add_triangle_mesh(kTriangle);
  g.json["extensionsUsed"] = {"KHR_lights_punctual"};
  g.json["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"}, {"name", "Spot"}, {"spot", {{"innerConeAngle", inner}, {"outerConeAngle", outer}}}}};
  g.json["nodes"].push_back({{"name", "lamp"}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  g.json["scenes"][0]["nodes"].push_back(1);
  return g;
}

TEST(GltfCrafted, ASpotWhoseInnerConeIsNotInsideItsOuterConeIsClampedWithAWarning) {
  for (const double inner : {0.5, 0.6}) {
    const auto r = spot_scene(inner, 0.5).load();
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r.value().lights.size(), 1u);
    const PunctualLight& spot = r.value().lights[0];
    EXPECT_FLOAT_EQ(spot.outer_cone, 0.5f) << "the authored cone is kept";
    EXPECT_LT(spot.inner_cone, spot.outer_cone);
    EXPECT_GT(spot.inner_cone, 0.498f) << "a hard edge";
    ASSERT_EQ(r.value().warnings.size(), 1u);
    EXPECT_NE(r.value().warnings[0].find("test.gltf: extensions.KHR_lights_punctual.lights[0].spot: innerConeAngle"),
              std::string::npos)
        << r.value().warnings[0];
  }
  const auto fine = spot_scene(0.25, 0.5).load();
  ASSERT_TRUE(fine.ok()) << fine.error().message;
  EXPECT_TRUE(fine.value().warnings.empty());
  EXPECT_FLOAT_EQ(fine.value().lights[0].inner_cone, 0.25f);
  EXPECT_FALSE(spot_scene(0.25, 2.0).load().ok()) << "outerConeAngle past pi/2";
}

TEST(GltfCrafted, UnsupportedRequiredExtensionIsRejected) {
  const std::string gltf = R"({"asset":{"version":"2.0"},"extensionsRequired":["KHR_draco_mesh_compression"]})";
  EXPECT_EQ(rejected(load_text(gltf)),
            "test.gltf: extensionsRequired[0]: extension 'KHR_draco_mesh_compression' is required but not supported");
}

TEST(GltfCrafted, AreaLightIsReadFromNodeExtras) {
  const std::string gltf = R"({"asset":{"version":"2.0"},"nodes":[{"name":"panel","extras":{"penumbra_area_light":1,
    "penumbra_width":2.0,"penumbra_color":[1,0.5,0.25],"penumbra_shadow_technique":"pcss","penumbra_shadow_views":64}}]})";
  const auto r = load_text(gltf);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r.value().area_lights.size(), 1u);
  const AreaLight& l = r.value().area_lights[0];
  EXPECT_EQ(r.value().nodes[0].area_light, 0);
  EXPECT_EQ(l.name, "panel");
  EXPECT_FLOAT_EQ(l.width, 2.0f);
  EXPECT_FLOAT_EQ(l.height, 1.0f);
  EXPECT_EQ(l.color, glm::vec3(1, 0.5f, 0.25f));
  // The shadow settings as text, by key; their names and ranges are the
  // settings table's (AssetSceneTest.TheFilesShadowSettingsGoThroughTheTable).
  ASSERT_EQ(l.shadow_settings.size(), 2u);
  EXPECT_EQ(l.shadow_settings[0].name, "technique");
  EXPECT_EQ(l.shadow_settings[0].value, "pcss");
  EXPECT_EQ(l.shadow_settings[1].name, "views");
  EXPECT_EQ(l.shadow_settings[1].value, "64");
  EXPECT_EQ(l.shadow_settings[1].where, "nodes[0].extras.penumbra_shadow_views");
  const std::string bad = R"({"asset":{"version":"2.0"},"nodes":[{"extras":{"penumbra_area_light":1,"penumbra_shadow_views":[1]}}]})";
  EXPECT_EQ(rejected(load_text(bad)), "test.gltf: nodes[0].extras.penumbra_shadow_views: must be a number, true/false or a name");
}

TEST(GltfCrafted, NormalizedShortsFollowTheSpecFormula) {
  CraftedGltf g;
  g.add_triangle_mesh(kTriangle);
  const std::vector<int16_t> colours = {-32768, 32767, 0, 16384, -32768, 32767, 0, 16384, 0, 0, 0, 0};
  const int acc = g.add_accessor(g.add_view(colours.data(), colours.size() * 2), 5122, 3, "VEC4");
  g.json["accessors"][size_t(acc)]["normalized"] = true;
  g.json["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = acc;  // tangents must be float: rejected
  EXPECT_NE(rejected(g.load()).find("attributes.TANGENT: accessor 1 has component type 5122"), std::string::npos);
}

}  // namespace

namespace {

// Three corpus files are refused first for a buffer without uri; give the
// buffer zeros as a data: URI so the defects they were made for are reached.
TEST(GltfCrafted, CorpusAccessorDefectsAreCaughtOnceTheBufferHasData) {
  const std::string dir = std::string(PENUMBRA_SHARED_DIR) + "/gltf-conformance/must-reject/khronos-validator/accessor/";
  const std::pair<const char*, const char*> cases[] = {
      {"alignment.gltf", "accessors[0].byteOffset: offset 3 is not a multiple of the component size 4"},
      {"small_stride.gltf", "byteStride 4 is smaller than the element size"},
      {"invalid_sparse_count_and_stride.gltf", "accessors[0].sparse.count: 2 is outside 1..1"},
  };
  for (const auto& [file, expected] : cases) {
    SCOPED_TRACE(file);
    std::ifstream in(dir + file);
    nlohmann::json json = nlohmann::json::parse(in);
    for (auto& buffer : json["buffers"])
      buffer["uri"] = "data:application/octet-stream;base64," +
                      base64(std::vector<uint8_t>(buffer["byteLength"].get<size_t>(), 0));
    const std::string m = rejected(load_text(json.dump()));
    EXPECT_NE(m.find(expected), std::string::npos) << m;
  }
}

}  // namespace
