// Counts and decoded values of known sample models (numbers from the models'
// own files and shared/gltf-samples/README.md).
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "scene/gltf_loader.h"

namespace {

using namespace penumbra::scene;

const std::string kSamples = std::string(PENUMBRA_SHARED_DIR) + "/gltf-samples/";
const std::string kMustLoad = std::string(PENUMBRA_SHARED_DIR) + "/gltf-conformance/must-load/";

Asset load(const std::string& path) {
  auto result = load_gltf(path);
  EXPECT_TRUE(result.ok()) << result.error().message;
  return result.ok() ? std::move(result).value() : Asset{};
}

TEST(GltfSamples, CesiumManHas19JointsAndOneAnimation) {
  const Asset a = load(kSamples + "CesiumMan/glTF-Binary/CesiumMan.glb");
  ASSERT_EQ(a.skins.size(), 1u);
  EXPECT_EQ(a.skins[0].joints.size(), 19u);
  EXPECT_EQ(a.skins[0].inverse_bind.size(), 19u);
  ASSERT_EQ(a.animations.size(), 1u);
  EXPECT_EQ(a.animations[0].channels.size(), 57u);
  ASSERT_EQ(a.images.size(), 1u);
  EXPECT_GT(a.images[0].width, 0u);
  EXPECT_EQ(a.images[0].rgba.size(), size_t(a.images[0].width) * a.images[0].height * 4);
  EXPECT_EQ(a.meshes[0].primitives[0].influence_count, 4u);
}

TEST(GltfSamples, SimpleSkinHasTwoJointsReadWithStride16) {
  const Asset a = load(kSamples + "SimpleSkin/glTF/SimpleSkin.gltf");
  ASSERT_EQ(a.skins.size(), 1u);
  EXPECT_EQ(a.skins[0].joints.size(), 2u);
  const Primitive& p = a.meshes[0].primitives[0];
  // No NORMAL in the file: flat normals, so 8 triangles become 24 unshared vertices.
  EXPECT_TRUE(p.normals_generated);
  EXPECT_EQ(p.positions.size(), 24u);
  EXPECT_TRUE(p.indices.empty());
  ASSERT_EQ(p.joints.size(), 24u);
  for (const auto& w : p.weights) EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0f, 1e-3f);
  ASSERT_EQ(a.animations.size(), 1u);
  EXPECT_EQ(a.animations[0].samplers[0].times.size(), 12u);
  EXPECT_EQ(a.animations[0].samplers[0].components, 4u);
  EXPECT_FLOAT_EQ(a.animations[0].end_time, 5.5f);
}

TEST(GltfSamples, SimpleSparseAccessorSubstitutesThreePositions) {
  const Asset a = load(kSamples + "SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf");
  // 14 vertices, 12 triangles, no NORMAL: flat normals unshare them into 36.
  const auto& pos = a.meshes[0].primitives[0].positions;
  ASSERT_EQ(pos.size(), 36u);
  const auto has = [&](glm::vec3 v) { return std::find(pos.begin(), pos.end(), v) != pos.end(); };
  EXPECT_TRUE(has(glm::vec3(1, 2, 0)));
  EXPECT_TRUE(has(glm::vec3(3, 3, 0)));
  EXPECT_TRUE(has(glm::vec3(5, 4, 0)));
  EXPECT_FALSE(has(glm::vec3(1, 1, 0)));  // the base value the sparse substitution replaced
}

TEST(GltfSamples, BoxTexturedDecodesIts256SquareTextureInAllThreeContainers) {
  for (const char* file : {"BoxTextured/glTF-Binary/BoxTextured.glb", "BoxTextured/glTF/BoxTextured.gltf",
                           "BoxTextured/glTF-Embedded/BoxTextured.gltf"}) {
    SCOPED_TRACE(file);
    const Asset a = load(kSamples + file);
    ASSERT_EQ(a.images.size(), 1u);
    EXPECT_EQ(a.images[0].width, 256u);
    EXPECT_EQ(a.images[0].height, 256u);
    EXPECT_EQ(a.images[0].rgba.size(), 256u * 256u * 4u);
    ASSERT_EQ(a.materials.size(), 1u);
    EXPECT_EQ(a.materials[0].base_color_texture, 0);
    EXPECT_TRUE(a.nodes[0].matrix.has_value());
    EXPECT_EQ(a.meshes[0].primitives[0].texcoords0.size(), 24u);
  }
}

