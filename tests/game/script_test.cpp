#include "game/script.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace penumbra::game {
namespace {

TEST(Script, ParsesEveryEventAndSortsByTime) {
  const auto script = parse_script(
      "# a tour\n"
      "1.0 technique mvr\n"
      "0.0 camera 1 2 3 90 -45   # pose\n"
      "\n"
      "0.5 hold shift+W 0.25\n"
      "0.5 press shift+V\n"
      "0.6 look 10 -5\n"
      "0.7 light 0 6 1\n"
      "0.8 views 8\n0.8 res 256\n0.8 lod 1\n"
      "2.0 screenshot out.png\n"
      "3.0 quit\n",
      "tour.txt");
  ASSERT_TRUE(script) << script.error().message;
  const std::vector<ScriptEvent>& e = script.value().events;
  ASSERT_EQ(e.size(), 11u);
  EXPECT_EQ(e[0].type, ScriptEvent::Type::Camera);
  EXPECT_FLOAT_EQ(e[0].values[3], 90.0f);
  EXPECT_EQ(e[1].type, ScriptEvent::Type::Hold);
  EXPECT_EQ(e[1].key, Key::W);
  EXPECT_TRUE(e[1].shift);
  EXPECT_EQ(e[2].type, ScriptEvent::Type::Press);
  EXPECT_EQ(e[2].key, Key::V);
  EXPECT_EQ(e[8].type, ScriptEvent::Type::Technique);  // 1.0 s sorts after the 0.8 s events
  EXPECT_EQ(e[8].technique, render::ShadowTechnique::Mvr);
  EXPECT_EQ(e[9].path, "out.png");
  EXPECT_EQ(e[10].type, ScriptEvent::Type::Quit);
}

// "set" takes any shadow setting of the settings table; the player queues it
// for apply_controls, and the script's text gives it back.
TEST(Script, SetQueuesAShadowSettingAndRoundTrips) {
  const auto script = parse_script("0.5 set vir.density 2\n0.5 set culling_typo_free 1\n", "tour.txt");
  ASSERT_FALSE(script) << "an unknown setting stops the script";
  const auto good = parse_script("0.5 set vir.density 2\n0.6 set technique pcss\n", "tour.txt");
  ASSERT_TRUE(good) << good.error().message;
  ASSERT_EQ(good.value().events.size(), 2u);
  EXPECT_EQ(good.value().events[0].type, ScriptEvent::Type::Set);
  EXPECT_EQ(good.value().events[0].path, "vir.density=2");
  ScriptPlayer player(good.value());
  DemoControls controls;
  InputState input;
  player.advance(0.55, controls, input);
  EXPECT_EQ(controls.shadow_assignments, std::vector<std::string>{"vir.density=2"});
  const auto again = parse_script(script_text(good.value()), "again.txt");
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again.value().events[1].path, "technique=pcss");
}

TEST(Script, ErrorsNameTheFileAndLine) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"0 press X9\n", "tour.txt:1: unknown key 'X9'"},
      {"\n0 jump\n", "tour.txt:2: unknown event 'jump'"},
      {"soon press W\n", "tour.txt:1: expected a time in seconds"},
      {"-1 quit\n", "tour.txt:1: the time must be a non-negative number of seconds"},
      {"0 camera 1 2\n", "tour.txt:1: camera needs x y z yaw pitch"},
      {"0 hold W\n", "tour.txt:1: hold needs a key and a duration in seconds"},
      {"0 views 0\n", "tour.txt:1: views needs a count from 1 to 16384"},
      {"0 quit now\n", "tour.txt:1: unexpected 'now' after the quit event"},
      {"0 technique lasers\n", "tour.txt:1: "},
      {"0 set vir.density\n", "tour.txt:1: set needs a shadow setting and a value"},
      {"0 set vir.densty 2\n", "tour.txt:1: unknown shadow setting \"vir.densty\""},
      {"0 set vir.density 99\n", "tour.txt:1: vir.density: 99 is outside 0.05..16"},
  };
  for (const auto& c : cases) {
    const auto script = parse_script(c.text, "tour.txt");
    ASSERT_FALSE(script) << c.text;
    EXPECT_EQ(script.error().message.rfind(c.message, 0), 0u) << script.error().message;
  }
  EXPECT_FALSE(load_script("/nonexistent/tour.txt"));
}

