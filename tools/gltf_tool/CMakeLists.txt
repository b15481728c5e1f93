# penumbra-gltf: command-line checks of glTF files through the engine's importer,
# and skinned-position dumps through the animation module.
add_library(penumbra_gltf_tool STATIC dump_skinned.cpp)
target_include_directories(penumbra_gltf_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(penumbra_gltf_tool PUBLIC penumbra::scene penumbra::anim PRIVATE nlohmann_json::nlohmann_json)
penumbra_warnings(penumbra_gltf_tool)

add_executable(penumbra-gltf main.cpp)
target_link_libraries(penumbra-gltf PRIVATE penumbra_gltf_tool CLI11::CLI11)
penumbra_warnings(penumbra-gltf)
