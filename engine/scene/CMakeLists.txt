# glTF import and validation (tinygltf 2.7 underneath; nothing of it leaks into
# asset.h). tinygltf's implementation is third-party code compiled without our
# warnings-as-errors, in its own object library.
add_library(penumbra_tinygltf_impl OBJECT tinygltf_impl.cpp)
target_include_directories(penumbra_tinygltf_impl PRIVATE ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(penumbra_tinygltf_impl PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB)
set_target_properties(penumbra_tinygltf_impl PROPERTIES POSITION_INDEPENDENT_CODE ON)

penumbra_module(scene
  SOURCES
    loader.cpp
    fs_callbacks.cpp
    uri.cpp
    glb_check.cpp
    json_depth.cpp
    json_precheck.cpp
    json_schema.cpp
    accessor_decode.cpp
    validate_graph.cpp
    validate_animation.cpp
    import_meshes.cpp
    import_extras.cpp
    import_images.cpp
    $<TARGET_OBJECTS:penumbra_tinygltf_impl>
  DEPS penumbra::core glm::glm
  PRIVATE_DEPS nlohmann_json::nlohmann_json PkgConfig::STB)