TEST(Script, PlayerHoldsKeysForTheirDurationAndAppliesPresses) {
  auto script = parse_script("0.1 hold W 0.2\n0.15 press 2\n0.2 look 30 0\n0.4 screenshot a.png\n0.5 quit\n", "t");
  ASSERT_TRUE(script);
  ScriptPlayer player(script.value());
  DemoControls controls;
  InputState input;
  player.advance(0.0, controls, input);
  EXPECT_FALSE(input.held_key(Key::W));
  player.advance(0.1, controls, input);
  EXPECT_TRUE(input.held_key(Key::W));
  player.advance(0.2, controls, input);
  EXPECT_EQ(controls.technique, render::ShadowTechnique::Mvr);
  EXPECT_TRUE(input.look);
  EXPECT_FLOAT_EQ(input.mouse_delta.x, 30.0f);
  player.advance(0.25, controls, input);
  EXPECT_FALSE(input.look);  // a look event turns the camera once
  EXPECT_TRUE(input.held_key(Key::W));
  player.advance(0.3, controls, input);
  EXPECT_FALSE(input.held_key(Key::W));  // held from 0.1 for 0.2 s
  player.advance(0.4, controls, input);
  EXPECT_TRUE(controls.screenshot_requested);
  EXPECT_EQ(controls.screenshot_path, "a.png");
  EXPECT_FALSE(player.finished());
  player.advance(0.5, controls, input);
  EXPECT_TRUE(controls.quit_requested);
  EXPECT_TRUE(player.finished());
}

// The soak's play: two passes of the same events, each starting from the
// given controls, the second half a second run of the first.
TEST(Script, SoakScriptPlaysTheSameRandomPassTwiceFromTheStart) {
  DemoControls start;
  start.camera.position = {1.0f, 2.0f, 3.0f};
  start.views = 12;
  start.resolution = 384;
  start.technique = render::ShadowTechnique::Pcss;
  const Script soak = soak_script(3, 20.0, start);
  ASSERT_GT(soak.events.size(), 40u);
  ASSERT_EQ(soak.events.size() % 2, 0u);
  const size_t half = soak.events.size() / 2;
  for (size_t i = 0; i < half; ++i) {
    const ScriptEvent &a = soak.events[i], &b = soak.events[half + i];
    EXPECT_NEAR(b.time_s, a.time_s + 10.0, 1e-9) << i;
    EXPECT_EQ(a.type, b.type) << i;
    EXPECT_EQ(a.key, b.key) << i;
    EXPECT_LT(a.time_s, 10.0) << i;
  }
  // Each pass begins by putting the controls back.
  DemoControls controls;
  InputState input;
  ScriptPlayer player(soak);
  player.advance(10.0, controls, input);
  EXPECT_EQ(controls.camera.position, start.camera.position);
  EXPECT_EQ(controls.views, 12u);
  EXPECT_EQ(controls.resolution, 384u);
  EXPECT_EQ(controls.technique, render::ShadowTechnique::Pcss);
}

// With a frame size the random play resizes (the windowed soak's resizes) to
// half, three quarters, all or five quarters of it; the soak puts the size
// back at each pass's start; "resize" reads and writes as a script line.
TEST(Script, RandomPlayResizesAroundTheFrameSizeAndTheSoakPutsItBack) {
  const glm::uvec2 size(480, 270);
  const Script play = random_script(7, 120.0, size);
  size_t resizes = 0;
  for (const ScriptEvent& e : play.events) {
    if (e.type != ScriptEvent::Type::Resize) continue;
    ++resizes;
    EXPECT_GE(e.values[0], 240.0f);
    EXPECT_LE(e.values[0], 600.0f);
    EXPECT_NEAR(e.values[0] / e.values[1], 480.0f / 270.0f, 0.02f);
  }
  EXPECT_GT(resizes, 3u);
  const Script unsized = random_script(7, 120.0);
  EXPECT_EQ(std::count_if(unsized.events.begin(), unsized.events.end(),
                          [](const ScriptEvent& e) { return e.type == ScriptEvent::Type::Resize; }),
            0) << "without a size, no resizes";
  DemoControls controls;
  InputState input;
  ScriptPlayer player(soak_script(7, 20.0, DemoControls{}, size));
  player.advance(10.0, controls, input);
  ASSERT_TRUE(controls.resize_request.has_value());
  EXPECT_EQ(*controls.resize_request, size);
  const auto parsed = parse_script("0.5 resize 320 180\n", "resize.txt");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(script_text(parsed.value()), "# resize.txt\n0.5000 resize 320 180\n");
  const auto bad = parse_script("0.5 resize 8 180\n", "resize.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "resize.txt:1: resize needs a width and a height from 16 to 8192");
}

TEST(Script, RandomScriptIsDeterministicAndRoundTrips) {
  const Script a = random_script(7, 30.0);
  const Script b = random_script(7, 30.0);
  ASSERT_GT(a.events.size(), 50u);
  EXPECT_EQ(script_text(a), script_text(b));
  EXPECT_NE(script_text(a), script_text(random_script(8, 30.0)));
  const auto parsed = parse_script(script_text(a), "random");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(script_text(parsed.value()).substr(script_text(parsed.value()).find('\n')),
            script_text(a).substr(script_text(a).find('\n')));
}

}  // namespace
}  // namespace penumbra::game
