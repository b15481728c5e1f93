#pragma once
// One frame, end to end, shared by the demo and the GPU tests: run the ECS
// schedule (animate → hierarchy → skin palettes, spin → world matrices →
// extract → the Render phase, whose systems rebuild the frame graph from the
// frame packet: frame/render_systems.h), compile, execute on the Vulkan
// backend, and keep the plan and timings for the dumps.
//
// The scene is a glTF file (FrameLoopOptions::scene_path: every node drawn,
// skinned and morphed meshes through GpuSkinning, the file's clips playing as
// default_clips chooses) or, without one, the built-in scene made in code.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/result.h"
#include "ecs/ecs.h"
#include "fg/frame_graph.h"
#include "fg_vulkan/vulkan_backend.h"
#include "frame/frame_capture.h"
#include "gpu/commands.h"
#include "gpu/device.h"
#include "shadows/area_shadows.h"
#include "render/builtin_scene.h"
#include "render/gpu_skinning.h"
#include "scene/asset.h"
#include "render/renderer.h"

namespace penumbra::render {

struct FrameLoopOptions {
  uint32_t width = 960;
  uint32_t height = 540;
  bool shadows = true;
  uint32_t frames_in_flight = 1;  // 1: each frame's GPU times belong to that frame exactly
  fg_vulkan::TimingMode timing = fg_vulkan::TimingMode::Auto;
  double fixed_dt_s = 1.0 / 60.0;  // animation time step: the same frame index gives the same image
  std::string scene_path;          // glTF to load; empty: the built-in scene (or scene_asset)
  // An asset made in code (tests, tools); used when scene_path is empty.
  std::shared_ptr<const scene::Asset> scene_asset;
  // Replace the area light's shadow settings from the file (glTF scenes only):
  // all of them, or the technique, V and R alone.
  std::optional<ShadowSettings> shadow_settings;
  std::optional<ShadowTechnique> shadow_technique;
  std::optional<uint32_t> shadow_views;
  std::optional<uint32_t> shadow_resolution;
  std::optional<uint32_t> vir_sampling_view;  // VirSettings::sampling_view
  std::optional<bool> vir_hybrid;             // VirSettings::hybrid
  std::optional<points::HybridCosts> vir_costs;  // VirSettings::costs (points/hybrid/hybrid_costs.h: a device's fitted file)
  // "name=value" assignments through the settings table
  // (render/shadow_settings_schema.h), after everything above.
  std::vector<std::string> shadow_assignments;
  // Threads for the schedule's parallel systems (ecs::Schedule::set_threads).
  uint32_t schedule_threads = 1;
  // Images every frame copies for FrameLoop::capture beside the offscreen
  // colour (frame/frame_capture.h: "visibility", "shadow_maps", "sampling_view").
  std::vector<std::string> captures;
};

// The entities every scene has, whatever made it.
struct SceneEntities {
  ecs::Entity camera;
  ecs::Entity light;
  ecs::Entity frame;           // holds the FramePacket
  ecs::Entity asset;           // the glTF instance (AssetInstance, AssetDraws); null for the built-in scene
};

class FrameLoop {
 public:
  static Result<std::unique_ptr<FrameLoop>> create(Device& device, const FrameLoopOptions& options);
  ~FrameLoop();

  // Renders the next frame offscreen (headless), for its captures.
  Status render_offscreen();
  // Renders the next frame into `target` (an acquired swapchain image),
  // waiting for and signalling the given semaphores.
  Status render_to(const Image& target, std::vector<SemaphoreSubmit> waits, std::vector<SemaphoreSubmit> signals);
  // Waits for the GPU, then what the last frame copied under `name`
  // (frame/frame_capture.h: "color" of every offscreen frame, and what
  // FrameLoopOptions::captures or set_capture asked for); an error says why
  // there is none.
  Result<Capture> capture(std::string_view name);
  // Whether following frames copy `name`; an unknown name is an error.
  Status set_capture(std::string_view name, bool wanted = true) { return captures_->set_wanted(name, wanted); }
  // Waits, then VIR's point counts as of the last frame.
  const points::PointStats& point_stats();

  // Off and back on (the area light's technique returns to what it was).
  void set_shadows(bool enabled);
  // The area light's shadow settings (glTF scenes), now; an error names the
  // range (render/shadow_settings_schema.h) or device limit they break.
  Status set_shadow_settings(const ShadowSettings& settings);
  Status check_shadow_settings(const ShadowSettings& settings) const;
  // The game's way: a request the next frame's apply_shadow_settings_requests
  // system applies or refuses; the refusal, naming the limit, is taken here
  // once that frame has run. Error only when the light has no settings.
  Status request_shadow_settings(const ShadowSettings& settings);
  std::optional<ShadowSettingsRefusal> take_shadow_settings_refusal();
  void set_size(uint32_t width, uint32_t height);
  // Every following frame ends with an "overlay" pass calling `overlay`
  // (FrameOutput::overlay); an empty one removes the pass. Clear it before
  // whatever it calls is destroyed.
  void set_overlay(OverlayRecorder overlay) { overlay_ = std::move(overlay); }
  // What the frames show instead of the shaded image (Renderer::set_debug_view).
  void set_debug_view(DebugView view, uint32_t layer) { renderer_->set_debug_view(view, layer); }
  uint32_t width() const { return options_.width; }
  uint32_t height() const { return options_.height; }
  uint64_t frames_rendered() const { return frame_; }

  ecs::Registry& registry() { return registry_; }
  ecs::Schedule& schedule() { return schedule_; }
  const SceneEntities& scene() const { return scene_; }
  // The loaded glTF, or null for the built-in scene.
  const scene::Asset* asset() const { return asset_.get(); }
  const FramePacket& packet() const;
  Renderer& renderer() { return *renderer_; }
  // The area light's shadows: VIR's point sets (stats, points), the hybrid's plan, the techniques' passes.
  AreaShadows& area_shadows() { return *area_shadows_; }
  fg::FrameGraph& graph() { return graph_; }
  fg_vulkan::VulkanBackend& backend() { return *backend_; }
  // The text plan and Graphviz of the last compiled frame.
  std::string plan_text() const;
  std::string plan_dot() const;
  // The schedule of the last frame with the passes each system added
  // (render::describe_frame_schedule).
  std::string schedule_text() const;

 private:
  FrameLoop(Device& device, const FrameLoopOptions& options) : device_(device), options_(options) {}
  Status render(const FrameOutput& output, std::vector<SemaphoreSubmit> waits, std::vector<SemaphoreSubmit> signals);
  Status load_asset_scene();
  Status create_area_shadows();

  Device& device_;
  FrameLoopOptions options_;
  ecs::Registry registry_;
  ecs::Schedule schedule_;
  SceneEntities scene_;
  std::shared_ptr<const scene::Asset> asset_;
  std::unique_ptr<GpuSkinning> skinning_;  // only for a glTF scene
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<AreaShadows> area_shadows_;  // after renderer_: it draws with the renderer's layout
  std::unique_ptr<fg_vulkan::VulkanBackend> backend_;
  std::unique_ptr<FrameCaptures> captures_;
  fg::FrameGraph graph_;
  uint64_t frame_ = 0;
  std::optional<ShadowTechnique> technique_before_off_;  // set while set_shadows(false) holds it off
  uint32_t last_slot_ = 0;
  OverlayRecorder overlay_;
};

}  // namespace penumbra::render
