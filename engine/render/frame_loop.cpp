#include "render/frame_loop.h"

#include "fg/plan_dump.h"
#include "render/components.h"
#include "render/systems.h"

namespace penumbra::render {

Result<std::unique_ptr<FrameLoop>> FrameLoop::create(Device& device, const FrameLoopOptions& options) {
  std::unique_ptr<FrameLoop> loop(new FrameLoop(device, options));
  auto renderer = Renderer::create(device, builtin_meshes(), options.frames_in_flight);
  if (!renderer) return renderer.error();
  loop->renderer_ = std::move(renderer).value();
  loop->backend_ = std::make_unique<fg_vulkan::VulkanBackend>(
      device, fg_vulkan::BackendOptions{.frames_in_flight = options.frames_in_flight, .timing = options.timing});
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  loop->scene_ = create_builtin_scene(loop->registry_, aspect);
  register_render_systems(loop->schedule_);
  if (std::vector<std::string> problems = loop->schedule_.validate(); !problems.empty())
    return Error{"render schedule: " + problems.front()};
  loop->set_shadows(options.shadows);
  return loop;
}

FrameLoop::~FrameLoop() {
  if (backend_) {
    backend_->wait_all();
    graph_.release_transients(*backend_);
  }
}

void FrameLoop::set_shadows(bool enabled) {
  options_.shadows = enabled;
  registry_.get<DirectionalLight>(scene_.light).casts_shadow = enabled;
}

void FrameLoop::set_size(uint32_t width, uint32_t height) {
  options_.width = width;
  options_.height = height;
  registry_.get<Camera>(scene_.camera).aspect = static_cast<float>(width) / static_cast<float>(height);
}

const FramePacket& FrameLoop::packet() const { return registry_.get<FramePacket>(scene_.frame); }

Status FrameLoop::render_offscreen() {
  FrameOutput output{options_.width, options_.height, nullptr, true};
  return render(output, {}, {});
}

Status FrameLoop::render_to(const Image& target, std::vector<SemaphoreSubmit> waits,
                            std::vector<SemaphoreSubmit> signals) {
  FrameOutput output{options_.width, options_.height, &target, false};
  return render(output, std::move(waits), std::move(signals));
}

Status FrameLoop::render(const FrameOutput& output, std::vector<SemaphoreSubmit> waits,
                         std::vector<SemaphoreSubmit> signals) {
  const uint32_t slot = backend_->acquire_frame_slot(frame_);
  const ecs::FrameContext context{frame_, static_cast<double>(frame_) * options_.fixed_dt_s,
                                  static_cast<float>(options_.fixed_dt_s)};
  schedule_.run(registry_, context);

  graph_.reset();
  renderer_->add_passes(graph_, packet(), slot, output);
  if (Status compiled = graph_.compile(); !compiled) return compiled;
  backend_->set_frame_semaphores(std::move(waits), std::move(signals));
  graph_.execute(*backend_);
  last_slot_ = slot;
  ++frame_;
  return Ok{};
}

std::vector<uint8_t> FrameLoop::read_pixels() {
  backend_->wait_all();
  return renderer_->readback_pixels(last_slot_, options_.width, options_.height);
}

std::string FrameLoop::plan_text() const { return fg::plan_text(graph_); }
std::string FrameLoop::plan_dot() const { return fg::plan_dot(graph_); }

}  // namespace penumbra::render
