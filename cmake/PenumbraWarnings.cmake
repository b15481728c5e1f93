# Warnings are errors for our own code only: apply with penumbra_warnings(target).
function(penumbra_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion
    # Vulkan structs are initialized as `VkFoo foo{VK_STRUCTURE_TYPE_FOO};`, zeroing the rest on purpose.
    -Wno-missing-field-initializers
    -Werror)
endfunction()

# penumbra_module(name SOURCES ... DEPS ...): one static library per engine
# module, named penumbra_<name>, with its folder's parent on the include path
# so code includes "ecs/registry.h", "fg/frame_graph.h" and so on.
function(penumbra_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(penumbra_${name} STATIC ${ARG_SOURCES})
  add_library(penumbra::${name} ALIAS penumbra_${name})
  target_include_directories(penumbra_${name} PUBLIC ${PROJECT_SOURCE_DIR}/engine)
  target_link_libraries(penumbra_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  penumbra_warnings(penumbra_${name})
endfunction()
