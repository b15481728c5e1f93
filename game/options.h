#pragma once
// The demo's command line (CLI11).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fg_vulkan/vulkan_backend.h"
#include "points/hybrid/raster_or_points.h"

namespace penumbra::game {

struct DemoOptions {
  bool headless = false;       // forced; without a display the demo is headless anyway
  std::optional<uint64_t> frames;  // headless default 60; windowed: until closed
  uint32_t width = 960;
  uint32_t height = 540;
  std::string capture_path;    // PNG of the last frame
  std::string trace_path;      // Chrome Trace Event JSON
  std::string script_path;     // timed input events to replay (game/script.h)
  std::optional<uint64_t> random_input_seed;  // or random play (game/script.h random_script), for soak runs
  std::string dump_graph_path; // .dot: Graphviz, anything else: text plan
  std::string dump_schedule_path;  // the last frame's systems and the passes each added
  uint32_t threads = 1;        // for the schedule's parallel systems (ecs::Schedule::set_threads)
  bool validate = false;
  bool sync_validation = false;
  std::string device_name;
  bool shadows = true;
  bool vsync = true;
  bool overlay = true;         // the ImGui overlay (H hides it while playing)
  fg_vulkan::TimingMode timing = fg_vulkan::TimingMode::Auto;
  std::string scene_path = PENUMBRA_DEFAULT_SCENE;
  std::optional<std::string> technique;  // off, mvr, mvr_layered, pcss; default: the file's
  // V and R default to what reaches 20 fps at 960x540 on lavapipe
  // (docs/BENCHMARKS.md, "The demo's frame rate"), whatever the file asks.
  uint32_t views = 16;                   // V
  std::string sampling_view_path;        // VIR: PNG of view 0's sampling-rate view (Fig. 5.4)
  uint32_t sampling_view_mode = 1;       // 1 basic, 2 oversampling ramp
  std::optional<uint32_t> lod;           // VIR level the views splat; default: the file's
  uint32_t resolution = 512;             // R
  // VIR: raster or points per mesh by the cost model (VirSettings::hybrid).
  // Off by default: with the static maps kept the model prices only the
  // walking characters, and it sends them to raster where their points are
  // 7-10 ms a frame cheaper (docs/BENCHMARKS.md, "The demo's frame rate").
  bool vir_hybrid = false;
  std::optional<points::HybridCosts> vir_costs;  // --vir-costs FILE, loaded (points/hybrid/hybrid_costs.h)
  std::vector<std::string> shadow_assignments;   // --shadow-set name=value (render/shadow_settings_schema.h)
};

// Parses argv; returns the exit code to end with when parsing ended the
// program (--help: 0, bad arguments: 2), else nullopt.
std::optional<int> parse_options(int argc, char** argv, DemoOptions& options);

}  // namespace penumbra::game
