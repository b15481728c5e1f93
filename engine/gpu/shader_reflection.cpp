#include "gpu/shader_reflection.h"

#include <algorithm>
#include <map>

#include <spirv_cross/spirv_cross.hpp>

#include "gpu/shader.h"

namespace penumbra {
namespace {

VkShaderStageFlags stage_of(spv::ExecutionModel model) {
  switch (model) {
    case spv::ExecutionModelVertex: return VK_SHADER_STAGE_VERTEX_BIT;
    case spv::ExecutionModelGeometry: return VK_SHADER_STAGE_GEOMETRY_BIT;
    case spv::ExecutionModelFragment: return VK_SHADER_STAGE_FRAGMENT_BIT;
    case spv::ExecutionModelGLCompute: return VK_SHADER_STAGE_COMPUTE_BIT;
    case spv::ExecutionModelTessellationControl: return VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT;
    case spv::ExecutionModelTessellationEvaluation: return VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT;
    default: return VK_SHADER_STAGE_ALL;
  }
}

// Adds `from` into `into`, merging stages; error on a mismatch.
Status merge(std::map<uint32_t, DescriptorBinding>& into, const DescriptorBinding& from, const std::string& name) {
  auto [it, inserted] = into.try_emplace(from.binding, from);
  if (inserted) return Ok{};
  if (it->second.type != from.type || it->second.count != from.count)
    return Error{"shader '" + name + "': binding " + std::to_string(from.binding) +
                 " is declared as another type or count than in the other shaders of its layout"};
  it->second.stages |= from.stages;
  return Ok{};
}

}  // namespace

Result<std::vector<DescriptorBinding>> reflect_descriptor_set(const std::vector<uint32_t>& spirv, uint32_t set,
                                                              const std::string& name) {
  std::map<uint32_t, DescriptorBinding> bindings;
  try {
    const spirv_cross::Compiler compiler(spirv);
    const VkShaderStageFlags stage = stage_of(compiler.get_execution_model());
    const spirv_cross::ShaderResources resources = compiler.get_shader_resources();
    const std::pair<const spirv_cross::SmallVector<spirv_cross::Resource>*, VkDescriptorType> kinds[] = {
        {&resources.uniform_buffers, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
        {&resources.storage_buffers, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
        {&resources.storage_images, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
        {&resources.sampled_images, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
        {&resources.separate_images, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE},
        {&resources.separate_samplers, VK_DESCRIPTOR_TYPE_SAMPLER},
    };
    for (const auto& [list, type] : kinds)
      for (const spirv_cross::Resource& resource : *list) {
        if (compiler.get_decoration(resource.id, spv::DecorationDescriptorSet) != set) continue;
        const spirv_cross::SPIRType& declared = compiler.get_type(resource.type_id);
        uint32_t count = 1;
        for (uint32_t size : declared.array) count *= std::max(size, 1u);
        const DescriptorBinding binding{compiler.get_decoration(resource.id, spv::DecorationBinding), type, stage, count};
        if (Status merged = merge(bindings, binding, name); !merged) return merged.error();
      }
  } catch (const spirv_cross::CompilerError& e) {
    return Error{"shader '" + name + "': SPIR-V reflection failed: " + e.what()};
  }
  std::vector<DescriptorBinding> out;
  for (const auto& [number, binding] : bindings) out.push_back(binding);
  return out;
}

Result<std::vector<DescriptorBinding>> reflect_descriptor_set(std::span<const std::string> shaders, uint32_t set) {
  std::map<uint32_t, DescriptorBinding> bindings;
  for (const std::string& name : shaders) {
    auto spirv = load_spirv(name);
    if (!spirv) return spirv.error();
    auto reflected = reflect_descriptor_set(spirv.value(), set, name);
    if (!reflected) return reflected.error();
    for (const DescriptorBinding& binding : reflected.value())
      if (Status merged = merge(bindings, binding, name); !merged) return merged.error();
  }
  std::vector<DescriptorBinding> out;
  for (const auto& [number, binding] : bindings) out.push_back(binding);
  return out;
}

Result<DescriptorLayout> create_reflected_layout(const Device& device, std::span<const std::string> shaders,
                                                 bool allow_push) {
  auto bindings = reflect_descriptor_set(shaders);
  if (!bindings) return bindings.error();
  return create_descriptor_layout(device, bindings.value(), allow_push);
}

}  // namespace penumbra
