#pragma once
// SPIR-V is compiled at build time (cmake/PenumbraShaders.cmake) into
// <build>/shaders/<source name>.spv; this loads it by source name.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "gpu/device.h"

namespace penumbra {

// $PENUMBRA_SHADER_DIR when set and not empty, else the build tree's
// shaders folder compiled in (PENUMBRA_SHADER_DIR definition).
std::string shader_directory();

// The module's words, <shader dir>/<name>.spv; errors as load_shader's.
Result<std::vector<uint32_t>> load_spirv(const std::string& name);

// load_shader(device, "fill.comp") reads <shader dir>/fill.comp.spv. Error
// (naming the path) when the file is missing or is not SPIR-V. The caller
// destroys the module (vkDestroyShaderModule) once its pipelines exist.
Result<VkShaderModule> load_shader(const Device& device, const std::string& name);

}  // namespace penumbra
