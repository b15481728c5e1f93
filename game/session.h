#pragma once
// One play session, headless or windowed: the frame loop, the player's
// controls, the script being replayed, and the per-frame chores around a
// frame (screenshots, trace captures, reloading the scene file when it
// changes on disk). headless.cpp and windowed.cpp only add where the frame
// goes and where the input comes from.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>
#include <string>

#include "core/result.h"
#include "fg/trace.h"
#include "game/controls.h"
#include "game/overlay.h"
#include "game/options.h"
#include "game/script.h"
#include "gpu/device.h"
#include "frame/frame_loop.h"

namespace penumbra::game {

class DemoSession {
 public:
  // `offscreen`: every frame is rendered offscreen (headless), so a
  // screenshot is the frame just drawn.
  static Result<std::unique_ptr<DemoSession>> create(Device& device, const DemoOptions& options,
                                                     uint32_t frames_in_flight, bool offscreen);

  // Before rendering a frame: replays the script (or takes `window_input`),
  // moves the camera and light by held keys over `dt_s`, applies the
  // controls. With a script the clock is the loop's fixed step.
  void begin_frame(const InputState* window_input, float dt_s);
  // After the frame: screenshot and trace requests, and every half second
  // of the demo clock a look at the scene file's modification time.
  Status end_frame(const fg::FrameTimings& timings);

  render::FrameLoop& loop() { return *loop_; }
  DemoControls& controls() { return controls_; }
  // A script's resize, once: the caller resizes the window or the offscreen frame.
  std::optional<glm::uvec2> take_resize_request() { return std::exchange(controls_.resize_request, std::nullopt); }
  bool quit_requested() const { return controls_.quit_requested || (script_ && script_->finished() && quit_at_end_); }
  // The last reload's error (the previous scene stays); empty after a good reload.
  const std::string& reload_error() const { return reload_error_; }
  // The last shadow-settings change the device refused.
  const std::string& settings_error() const { return settings_error_; }
  uint32_t screenshots_written() const { return screenshots_; }
  // Writes the current frame's state to `path` as a PNG (a windowed run's
  // --capture at its end: drawn once more offscreen, without the overlay).
  Status capture(const std::string& path) {
    controls_.screenshot_path = path;
    return write_screenshot();
  }
  uint32_t reloads() const { return reloads_; }  // successful ones
  // Loads the scene file again now (the authoring loop calls it on a change).
  Status reload_scene();
  // The ImGui overlay over every frame drawn into images of `color_format`
  // (the swapchain's, or the offscreen colour); `window` gives it input.
  // Windowed screenshots are drawn offscreen in another format: without it.
  Status attach_overlay(GLFWwindow* window, VkFormat color_format);
  Overlay* overlay() { return overlay_.get(); }

 private:
  DemoSession(Device& device, const DemoOptions& options, uint32_t frames_in_flight, bool offscreen)
      : device_(device), options_(options), frames_in_flight_(frames_in_flight), offscreen_(offscreen) {}
  double clock_s() const;
  Status write_screenshot();
  std::optional<std::filesystem::file_time_type> scene_time() const;

  OverlayModel overlay_model();

  Device& device_;
  DemoOptions options_;
  uint32_t frames_in_flight_;
  bool offscreen_;
  std::unique_ptr<Overlay> overlay_;  // declared before the loop: the loop, which calls it, goes first
  FrameTimeHistory frame_history_;
  std::optional<std::chrono::steady_clock::time_point> last_frame_start_;
  points::PointStats point_stats_;
  std::unique_ptr<render::FrameLoop> loop_;
  DemoControls controls_;
  std::optional<DemoControls> applied_;
  std::optional<ScriptPlayer> script_;
  bool quit_at_end_ = false;
  // --random-input: at this frame every control goes back to how the run
  // began, for the second pass of the same play (soak_script).
  std::optional<uint64_t> soak_restart_frame_;
  DemoControls start_controls_;
  InputState input_;
  std::string reload_error_;
  std::string settings_error_;
  double settings_error_until_s_ = 0.0;
  std::optional<std::filesystem::file_time_type> scene_time_;
  double next_reload_check_s_ = 0.0;
  uint64_t frames_ = 0;
  uint32_t screenshots_ = 0;
  uint32_t reloads_ = 0;
  uint32_t trace_frames_left_ = 0;
  uint32_t traces_ = 0;
  fg::TraceWriter trace_;
};

}  // namespace penumbra::game
