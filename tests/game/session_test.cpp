// DemoSession on the GPU: the controls reach the frame, and the scene file
// reloads when it changes on disk, keeping the previous scene when the new
// file is bad (the authoring loop).
#include "game/session.h"

#include <algorithm>
#include <set>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "anim/animation_systems.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "shared/shadow_types.h"
#include "support/frame_captures.h"

namespace penumbra::game {
namespace {

namespace fs = std::filesystem;

const fs::path kBox = fs::path(PENUMBRA_SHARED_DIR) / "gltf-samples/BoxTextured/glTF-Binary/BoxTextured.glb";

class DemoSessionTest : public GpuTest {
 protected:
  DemoOptions small_options(const std::string& scene) const {
    DemoOptions options;
    options.scene_path = scene;
    options.width = 64;
    options.height = 36;
    options.views = 4;
    options.resolution = 64;
    options.technique = "vir";
    return options;
  }
  Status frame(DemoSession& session) {
    session.begin_frame(nullptr, 0.0f);
    Status status = session.loop().render_offscreen();
    session.loop().backend().wait_all();
    if (status) status = session.end_frame(session.loop().graph().last_timings());
    return status;
  }
  fs::path temp_copy_of_box() {
    const fs::path dir = fs::temp_directory_path() / ("penumbra_session_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path path = dir / "scene.glb";
    fs::copy_file(kBox, path, fs::copy_options::overwrite_existing);
    return path;
  }
};

TEST_F(DemoSessionTest, ControlsReachTheFrame) {
  auto session = DemoSession::create(device(), small_options(PENUMBRA_CONTENT_DIR "/scene_10k.gltf"), 1, true);
  ASSERT_TRUE(session) << session.error().message;
  DemoSession& s = *session.value();
  ASSERT_TRUE(frame(s));
  s.controls().camera.position = {1.0f, 2.0f, 3.0f};
  press_key(s.controls(), Key::Num2, false);  // MVR
  press_key(s.controls(), Key::V, false);     // V = 8
  press_key(s.controls(), Key::P, false);     // pause
  ASSERT_TRUE(frame(s));
  const render::FramePacket& packet = s.loop().packet();
  EXPECT_EQ(packet.world.camera_position, glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(packet.area.technique, render::ShadowTechnique::Mvr);
  EXPECT_EQ(packet.area.views.size(), 8u);
  s.loop().registry().view<const anim::AnimationPlayback>().each(
      [](ecs::Entity, const anim::AnimationPlayback& playback) { EXPECT_FALSE(playback.playing); });
  // Light keys move the light the views are fitted from.
  const glm::vec3 light_before = packet.area.shape.center;
  s.controls().light.center += glm::vec3(0.5f, 0.0f, 0.0f);
  ASSERT_TRUE(frame(s));
  EXPECT_NEAR(s.loop().packet().area.shape.center.x, light_before.x + 0.5f, 1e-5f);
}

// scene_10k.gltf copied into a temporary folder with `edit` applied to its JSON.
fs::path edited_scene(const std::string& tag, const std::function<void(nlohmann::json&)>& edit) {
  const fs::path dir = fs::temp_directory_path() / ("penumbra_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(PENUMBRA_CONTENT_DIR "/scene_10k.bin", dir / "scene_10k.bin", fs::copy_options::overwrite_existing);
  nlohmann::json gltf = nlohmann::json::parse(std::ifstream(PENUMBRA_CONTENT_DIR "/scene_10k.gltf"));
  edit(gltf);
  std::ofstream(dir / "scene.gltf") << gltf.dump();
  return dir / "scene.gltf";
}

glm::quat rotation_of(const nlohmann::json& node) {
  const auto& r = node["rotation"];
  return glm::quat(r[3].get<float>(), r[0].get<float>(), r[1].get<float>(), r[2].get<float>());
}
void set_rotation(nlohmann::json& node, const glm::quat& q) { node["rotation"] = {q.x, q.y, q.z, q.w}; }

// The file's camera keeps its roll, and one looking straight down works,
// until the player turns it.
TEST_F(DemoSessionTest, TheFilesCameraKeepsItsRollAndMayLookStraightDown) {
  const glm::quat roll = glm::angleAxis(glm::radians(30.0f), glm::vec3(0.0f, 0.0f, 1.0f));
  const fs::path rolled = edited_scene("camera_roll", [&](nlohmann::json& gltf) {
    for (nlohmann::json& node : gltf["nodes"])
      if (node.contains("camera")) set_rotation(node, rotation_of(node) * roll);
  });
  auto session = DemoSession::create(device(), small_options(rolled.string()), 1, true);
  ASSERT_TRUE(session) << session.error().message;
  DemoSession& s = *session.value();
  const render::Camera& camera = s.loop().registry().get<render::Camera>(s.loop().scene().camera);
  const glm::vec3 authored_up = camera.up;
  ASSERT_LT(authored_up.y, 0.9f) << "rolled away from the world's up";
  ASSERT_TRUE(frame(s));
  ASSERT_TRUE(frame(s));
  EXPECT_GT(glm::dot(camera.up, authored_up), 0.9999f) << "the roll is kept";
  // The image's up is the camera's: a point above the target along the
  // authored up lands straight above the centre on screen.
  const glm::vec4 clip = s.loop().packet().world.camera_view_proj * glm::vec4(camera.target + 0.5f * authored_up, 1.0f);
  EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-3f);
  EXPECT_LT(clip.y / clip.w, 0.0f) << "Vulkan's y points down: above is negative";
  s.controls().camera.yaw_radians += 0.1f;  // the player turns it
  ASSERT_TRUE(frame(s));
  EXPECT_EQ(camera.up, glm::vec3(0.0f, 1.0f, 0.0f));
  fs::remove_all(rolled.parent_path());

  const fs::path down = edited_scene("camera_down", [&](nlohmann::json& gltf) {
    for (nlohmann::json& node : gltf["nodes"])
      if (node.contains("camera"))
        set_rotation(node, glm::angleAxis(glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f)));
  });
  auto looking_down = DemoSession::create(device(), small_options(down.string()), 1, true);
  ASSERT_TRUE(looking_down) << looking_down.error().message;
  ASSERT_TRUE(frame(*looking_down.value()));
  const glm::mat4& view_proj = looking_down.value()->loop().packet().world.camera_view_proj;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(view_proj[c][r])) << "column " << c << " row " << r;
  const render::Camera& down_camera =
      looking_down.value()->loop().registry().get<render::Camera>(looking_down.value()->loop().scene().camera);
  EXPECT_LT(glm::normalize(down_camera.target - down_camera.position).y, -0.9999f) << "still straight down";
  fs::remove_all(down.parent_path());
}

// The file's light keeps its roll about its own axis until the player turns
// it: the first frame applies only what the controls changed (the controls
// hold yaw and pitch, which cannot say a roll).
TEST_F(DemoSessionTest, TheFilesLightKeepsItsRollUntilThePlayerTurnsIt) {
  const fs::path dir = fs::temp_directory_path() / ("penumbra_roll_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(PENUMBRA_CONTENT_DIR "/scene_10k.bin", dir / "scene_10k.bin", fs::copy_options::overwrite_existing);
  nlohmann::json gltf = nlohmann::json::parse(std::ifstream(PENUMBRA_CONTENT_DIR "/scene_10k.gltf"));
  for (nlohmann::json& node : gltf["nodes"]) {
    if (!node.contains("extras") || !node["extras"].contains("penumbra_area_light")) continue;
    const auto& r = node["rotation"];
    const glm::quat file(r[3].get<float>(), r[0].get<float>(), r[1].get<float>(), r[2].get<float>());
    const glm::quat rolled = file * glm::angleAxis(glm::radians(30.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    node["rotation"] = {rolled.x, rolled.y, rolled.z, rolled.w};
  }
  std::ofstream(dir / "scene.gltf") << gltf.dump();
  auto session = DemoSession::create(device(), small_options((dir / "scene.gltf").string()), 1, true);
  ASSERT_TRUE(session) << session.error().message;
  DemoSession& s = *session.value();
  const render::AreaLight& light = s.loop().registry().get<render::AreaLight>(s.loop().scene().light);
  const glm::vec3 authored_u = light.shape.axis_u();
  const glm::vec3 unrolled_u = (light_orientation(s.controls().light) * glm::vec3(1.0f, 0.0f, 0.0f));
  ASSERT_LT(glm::dot(authored_u, unrolled_u), 0.95f) << "the file's light is rolled away from what yaw and pitch give";
  ASSERT_TRUE(frame(s));
  ASSERT_TRUE(frame(s));
  EXPECT_GT(glm::dot(s.loop().packet().area.shape.axis_u(), authored_u), 0.9999f) << "the roll is kept";
  s.controls().light.yaw_degrees += 10.0f;  // the player turns it
  ASSERT_TRUE(frame(s));
  const glm::vec3 turned_u = s.loop().packet().area.shape.axis_u();
  EXPECT_GT(glm::dot(turned_u, light_orientation(s.controls().light) * glm::vec3(1.0f, 0.0f, 0.0f)), 0.9999f);
  fs::remove_all(dir);
}

// Requests past the device or the light's limits from the controls (the
// overlay and scripts write the same DemoControls) get one message naming the
// limit, and the previous state stays: more views than the resolves read, and
// a light position typed in as NaN.
TEST_F(DemoSessionTest, RequestsPastTheLimitsAreRefusedAndThePreviousStateStays) {
  auto session = DemoSession::create(device(), small_options(PENUMBRA_CONTENT_DIR "/scene_10k.gltf"), 1, true);
  ASSERT_TRUE(session) << session.error().message;
  DemoSession& s = *session.value();
  ASSERT_TRUE(frame(s));
  s.controls().views = PENUMBRA_MAX_LIGHT_VIEWS + 1;
  ASSERT_TRUE(frame(s));
  EXPECT_EQ(s.settings_error(), "views: " + std::to_string(PENUMBRA_MAX_LIGHT_VIEWS + 1) + " is outside 1.." +
                                   std::to_string(PENUMBRA_MAX_LIGHT_VIEWS))
      << "the settings table's range, checked by the request's system";
  EXPECT_EQ(s.controls().views, 4u) << "the controls show what is rendered";
  EXPECT_EQ(s.loop().packet().area.views.size(), 4u);

  // Any setting by name (a script's "set", the overlay's panel): applied, or
  // refused by the device's limit through the same request.
  const auto& settings = s.loop().registry().get<render::ShadowSettings>(s.loop().scene().light);
  s.controls().shadow_assignments = {"vir.density=2", "views=8"};
  ASSERT_TRUE(frame(s));
  EXPECT_EQ(settings.vir.density, 2.0f);
  EXPECT_EQ(s.controls().views, 8u) << "an assignment of what the controls show shows in them";
  EXPECT_EQ(s.loop().packet().area.views.size(), 8u);
  s.controls().shadow_assignments = {"vir.point_capacity=4294967295"};
  ASSERT_TRUE(frame(s));
  EXPECT_EQ(s.settings_error().rfind("vir: 4294967295 points per level: ", 0), 0u) << s.settings_error();
  EXPECT_EQ(settings.vir.point_capacity, render::VirSettings{}.point_capacity);

  const glm::vec3 centre = s.loop().packet().area.shape.center;
  s.controls().light.center.y = std::numeric_limits<float>::quiet_NaN();
  ASSERT_TRUE(frame(s));
  EXPECT_NE(s.settings_error().find("must be finite"), std::string::npos) << s.settings_error();
  EXPECT_EQ(s.loop().packet().area.shape.center, centre);
  EXPECT_EQ(s.controls().light.center, centre);
  ASSERT_TRUE(frame(s));  // and the next frame plays on
}

TEST_F(DemoSessionTest, ABadReloadKeepsThePreviousSceneAndAGoodOneReplacesIt) {
  const fs::path path = temp_copy_of_box();
  auto session = DemoSession::create(device(), small_options(path.string()), 1, true);
  ASSERT_TRUE(session) << session.error().message;
  DemoSession& s = *session.value();
  ASSERT_TRUE(frame(s));
  const size_t draws = s.loop().packet().draws.size();
  ASSERT_GT(draws, 0u);
  const auto now = fs::file_time_type::clock::now();

  // A truncated file: end_frame notices the change within half a second of
  // the demo clock, the error names the file, the previous scene plays on.
  { std::ofstream(path, std::ios::binary | std::ios::trunc) << "glTF truncated"; }
  fs::last_write_time(path, now + std::chrono::seconds(5));
  for (int i = 0; i < 40 && s.reload_error().empty(); ++i) ASSERT_TRUE(frame(s));
  EXPECT_NE(s.reload_error().find("scene.glb"), std::string::npos) << s.reload_error();
  EXPECT_EQ(s.reloads(), 0u);
  ASSERT_TRUE(frame(s));
  EXPECT_EQ(s.loop().packet().draws.size(), draws);

  // The file mended: it replaces the scene, the player's camera stays.
  fs::copy_file(kBox, path, fs::copy_options::overwrite_existing);
  fs::last_write_time(path, now + std::chrono::seconds(10));
  s.controls().camera.position = {0.5f, 0.5f, 4.0f};
  for (int i = 0; i < 40 && s.reloads() == 0; ++i) ASSERT_TRUE(frame(s));
  EXPECT_EQ(s.reloads(), 1u);
  EXPECT_TRUE(s.reload_error().empty());
  ASSERT_TRUE(frame(s));
  EXPECT_EQ(s.loop().packet().draws.size(), draws);
  EXPECT_EQ(s.loop().packet().world.camera_position, glm::vec3(0.5f, 0.5f, 4.0f));
  fs::remove_all(path.parent_path());
}

// The debug views through their keys: each replaces the shaded frame with
// its source, grey where the source is a depth or a visibility, on either
// shadow technique's maps.
TEST_F(DemoSessionTest, DebugViewsShowTheirSources) {
  DemoOptions options = small_options(PENUMBRA_CONTENT_DIR "/scene_10k.gltf");
  options.width = 96;
  options.height = 54;
  auto session = DemoSession::create(device(), options, 1, true);
  ASSERT_TRUE(session) << session.error().message;
  DemoSession& s = *session.value();
  const auto frame_pixels = [&](Key key) {
    press_key(s.controls(), key, false);
    EXPECT_TRUE(frame(s));
    return test_support::captured_pixels(s.loop());
  };
  struct Stats {
    size_t grey = 0, dark = 0, bright = 0, coloured = 0, pixels = 0;
    std::set<int> greys;  // distinct grey levels: a depth map shows a gradient
  };
  const auto stats_of = [](const std::vector<uint8_t>& rgba) {
    Stats st;
    for (size_t i = 0; i + 3 < rgba.size(); i += 4) {
      const int r = rgba[i], g = rgba[i + 1], b = rgba[i + 2];
      ++st.pixels;
      if (r == g && g == b) st.greys.insert(r);
      if (r == g && g == b) ++st.grey; else ++st.coloured;
      if (std::max({r, g, b}) < 40) ++st.dark;
      if (std::min({r, g, b}) > 200) ++st.bright;
    }
    return st;
  };
  const std::vector<uint8_t> shaded = frame_pixels(Key::F1);
  EXPECT_GT(stats_of(shaded).coloured, stats_of(shaded).pixels / 2);  // the sky and the characters

  const Stats visibility = stats_of(frame_pixels(Key::F2));
  EXPECT_EQ(visibility.grey, visibility.pixels);
  EXPECT_GT(visibility.bright, visibility.pixels / 10);  // lit ground
  EXPECT_GT(visibility.dark, 0u);                        // and shadow

  const Stats vir_map = stats_of(frame_pixels(Key::F5));
  EXPECT_EQ(vir_map.grey, vir_map.pixels);  // depth in grey, the frame around the square map dark grey
  EXPECT_GE(vir_map.greys.size(), 4u);  // nothing drawn, the frame around it, the ground, nearer objects

  const Stats points = stats_of(frame_pixels(Key::F3));
  EXPECT_GT(points.coloured, points.pixels / 10);  // depth-coloured points on black

  const Stats sampling = stats_of(frame_pixels(Key::F4));
  EXPECT_LT(sampling.grey, sampling.pixels);  // black, red and cyan texels
  EXPECT_NE(sampling.dark, 0u);

  press_key(s.controls(), Key::Num2, false);  // MVR: the rasterized D32F maps
  const Stats mvr_map = stats_of(frame_pixels(Key::F5));
  EXPECT_EQ(mvr_map.grey, mvr_map.pixels);
  EXPECT_GE(mvr_map.greys.size(), 4u);

  press_key(s.controls(), Key::Num4, false);  // off: no maps, no visibility, the shaded frame
  const Stats off = stats_of(frame_pixels(Key::F2));
  EXPECT_GT(off.coloured, off.pixels / 2);
}

}  // namespace
}  // namespace penumbra::game
