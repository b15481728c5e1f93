// Descriptor layouts read from the shaders (gpu/shader_reflection.h): the
// bindings a shader declares, with their types, counts and stages; shaders
// sharing a layout merged; shaders that disagree about a binding refused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gpu/shader_reflection.h"

namespace penumbra {
namespace {

std::vector<DescriptorBinding> reflected(std::vector<std::string> shaders) {
  auto bindings = reflect_descriptor_set(shaders);
  EXPECT_TRUE(bindings.ok()) << bindings.error().message;
  return bindings.ok() ? bindings.value() : std::vector<DescriptorBinding>{};
}

TEST(ShaderReflection, TheSkinningShadersSevenStorageBuffers) {
  const std::vector<DescriptorBinding> bindings = reflected({"skin.comp"});
  ASSERT_EQ(bindings.size(), 7u);
  for (uint32_t b = 0; b < 7; ++b) {
    EXPECT_EQ(bindings[b].binding, b);
    EXPECT_EQ(bindings[b].type, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) << b;
    EXPECT_EQ(bindings[b].stages, VkShaderStageFlags{VK_SHADER_STAGE_COMPUTE_BIT}) << b;
    EXPECT_EQ(bindings[b].count, 1u) << b;
  }
}

// VIR's resolve forms share one layout: eight bindings, as
// resolve_common.glsl and resolve_vir.glsl declare them.
TEST(ShaderReflection, ShadersSharingALayoutAreMerged) {
  const std::vector<DescriptorBinding> both = reflected({"resolve_vir.comp", "resolve_vir_raster.comp"});
  ASSERT_EQ(both.size(), 8u);
  const VkDescriptorType expected[8] = {
      VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
      VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,         VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
      VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,          VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
      VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,         VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  for (uint32_t b = 0; b < 8; ++b) {
    EXPECT_EQ(both[b].binding, b);
    EXPECT_EQ(both[b].type, expected[b]) << "binding " << b;
  }
  // Graphics stages: the draw layout's views (binding 2) are read by vertex
  // and geometry shaders, its uniforms (0) by vertex and fragment ones.
  const std::vector<DescriptorBinding> draw = reflected({"shade.vert", "shade_shadowed.frag", "shadow_layered.geom"});
  ASSERT_GE(draw.size(), 3u);
  EXPECT_EQ(draw[0].stages & (VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT),
            VkShaderStageFlags{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT});
}

TEST(ShaderReflection, ShadersThatDisagreeAboutABindingAreRefused) {
  // Binding 0: a sampled image in the resolve, a storage buffer in skinning.
  const std::vector<std::string> shaders = {"resolve_mvr.comp", "skin.comp"};
  auto bindings = reflect_descriptor_set(shaders);
  ASSERT_FALSE(bindings.ok());
  EXPECT_NE(bindings.error().message.find("skin.comp': binding 0"), std::string::npos) << bindings.error().message;
  const std::vector<std::string> missing = {"no_such_shader.comp"};
  EXPECT_FALSE(reflect_descriptor_set(missing).ok());
  EXPECT_FALSE(reflect_descriptor_set(std::vector<uint32_t>{0x07230203u, 0, 0, 0, 0}, 0, "empty").ok());
}

}  // namespace
}  // namespace penumbra
