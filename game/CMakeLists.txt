# The demo: everything but main() is the penumbra_game library, so that
# tests/game can drive the controls, scripts and overlay without a window.
add_library(penumbra_game STATIC
  options.cpp frame_stats.cpp demo_common.cpp headless.cpp windowed.cpp controls.cpp script.cpp session.cpp resident_memory.cpp)
target_include_directories(penumbra_game PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(penumbra_game PUBLIC penumbra::frame CLI11::CLI11 glfw)
penumbra_warnings(penumbra_game)
# The demo plays the committed default scene unless --scene names another.
target_compile_definitions(penumbra_game PUBLIC PENUMBRA_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/content/scene_10k.gltf")

# --- overlay (ImGui) -------------------------------------------------------
# Dear ImGui 1.86 from Debian's libimgui.a, which holds its GLFW and Vulkan
# backends too; those objects call GLFW and Vulkan, so both link after it
# (stb comes with the pkg-config module). GLOBAL: so that every target linking
# penumbra_game (tests/game) can resolve it.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
target_sources(penumbra_game PRIVATE overlay.cpp overlay_model.cpp overlay_windows.cpp)
target_link_libraries(penumbra_game PRIVATE PkgConfig::IMGUI glfw Vulkan::Vulkan)
# ---------------------------------------------------------------------------

add_executable(penumbra main.cpp)
target_link_libraries(penumbra PRIVATE penumbra_game)
penumbra_warnings(penumbra)
