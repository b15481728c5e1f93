#pragma once
// One frame of the built-in scene, end to end, shared by the demo and the GPU
// tests: run the ECS schedule (spin → world matrices → extract), rebuild the
// frame graph from the frame packet (the Render phase), compile, execute on
// the Vulkan backend, and keep the plan and timings for the dumps.
#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "ecs/ecs.h"
#include "fg/frame_graph.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/commands.h"
#include "gpu/device.h"
#include "render/builtin_scene.h"
#include "render/renderer.h"

namespace penumbra::render {

struct FrameLoopOptions {
  uint32_t width = 960;
  uint32_t height = 540;
  bool shadows = true;
  uint32_t frames_in_flight = 1;  // 1: each frame's GPU times belong to that frame exactly
  fg_vulkan::TimingMode timing = fg_vulkan::TimingMode::Auto;
  double fixed_dt_s = 1.0 / 60.0;  // animation time step: the same frame index gives the same image
};

class FrameLoop {
 public:
  static Result<std::unique_ptr<FrameLoop>> create(Device& device, const FrameLoopOptions& options);
  ~FrameLoop();

  // Renders the next frame into the readback buffer (headless).
  Status render_offscreen();
  // Renders the next frame into `target` (an acquired swapchain image),
  // waiting for and signalling the given semaphores.
  Status render_to(const Image& target, std::vector<SemaphoreSubmit> waits, std::vector<SemaphoreSubmit> signals);
  // Waits for the GPU, then the RGBA8 pixels of the last offscreen frame.
  std::vector<uint8_t> read_pixels();

  void set_shadows(bool enabled);
  void set_size(uint32_t width, uint32_t height);
  uint32_t width() const { return options_.width; }
  uint32_t height() const { return options_.height; }
  uint64_t frames_rendered() const { return frame_; }

  ecs::Registry& registry() { return registry_; }
  ecs::Schedule& schedule() { return schedule_; }
  const BuiltinSceneEntities& scene() const { return scene_; }
  const FramePacket& packet() const;
  Renderer& renderer() { return *renderer_; }
  fg::FrameGraph& graph() { return graph_; }
  fg_vulkan::VulkanBackend& backend() { return *backend_; }
  // The text plan and Graphviz of the last compiled frame.
  std::string plan_text() const;
  std::string plan_dot() const;

 private:
  FrameLoop(Device& device, const FrameLoopOptions& options) : device_(device), options_(options) {}
  Status render(const FrameOutput& output, std::vector<SemaphoreSubmit> waits, std::vector<SemaphoreSubmit> signals);

  Device& device_;
  FrameLoopOptions options_;
  ecs::Registry registry_;
  ecs::Schedule schedule_;
  BuiltinSceneEntities scene_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<fg_vulkan::VulkanBackend> backend_;
  fg::FrameGraph graph_;
  uint64_t frame_ = 0;
  uint32_t last_slot_ = 0;
};

}  // namespace penumbra::render
