#include "frame/frame_loop.h"

#include "anim/animation_systems.h"
#include "core/log.h"
#include "fg/plan_dump.h"
#include "render/asset_scene.h"
#include "render/components.h"
#include "frame/render_systems.h"
#include "render/shadow_settings_schema.h"
#include "render/skinning_system.h"
#include "render/systems.h"
#include "render/view_math.h"
#include "scene/gltf_loader.h"

namespace penumbra::render {

Result<std::unique_ptr<FrameLoop>> FrameLoop::create(Device& device, const FrameLoopOptions& options) {
  std::unique_ptr<FrameLoop> loop(new FrameLoop(device, options));
  loop->backend_ = std::make_unique<fg_vulkan::VulkanBackend>(
      device, fg_vulkan::BackendOptions{.frames_in_flight = options.frames_in_flight, .timing = options.timing});
  loop->captures_ = std::make_unique<FrameCaptures>(device, options.frames_in_flight);
  // An offscreen frame ends in its colour's copy: that sink is what keeps its passes.
  (void)loop->captures_->set_wanted("color", true);
  for (std::string_view name : options.captures)
    if (Status wanted = loop->captures_->set_wanted(name, true); !wanted) return wanted.error();
  if (options.scene_path.empty() && !options.scene_asset) {
    auto renderer = Renderer::create(device, builtin_meshes());
    if (!renderer) return renderer.error();
    loop->renderer_ = std::move(renderer).value();
    if (Status shadows = loop->create_area_shadows(); !shadows) return shadows.error();
    const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
    const BuiltinSceneEntities builtin = create_builtin_scene(loop->registry_, aspect);
    loop->scene_ = {builtin.camera, builtin.light, builtin.frame, ecs::kNullEntity};
  } else if (Status loaded = loop->load_asset_scene(); !loaded) {
    return loaded.error();
  }
  add_render_components(loop->registry_, loop->scene_.frame);
  anim::register_animation_systems(loop->schedule_);
  register_render_systems(loop->schedule_);
  register_render_phase(loop->schedule_);
  loop->schedule_.set_threads(options.schedule_threads);
  // Every pass names the Render system that added it (plans, traces, schedule_text).
  fg::FrameGraph* graph = &loop->graph_;
  loop->schedule_.set_serial_hook([graph](const ecs::SystemDesc& system, bool entering) {
    graph->set_pass_owner(entering ? std::string_view(system.name) : std::string_view());
  });
  if (std::vector<std::string> problems = loop->schedule_.validate(); !problems.empty())
    return Error{"render schedule: " + problems.front()};
  loop->set_shadows(options.shadows);
  return loop;
}

// Everything is built before anything enters the registry's scene, so a file
// that fails to load leaves nothing behind (the caller gets the loader's
// one-line error).
Status FrameLoop::load_asset_scene() {
  if (options_.scene_path.empty()) {
    asset_ = options_.scene_asset;
  } else {
    auto loaded = scene::load_gltf(options_.scene_path);
    if (!loaded) return loaded.error();
    asset_ = std::make_shared<const scene::Asset>(std::move(loaded).value());
  }
  auto skinning = GpuSkinning::create(device_);
  if (!skinning) return skinning.error();
  skinning_ = std::move(skinning).value();

  const ecs::Entity instance = anim::instantiate_asset(registry_, asset_, anim::default_clips(*asset_));
  upload_skinned_instance(registry_, instance, *skinning_);
  AssetMeshes meshes = build_asset_meshes(registry_, instance, 0);
  auto renderer = Renderer::create(device_, meshes.meshes);
  if (!renderer) return renderer.error();
  renderer_ = std::move(renderer).value();
  if (Status shadows = create_area_shadows(); !shadows) return shadows;
  registry_.add(instance, std::move(meshes.draws));

  std::vector<DrawItem> rest_pose;
  append_asset_draws(registry_, rest_pose);
  Bounds bounds;
  for (size_t i = 0; i < rest_pose.size(); ++i)
    bounds = i == 0 ? rest_pose[i].world_bounds : merge_bounds(bounds, rest_pose[i].world_bounds);
  const std::vector<glm::mat4>& world = registry_.get<anim::AssetInstance>(instance).world;
  const float aspect = static_cast<float>(options_.width) / static_cast<float>(options_.height);
  scene_.asset = instance;
  scene_.camera = registry_.create();
  registry_.add(scene_.camera, camera_for_asset(*asset_, world, bounds, aspect));
  auto area_light = area_light_for_asset(*asset_, world, bounds);
  if (!area_light) return area_light.error();
  SceneAreaLight& light = area_light.value();
  const bool overridden = options_.shadow_settings || options_.shadow_technique;
  if (!overridden)
    for (const std::string& note : light.notes) PENUMBRA_INFO("%s", note.c_str());
  for (const std::string& warning : light.warnings) PENUMBRA_WARN("%s", warning.c_str());
  if (options_.shadow_settings) light.settings = *options_.shadow_settings;
  if (options_.shadow_technique) light.settings.technique = *options_.shadow_technique;
  if (options_.shadow_views) light.settings.views = *options_.shadow_views;
  if (options_.shadow_resolution) light.settings.resolution = *options_.shadow_resolution;
  if (options_.vir_sampling_view) light.settings.vir.sampling_view = *options_.vir_sampling_view;
  if (options_.vir_hybrid) light.settings.vir.hybrid = *options_.vir_hybrid;
  if (options_.vir_costs) light.settings.vir.costs = *options_.vir_costs;
  for (const std::string& assignment : options_.shadow_assignments)
    if (Status set = apply_shadow_assignment(light.settings, assignment); !set) return set;
  if (Status fits = check_shadow_settings(light.settings); !fits) return fits;
  scene_.light = registry_.create();
  registry_.add(scene_.light, light.light);
  registry_.add(scene_.light, light.settings);
  registry_.add(scene_.light, ShadowSettingsCheck{[shadows = area_shadows_.get()](const ShadowSettings& settings) {
                  return shadows->check_settings(settings);
                }});
  registry_.add(scene_.light, LightSamples{});
  scene_.frame = registry_.create();
  registry_.add(scene_.frame, FramePacket{});
  return Ok{};
}

FrameLoop::~FrameLoop() {
  if (backend_) {
    backend_->wait_all();
    graph_.release_transients(*backend_);
  }
}

void FrameLoop::set_shadows(bool enabled) {
  options_.shadows = enabled;
  if (auto* light = registry_.try_get<DirectionalLight>(scene_.light)) light->casts_shadow = enabled;
  if (auto* settings = registry_.try_get<ShadowSettings>(scene_.light)) {
    if (!enabled && settings->technique != ShadowTechnique::Off) {
      technique_before_off_ = settings->technique;
      settings->technique = ShadowTechnique::Off;
    } else if (enabled && technique_before_off_) {  // only what set_shadows(false) turned off
      settings->technique = *technique_before_off_;
      technique_before_off_.reset();
    }
  }
}

Status FrameLoop::create_area_shadows() {
  auto shadows = AreaShadows::create(device_, renderer_->draw_layout(), renderer_->draw_descriptors(),
                                     options_.frames_in_flight);
  if (!shadows) return shadows.error();
  area_shadows_ = std::move(shadows).value();
  return Ok{};
}

Status FrameLoop::check_shadow_settings(const ShadowSettings& settings) const {
  if (Status in_range = check_shadow_setting_ranges(settings); !in_range) return in_range;
  return area_shadows_->check_settings(settings);
}

Status FrameLoop::set_shadow_settings(const ShadowSettings& settings) {
  auto* current = registry_.try_get<ShadowSettings>(scene_.light);
  if (current == nullptr) return Error{"this scene's light has no area-light shadow settings"};
  if (Status fits = check_shadow_settings(settings); !fits) return fits;
  *current = settings;
  return Ok{};
}

Status FrameLoop::request_shadow_settings(const ShadowSettings& settings) {
  if (!registry_.try_get<ShadowSettings>(scene_.light)) return Error{"this scene's light has no area-light shadow settings"};
  registry_.add_or_replace(scene_.light, ShadowSettingsRequest{settings});
  return Ok{};
}

std::optional<ShadowSettingsRefusal> FrameLoop::take_shadow_settings_refusal() {
  auto* refusal = registry_.try_get<ShadowSettingsRefusal>(scene_.light);
  if (!refusal) return std::nullopt;
  ShadowSettingsRefusal taken = std::move(*refusal);
  registry_.remove<ShadowSettingsRefusal>(scene_.light);
  return taken;
}

void FrameLoop::set_size(uint32_t width, uint32_t height) {
  options_.width = width;
  options_.height = height;
  registry_.get<Camera>(scene_.camera).aspect = static_cast<float>(width) / static_cast<float>(height);
}

const FramePacket& FrameLoop::packet() const { return registry_.get<FramePacket>(scene_.frame); }

Status FrameLoop::render_offscreen() {
  FrameOutput output{options_.width, options_.height, nullptr};
  output.overlay = overlay_;
  return render(output, {}, {});
}

Status FrameLoop::render_to(const Image& target, std::vector<SemaphoreSubmit> waits,
                            std::vector<SemaphoreSubmit> signals) {
  FrameOutput output{options_.width, options_.height, &target};
  output.overlay = overlay_;
  return render(output, std::move(waits), std::move(signals));
}

Status FrameLoop::render(const FrameOutput& output, std::vector<SemaphoreSubmit> waits,
                         std::vector<SemaphoreSubmit> signals) {
  const uint32_t slot = backend_->acquire_frame_slot(frame_);
  const ecs::FrameContext context{frame_, static_cast<double>(frame_) * options_.fixed_dt_s,
                                  static_cast<float>(options_.fixed_dt_s)};
  // The Render phase's systems add this frame's passes (frame/render_systems.h).
  graph_.reset();
  RenderContext& render = registry_.get<RenderContext>(scene_.frame);
  render = RenderContext{&graph_, renderer_.get(), area_shadows_.get(), skinning_.get(), captures_.get(),
                         &backend_->frame_resources(slot), slot, output};
  schedule_.run(registry_, context);
  if (Status compiled = graph_.compile(); !compiled) return compiled;
  backend_->set_frame_semaphores(std::move(waits), std::move(signals));
  graph_.execute(*backend_);
  last_slot_ = slot;
  ++frame_;
  return Ok{};
}

Result<Capture> FrameLoop::capture(std::string_view name) {
  backend_->wait_all();
  return captures_->take(name, last_slot_);
}

const points::PointStats& FrameLoop::point_stats() {
  backend_->wait_all();
  area_shadows_->vir().collect_stats();
  return area_shadows_->vir().stats();
}

std::string FrameLoop::plan_text() const { return fg::plan_text(graph_); }
std::string FrameLoop::plan_dot() const { return fg::plan_dot(graph_); }
std::string FrameLoop::schedule_text() const { return describe_frame_schedule(schedule_, graph_); }

}  // namespace penumbra::render
