#include "game/session.h"

#include <system_error>

#include "core/log.h"
#include "game/demo_common.h"
#include "gpu/readback.h"

namespace penumbra::game {
namespace {

constexpr double kReloadCheckInterval_s = 0.5;
// The demo clock (scripts, reload checks) ticks with the loop's animation step.
const double kClockStep_s = render::FrameLoopOptions{}.fixed_dt_s;
constexpr float kMaxWindowStep_s = 0.1f;  // a hitch does not fling the camera across the scene
// Reading VIR's counters waits for the GPU: the overlay refreshes them this often.
constexpr uint64_t kPointStatsEveryFrames = 15;
constexpr double kSettingsErrorShown_s = 5.0;  // a refused V or R stays on the overlay this long

}  // namespace

Result<std::unique_ptr<DemoSession>> DemoSession::create(Device& device, const DemoOptions& options,
                                                         uint32_t frames_in_flight, bool offscreen) {
  std::unique_ptr<DemoSession> session(new DemoSession(device, options, frames_in_flight, offscreen));
  auto loop = render::FrameLoop::create(device, loop_options(options, frames_in_flight));
  if (!loop) return loop.error();
  session->loop_ = std::move(loop).value();
  session->controls_ = controls_from_loop(*session->loop_);
  // What the loop holds counts as applied: the first frame changes only what
  // the controls change (the file's light keeps its roll about its axis).
  session->applied_ = session->controls_;
  if (options.lod) session->controls_.lod = *options.lod;
  if (!options.script_path.empty()) {
    auto script = load_script(options.script_path);
    if (!script) return script.error();
    session->script_.emplace(std::move(script).value());
    session->quit_at_end_ = !options.frames;
  } else if (options.random_input_seed) {
    // An hour of play unless --frames says how long (the run ends there), in
    // two passes of the same play from the state the demo started in.
    const double seconds = options.frames ? static_cast<double>(*options.frames) * kClockStep_s : 3600.0;
    session->script_.emplace(soak_script(*options.random_input_seed, seconds, session->controls_,
                                         glm::uvec2(options.width, options.height)));
    session->start_controls_ = session->controls_;
    if (options.frames) session->soak_restart_frame_ = *options.frames / 2;
    session->quit_at_end_ = !options.frames;
  }
  session->scene_time_ = session->scene_time();
  return session;
}

double DemoSession::clock_s() const { return static_cast<double>(frames_) * kClockStep_s; }

std::optional<std::filesystem::file_time_type> DemoSession::scene_time() const {
  if (options_.scene_path.empty() || options_.scene_path == "builtin") return std::nullopt;
  std::error_code error;
  const auto time = std::filesystem::last_write_time(options_.scene_path, error);
  if (error) return std::nullopt;
  return time;
}

Status DemoSession::attach_overlay(GLFWwindow* window, VkFormat color_format) {
  OverlayOptions options;
  options.color_format = color_format;
  options.window = window;
  options.frames_in_flight = frames_in_flight_;
  options.display_size = {loop_->width(), loop_->height()};
  auto overlay = Overlay::create(device_, options);
  if (!overlay) return overlay.error();
  overlay_ = std::move(overlay).value();
  loop_->set_overlay(overlay_->recorder());
  return Ok{};
}

OverlayModel DemoSession::overlay_model() {
  const bool vir = loop_->packet().area_light && loop_->packet().area.technique == render::ShadowTechnique::Vir;
  if (vir && frames_ % kPointStatsEveryFrames == 0) point_stats_ = loop_->point_stats();
  std::string errors = reload_error_;
  if (!settings_error_.empty()) errors += (errors.empty() ? "" : "\n") + settings_error_;
  OverlayModel model = make_overlay_model({loop_->graph().last_timings(), loop_->graph().pool(), frame_history_.ms(),
                                           vir ? &point_stats_ : nullptr, device_.validation_error_count(), errors,
                                           vir ? &loop_->area_shadows().hybrid_plan() : nullptr});
  if (const auto* settings = loop_->registry().try_get<render::ShadowSettings>(loop_->scene().light))
    model.shadow_settings = *settings;
  return model;
}

void DemoSession::begin_frame(const InputState* window_input, float dt_s) {
  const auto now = std::chrono::steady_clock::now();
  if (last_frame_start_) frame_history_.add(std::chrono::duration<double, std::milli>(now - *last_frame_start_).count());
  last_frame_start_ = now;
  // The soak's second pass starts from every control as the run began (the
  // script's own reset covers camera, light, technique, V and R only).
  if (soak_restart_frame_ && frames_ == *soak_restart_frame_) controls_ = start_controls_;
  if (script_) {
    script_->advance(clock_s(), controls_, input_);
    dt_s = static_cast<float>(kClockStep_s);
  } else if (window_input) {
    input_ = *window_input;
    if (overlay_ && overlay_->wants_mouse()) input_.look = false;  // dragging a widget, not the view
    if (overlay_ && overlay_->wants_keyboard()) input_.held.fill(false);
    dt_s = std::min(dt_s, kMaxWindowStep_s);
  } else {
    input_ = InputState{};
  }
  update_fly_camera(controls_.camera, input_, dt_s);
  update_light(controls_.light, input_, dt_s);
  if (overlay_) overlay_->build(overlay_model(), controls_);
  if (Status applied = apply_controls(controls_, applied_, *loop_); !applied) {
    settings_error_ = applied.error().message;
    settings_error_until_s_ = clock_s() + kSettingsErrorShown_s;
    PENUMBRA_WARN("%s", settings_error_.c_str());
  } else if (clock_s() >= settings_error_until_s_) {
    settings_error_.clear();
  }
  applied_ = controls_;
}

Status DemoSession::end_frame(const fg::FrameTimings& timings) {
  ++frames_;
  // A settings request this frame refused (the system logged it): shown, and
  // the controls back on what is rendered.
  if (std::optional<std::string> refused = take_refused_settings(controls_, *loop_)) {
    settings_error_ = *refused;
    settings_error_until_s_ = clock_s() + kSettingsErrorShown_s;
    applied_ = controls_;
  }
  if (trace_frames_left_ > 0) {
    trace_.add_frame(timings);
    if (--trace_frames_left_ == 0) {
      const std::string path = "penumbra_trace_" + std::to_string(++traces_) + ".json";
      if (Status written = trace_.write_file(path); !written) return written;
      PENUMBRA_INFO("wrote a trace of %u frames to %s", kTraceFrames, path.c_str());
      trace_ = fg::TraceWriter{};
    }
  }
  if (controls_.trace_frames_requested > 0) {
    trace_frames_left_ = controls_.trace_frames_requested;
    controls_.trace_frames_requested = 0;
  }
  if (controls_.screenshot_requested) {
    controls_.screenshot_requested = false;
    if (Status written = write_screenshot(); !written) return written;
  }
  if (clock_s() >= next_reload_check_s_) {
    next_reload_check_s_ = clock_s() + kReloadCheckInterval_s;
    const auto time = scene_time();
    if (time && time != scene_time_) {
      scene_time_ = time;
      if (Status reloaded = reload_scene(); !reloaded) {
        reload_error_ = reloaded.error().message;
        PENUMBRA_ERROR("reload failed, the previous scene stays: %s", reload_error_.c_str());
      }
    }
  }
  return Ok{};
}

Status DemoSession::write_screenshot() {
  std::string path = controls_.screenshot_path;
  controls_.screenshot_path.clear();
  if (path.empty()) path = "penumbra_screenshot_" + std::to_string(screenshots_ + 1) + ".png";
  // A windowed frame went to the swapchain: draw the same state once more
  // offscreen (the clock stands still, so it is the same image).
  if (!offscreen_) {
    if (overlay_) loop_->set_overlay({});
    const Status drawn = loop_->render_offscreen();
    if (overlay_) loop_->set_overlay(overlay_->recorder());
    if (!drawn) return drawn;
  }
  const Result<render::Capture> color = loop_->capture("color");
  if (!color) return color.error();
  if (Status written = write_png(path, color.value().desc.width, color.value().desc.height, color.value().bytes);
      !written) {
    return written;
  }
  ++screenshots_;
  PENUMBRA_INFO("wrote screenshot %s", path.c_str());
  return Ok{};
}

Status DemoSession::reload_scene() {
  loop_->backend().wait_all();
  render::FrameLoopOptions options = loop_options(options_, frames_in_flight_);
  options.width = loop_->width();
  options.height = loop_->height();
  auto loop = render::FrameLoop::create(device_, options);
  if (!loop) return loop.error();
  // The new file's light and settings; the player's camera and animation choices.
  const FlyCamera camera = controls_.camera;
  const bool paused = controls_.animation_paused;
  const float speed = controls_.animation_speed;
  if (overlay_) loop_->set_overlay({});
  loop_ = std::move(loop).value();
  if (overlay_) loop_->set_overlay(overlay_->recorder());
  controls_ = controls_from_loop(*loop_);
  controls_.camera = camera;
  controls_.animation_paused = paused;
  controls_.animation_speed = speed;
  applied_ = controls_from_loop(*loop_);  // the new file's light keeps its roll
  reload_error_.clear();
  ++reloads_;
  PENUMBRA_INFO("reloaded %s", options_.scene_path.c_str());
  return Ok{};
}

}  // namespace penumbra::game
