#pragma once
// Descriptor set layouts read from the shaders themselves (SPIR-V reflection
// with SPIRV-Cross, Debian's libspirv-cross-c-shared-dev), so a layout cannot
// drift from the bindings its shaders declare: every resource of the set in
// any of the named shaders, its type and array size as declared, the stages
// of the shaders that declare it.
#include <span>
#include <string>
#include <vector>

#include "core/result.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"

namespace penumbra {

// The bindings of descriptor set `set` across `shaders` (load_shader names:
// "resolve_vir.comp"), by binding number. Error when a shader cannot be read
// or two shaders declare one binding with different types or counts.
Result<std::vector<DescriptorBinding>> reflect_descriptor_set(std::span<const std::string> shaders, uint32_t set = 0);
// The same bindings from SPIR-V already in memory (`stage` is taken from
// the module's entry point).
Result<std::vector<DescriptorBinding>> reflect_descriptor_set(const std::vector<uint32_t>& spirv, uint32_t set,
                                                              const std::string& name);

// create_descriptor_layout of reflect_descriptor_set's bindings.
Result<DescriptorLayout> create_reflected_layout(const Device& device, std::span<const std::string> shaders,
                                                 bool allow_push = true);

}  // namespace penumbra