TEST(GltfSamples, TriangleWithoutIndicesHasNoIndicesAndGetsFlatNormals) {
  const Asset a = load(kSamples + "TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf");
  const Primitive& p = a.meshes[0].primitives[0];
  EXPECT_TRUE(p.indices.empty());
  EXPECT_EQ(p.positions.size(), 3u);
  EXPECT_TRUE(p.normals_generated);
  ASSERT_EQ(p.normals.size(), 3u);
  EXPECT_NEAR(p.normals[0].z, 1.0f, 1e-6f);
}

TEST(GltfSamples, SimpleMorphHasTwoTargetsWithDefaultWeightsOneHalf) {
  const Asset a = load(kSamples + "SimpleMorph/glTF/SimpleMorph.gltf");
  ASSERT_EQ(a.meshes.size(), 1u);
  EXPECT_EQ(a.meshes[0].primitives[0].targets.size(), 2u);
  EXPECT_EQ(a.meshes[0].default_weights, (std::vector<float>{0.5f, 0.5f}));
  ASSERT_EQ(a.animations.size(), 1u);
  EXPECT_EQ(a.animations[0].samplers[0].components, 2u);
}

TEST(GltfSamples, RiggedSimpleRootMatrixIsDecomposed) {
  const Asset a = load(kSamples + "RiggedSimple/glTF-Binary/RiggedSimple.glb");
  ASSERT_FALSE(a.scene_roots.empty());
  const Node& root = a.nodes[size_t(a.scene_roots[0])];
  ASSERT_TRUE(root.matrix.has_value());
  // Z-up to Y-up: a rotation of -90 degrees about X.
  const glm::mat4 trs = glm::mat4_cast(root.rotation);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(trs[c][r] * root.scale[c], (*root.matrix)[c][r], 1e-5f);
}

TEST(GltfMustLoad, RiggedFigureWeightsAreRenormalizedWithAWarning) {
  const Asset a = load(kMustLoad + "RiggedFigure-2018/RiggedFigure.glb");
  const bool warned = std::any_of(a.warnings.begin(), a.warnings.end(),
                                  [](const std::string& w) { return w.find("renormalized") != std::string::npos; });
  EXPECT_TRUE(warned);
  for (const auto& mesh : a.meshes)
    for (const auto& p : mesh.primitives)
      for (const auto& w : p.weights) {
        float sum = 0.0f;
        for (float x : w) sum += x;
        EXPECT_NEAR(sum, 1.0f, 1e-3f);
      }
}

TEST(GltfMustLoad, SkinWithoutInverseBindMatricesGetsIdentities) {
  const Asset a = load(kMustLoad + "tinygltf/issue-492.glb");
  ASSERT_FALSE(a.skins.empty());
  for (const auto& m : a.skins[0].inverse_bind) EXPECT_EQ(m, glm::mat4(1.0f));
}

TEST(GltfMustLoad, NewerMinorVersionAndNonUnitQuaternionsWarn) {
  EXPECT_FALSE(load(kMustLoad + "khronos-validator/asset/2_1_version.gltf").warnings.empty());
  const Asset q = load(kMustLoad + "khronos-validator/animation_data/quaternion_non_unit_values.gltf");
  EXPECT_FALSE(q.warnings.empty());
}

TEST(GltfMustLoad, UnrecognizedImageGivesEmptyImageAndWarning) {
  const Asset a = load(kMustLoad + "khronos-validator/image/unrecognized_format.gltf");
  ASSERT_EQ(a.images.size(), 1u);
  EXPECT_TRUE(a.images[0].rgba.empty());
  EXPECT_FALSE(a.warnings.empty());
}

}  // namespace
