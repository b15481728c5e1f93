# penumbra_shaders(target SOURCES a.vert b.frag ...): compiles GLSL to SPIR-V in
# the build tree (build/shaders/<name>.spv) with glslangValidator, tracking
# #include dependencies through depfiles so editing a shared header rebuilds
# every shader that includes it.
function(penumbra_shaders target)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  set(out_dir ${CMAKE_BINARY_DIR}/shaders)
  file(MAKE_DIRECTORY ${out_dir})
  set(outputs)
  foreach(src ${ARG_SOURCES})
    get_filename_component(name ${src} NAME)
    set(spv ${out_dir}/${name}.spv)
    set(dep ${out_dir}/${name}.d)
    add_custom_command(
      OUTPUT ${spv}
      COMMAND Vulkan::glslangValidator --target-env vulkan1.3 -g
              -I${CMAKE_CURRENT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/shaders
              --depfile ${dep} -o ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPFILE ${dep}
      COMMENT "GLSL ${src} -> ${name}.spv"
      VERBATIM)
    list(APPEND outputs ${spv})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
