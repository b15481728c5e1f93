#include "game/options.h"

#include <cstdio>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "points/hybrid/hybrid_costs.h"
#include "render/shadow_settings_schema.h"
#include "shared/shadow_types.h"

namespace penumbra::game {

std::optional<int> parse_options(int argc, char** argv, DemoOptions& options) {
  CLI::App app{"Penumbra demo: a glTF scene (animated, skinned characters among occluders) with a shadow, "
               "rendered through the frame graph"};
  app.add_option("--scene", options.scene_path,
                 "glTF 2.0 file (.gltf or .glb) to play; \"builtin\" for the scene made in code")
      ->capture_default_str();
  app.add_option("--technique", options.technique,
                 "Area-light shadow: off, mvr, mvr_layered, mvr_multiview (V up to the device's multiview "
                 "limit) or pcss (default: the scene file's)")
      ->check(CLI::IsMember({"off", "vir", "mvr", "mvr_layered", "mvr_multiview", "pcss"}));
  app.add_option("--views", options.views,
                 "Light samples V of VIR and MVR (the default is tuned for lavapipe: docs/BENCHMARKS.md; the "
                 "resolves read at most " + std::to_string(PENUMBRA_MAX_LIGHT_VIEWS) +
                     ", fewer where a device's uniform buffers are small)")
      ->check(CLI::Range(1u, uint32_t{PENUMBRA_MAX_LIGHT_VIEWS}))
      ->capture_default_str();
  app.add_option("--res", options.resolution, "Shadow-map resolution R (tuned for lavapipe like V)")
      ->check(CLI::Range(16u, 16384u))
      ->capture_default_str();
  app.add_option("--lod", options.lod, "VIR LoD level the views splat (0: R, 1: R/2, ...; default: the file's)")
      ->check(CLI::Range(0u, 15u));
  app.add_option("--vir-hybrid", options.vir_hybrid,
                 "VIR: rasterize the meshes a cost model finds cheaper drawn than as points (on/off)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, bool>{{"on", true}, {"off", false}}))
      ->capture_default_str();
  std::string vir_costs;
  app.add_option("--vir-costs", vir_costs,
                 "VIR: the hybrid's cost constants from this file (penumbra-bench --fit-costs; default: lavapipe's)");
  app.add_option("--shadow-set", options.shadow_assignments,
                 "Any shadow setting as name=value, after --technique/--views/--res (repeatable; "
                 "--list-shadow-settings lists them)");
  bool list_settings = false;
  app.add_flag("--list-shadow-settings", list_settings, "Print every shadow setting with its range and default, and exit");
  app.add_flag("--headless", options.headless, "Render offscreen even when a display exists");
  app.add_option("--frames", options.frames, "Frames to render (headless default 60; windowed: until closed)")
      ->check(CLI::PositiveNumber);
  app.add_option("--width", options.width, "Window or offscreen width")->check(CLI::Range(16u, 16384u));
  app.add_option("--height", options.height, "Window or offscreen height")->check(CLI::Range(16u, 16384u));
  app.add_option("--capture", options.capture_path, "Write the last frame to this PNG file (windowed: drawn once more offscreen at the end, without the overlay)");
  app.add_option("--sampling-view", options.sampling_view_path,
                 "VIR: write view 0's sampling-rate view to this PNG (black ideal, red under-, cyan oversampled)");
  app.add_option("--sampling-mode", options.sampling_view_mode, "1: basic colours, 2: oversampling as a ramp")
      ->check(CLI::Range(1, 2));
  app.add_option("--script", options.script_path,
                 "Replay timed input events from this file (camera path, key presses, technique switches, "
                 "screenshots; format: game/script.h); the run ends with the script unless --frames is given");
  app.add_option("--random-input", options.random_input_seed,
                 "Play random input from this seed instead of a script (camera, light and key events, technique, V "
                 "and R switches; the same for the same seed), in two passes of the same play from the same state: "
                 "soak runs, tools/soak.sh")
      ->excludes("--script");
  app.add_option("--trace", options.trace_path, "Write per-pass CPU/GPU timings as Chrome Trace Event JSON");
  app.add_option("--dump-graph", options.dump_graph_path,
                 "Write the last frame's frame-graph plan (text; a .dot name gives Graphviz)");
  app.add_option("--dump-schedule", options.dump_schedule_path,
                 "Write the last frame's ECS schedule: each system with its access and the passes it added");
  app.add_option("--threads", options.threads,
                 "Threads for the ECS systems that may run at the same time (the frame graph is the same at any "
                 "count)")
      ->check(CLI::Range(1, 64));
  app.add_flag("--validate", options.validate, "Enable VK_LAYER_KHRONOS_validation; errors are counted");
  app.add_flag("--sync-validation", options.sync_validation, "Also enable synchronization validation");
  app.add_option("--device", options.device_name, "Use the Vulkan device whose name contains this text");
  app.add_flag("!--no-shadow", options.shadows, "Turn the shadow off (the frame graph culls the shadow pass)");
  app.add_flag("!--no-vsync", options.vsync, "Present without waiting for vertical blank");
  app.add_flag("!--no-overlay", options.overlay, "Draw no overlay (statistics and controls; H toggles it)");
  const std::map<std::string, fg_vulkan::TimingMode> clocks = {
      {"auto", fg_vulkan::TimingMode::Auto},
      {"timestamps", fg_vulkan::TimingMode::Timestamps},
      {"host-wait", fg_vulkan::TimingMode::HostWaitPerPass}};
  app.add_option("--gpu-clock", options.timing,
                 "Per-pass GPU times: auto (timestamps, host clock where they are implausible), timestamps, "
                 "host-wait (submit and wait per pass)")
      ->transform(CLI::CheckedTransformer(clocks, CLI::ignore_case));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (list_settings) {
    std::printf("Shadow settings (--shadow-set name=value, the script's set, penumbra_shadow_<name> in a scene file):\n%s",
                render::describe_shadow_settings().c_str());
    return 0;
  }
  // Refused now, before a device is made, naming the option.
  render::ShadowSettings scratch;
  for (const std::string& assignment : options.shadow_assignments)
    if (Status valid = render::apply_shadow_assignment(scratch, assignment); !valid) {
      std::fprintf(stderr, "--shadow-set %s: %s\n", assignment.c_str(), valid.error().message.c_str());
      return 2;
    }
  if (options.sync_validation) options.validate = true;
  if (!vir_costs.empty()) {
    auto costs = points::load_hybrid_costs(vir_costs);
    if (!costs) {
      std::fprintf(stderr, "--vir-costs: %s\n", costs.error().message.c_str());
      return 2;
    }
    options.vir_costs = costs.value();
  }
  return std::nullopt;
}

}  // namespace penumbra::game
