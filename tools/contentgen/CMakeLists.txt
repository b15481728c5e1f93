# penumbra-contentgen: the demo scene as glTF 2.0 (OpenSubdiv-refined skinned
# characters, occluders, ground, area light) at a triangle budget.
# Debian's libtinygltf ships the implementation in libtinygltf.so, so no
# source file here defines TINYGLTF_IMPLEMENTATION.
# The stages as a library, so that tests/content can test them.
add_library(penumbra_contentgen STATIC cage.cpp skeleton.cpp subdivide.cpp occluders.cpp shape_scene.cpp
  scene_writer.cpp)
target_include_directories(penumbra_contentgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${OSD_INCLUDE_DIR})
target_link_libraries(penumbra_contentgen
  PUBLIC glm::glm
  PRIVATE ${OSD_CPU_LIBRARY} TinyGLTF::TinyGLTF PkgConfig::STB nlohmann_json::nlohmann_json)
penumbra_warnings(penumbra_contentgen)

add_executable(penumbra-contentgen main.cpp)
target_link_libraries(penumbra-contentgen PRIVATE penumbra_contentgen CLI11::CLI11)
penumbra_warnings(penumbra-contentgen)

# The complexity ladders, generated on demand into the build tree (not part of `all`):
#   cmake --build build --target penumbra_content_ladder
# writes scene_<size>.glb (synthetic: gridded flat faces) and scene_<size>_shape.glb
# (density from shape: shape_scene.h) for each size.
set(_ladder_outputs)
foreach(level 10k 100k 500k 2m)
  foreach(ladder synthetic shape)
    if(ladder STREQUAL "synthetic")
      set(_out ${CMAKE_BINARY_DIR}/content/scene_${level}.glb)
    else()
      set(_out ${CMAKE_BINARY_DIR}/content/scene_${level}_${ladder}.glb)
    endif()
    add_custom_command(OUTPUT ${_out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/content
      COMMAND penumbra-contentgen --out ${_out} --complexity ${level} --ladder ${ladder}
      DEPENDS penumbra-contentgen
      COMMENT "Generating content/${_out}"
      VERBATIM)
    list(APPEND _ladder_outputs ${_out})
  endforeach()
endforeach()
add_custom_target(penumbra_content_ladder DEPENDS ${_ladder_outputs})
