#include "gpu/shader.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "gpu/vk_check.h"

#ifndef PENUMBRA_SHADER_DIR
#define PENUMBRA_SHADER_DIR "shaders"
#endif

namespace penumbra {

std::string shader_directory() {
  const char* from_env = std::getenv("PENUMBRA_SHADER_DIR");
  if (from_env && *from_env) return from_env;
  return PENUMBRA_SHADER_DIR;
}

Result<std::vector<uint32_t>> load_spirv(const std::string& name) {
  const std::string path = shader_directory() + "/" + name + ".spv";
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file)
    return Error{"shader '" + name + "': cannot open " + path +
                 " (build the penumbra_shaders target, or point PENUMBRA_SHADER_DIR at the .spv files)"};
  const std::streamsize size = file.tellg();
  constexpr uint32_t kSpirvMagic = 0x07230203;
  std::vector<uint32_t> words(static_cast<size_t>(size) / 4);
  file.seekg(0);
  if (size < 20 || size % 4 != 0 || !file.read(reinterpret_cast<char*>(words.data()), size) || words[0] != kSpirvMagic)
    return Error{"shader '" + name + "': " + path + " is not a SPIR-V module"};
  return words;
}

Result<VkShaderModule> load_shader(const Device& device, const std::string& name) {
  auto words = load_spirv(name);
  if (!words) return words.error();
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = words.value().size() * sizeof(uint32_t);
  info.pCode = words.value().data();
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK_RESULT(vkCreateShaderModule(device.device, &info, nullptr, &module));
  return module;
}

}  // namespace penumbra
