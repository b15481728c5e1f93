#include "bench/sweep.h"

#include <CLI/CLI.hpp>

#include <charconv>

namespace penumbra::bench {
namespace {

constexpr const char* kLadderLevels[] = {"10k", "100k", "500k", "2m"};

// "480x270" -> (480, 270); both parts positive integers.
Result<std::pair<uint32_t, uint32_t>> parse_grid(const std::string& text) {
  const size_t x = text.find('x');
  auto part = [&](std::string_view digits, uint32_t& value) {
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return error == std::errc{} && end == digits.data() + digits.size() && value > 0;
  };
  uint32_t width = 0, height = 0;
  if (x == std::string::npos || !part(std::string_view(text).substr(0, x), width) ||
      !part(std::string_view(text).substr(x + 1), height))
    return Error{"penumbra-bench: --grid " + text + ": expected WxH with positive integers, e.g. 480x270"};
  return std::pair{width, height};
}

// CLI11's PositiveNumber prints its range as a 300-digit double; this says what is wanted.
CLI::Validator integer_at_least(uint32_t minimum) {
  return CLI::Validator(
      [minimum](std::string& text) -> std::string {
        uint32_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error == std::errc{} && end == text.data() + text.size() && value >= minimum) return {};
        return "'" + text + "' is not an integer >= " + std::to_string(minimum);
      },
      minimum ? "POSITIVE" : "NONNEGATIVE");
}

Status check_techniques(const std::vector<std::string>& techniques) {
  if (techniques.empty()) return Error{"penumbra-bench: --techniques: give at least one technique"};
  for (const std::string& technique : techniques)
    if (technique.empty()) return Error{"penumbra-bench: --techniques: empty technique name in the list"};
  return Ok{};
}

}  // namespace

bool valid_splat(std::string_view splat) {
  if (splat.size() > 4 && splat.substr(splat.size() - 4) == "+buf") {  // the storage-buffer maps
    splat.remove_suffix(4);
    if (splat == "gs" || splat.ends_with("+acc")) return false;
  }
  if (splat.size() > 4 && splat.substr(splat.size() - 4) == "+acc") {
    splat.remove_suffix(4);
    if (splat != "serial" && splat.substr(0, 8) != "partial:") return false;
  }
  if (splat == "serial" || splat == "parallel" || splat == "gs") return true;
  if (splat.substr(0, 8) != "partial:" || splat.size() == 8) return false;
  for (char c : splat.substr(8))
    if (c < '0' || c > '9') return false;
  return std::stoul(std::string(splat.substr(8))) >= 1;
}

bool is_pcss(std::string_view technique) { return technique.substr(0, 4) == "pcss"; }

std::string scene_name(const std::string& scene_path) {
  return std::filesystem::path(scene_path).stem().string();
}

Result<std::vector<std::string>> expand_scene_list(const std::vector<std::string>& scenes,
                                                   const std::filesystem::path& ladder_dir) {
  std::vector<std::string> expanded;
  for (const std::string& scene : scenes) {
    if (scene != "ladder" && scene != "shape_ladder") {
      if (!std::filesystem::is_regular_file(scene)) return Error{"penumbra-bench: --scene " + scene + ": no such file"};
      expanded.push_back(scene);
      continue;
    }
    const std::string suffix = scene == "shape_ladder" ? "_shape" : "";
    for (const char* level : kLadderLevels) {
      const std::filesystem::path file = ladder_dir / ("scene_" + std::string(level) + suffix + ".glb");
      if (!std::filesystem::is_regular_file(file))
        return Error{"penumbra-bench: --scene " + scene + ": " + file.string() + " is missing; run `cmake --build " +
                     ladder_dir.parent_path().string() + " --target penumbra_content_ladder` first"};
      expanded.push_back(file.string());
    }
  }
  return expanded;
}

Result<SweepOptions> parse_sweep_options(int argc, const char* const* argv) {
  return parse_sweep_options(argc, argv, PENUMBRA_LADDER_DIR);
}

Result<SweepOptions> parse_sweep_options(int argc, const char* const* argv, const std::filesystem::path& ladder_dir) {
  SweepOptions options;
  std::vector<std::string> scenes{PENUMBRA_DEFAULT_SCENE};
  options.techniques = {"mvr", "pcss"};
  options.views = {1, 8, 24, 32, 64, 96, 128, 256};
  options.res = {1024};
  options.pcss_samples = {16};
  std::string grid = "480x270", out_dir = options.out_dir.string(), cache_dir;
  bool no_ground_truth = false;

  CLI::App app{"penumbra-bench: time soft-shadow techniques and measure their error against ray-traced ground truth"};
  app.add_option("--scene", scenes, "glTF scene (repeatable); `ladder` = the generated 10k..2m scenes, `shape_ladder` their "
                 "shape-dense twins (scene_<size>_shape.glb)")
      ->take_all();
  app.add_option("--techniques", options.techniques, "comma list, e.g. mvr,pcss (also mvr_layered, mvr_multiview, mvr_outline: MVR drawing each mesh's raster outline, vir)")->delimiter(',');
  auto* views = app.add_option("--views", options.views, "view counts V (multi-view techniques)")
                    ->delimiter(',')
                    ->check(integer_at_least(1));
  auto* res = app.add_option("--res", options.res, "shadow-map resolutions")->delimiter(',')->check(integer_at_least(1));
  app.add_option("--pcss-samples", options.pcss_samples, "PCSS blocker = filter sample counts")
      ->delimiter(',')
      ->check(integer_at_least(1));
  auto* frames = app.add_option("--frames", options.frames, "timed frames per configuration (>= 5 unless --quick)")
                     ->check(integer_at_least(1));
  auto* warmup = app.add_option("--warmup", options.warmup, "untimed frames first")->check(integer_at_least(0));
  auto* grid_option = app.add_option("--grid", grid, "render size = visibility grid, WxH");
  auto* strata = app.add_option("--gt-strata", options.gt_strata, "converged ground truth: N x N light samples")
                     ->check(integer_at_least(1));
  app.add_option("--time", options.time_s, "animation time the scene is frozen at, seconds");
  app.add_option("--normal-offset", options.normal_offset_texels, "receiver normal offset, shadow-map texels");
  app.add_option("--slope-bias", options.slope_bias, "rasterizer slope-scaled depth bias factor");
  app.add_option("--depth-bias", options.depth_bias, "constant bias on shadow-map depth (0..1) in the test");
  app.add_option("--out", out_dir, "output folder");
  app.add_option("--cache", cache_dir, "ground-truth cache folder (default <out>/gt-cache)");
  app.add_option("--device", options.device, "GPU name (substring) to run on");
  app.add_flag("--validate", options.validate, "enable the Vulkan validation layers");
  app.add_flag("--no-ground-truth", no_ground_truth, "time only; error columns are NaN");
  app.add_option("--splat", options.splats,
                 "VIR splat methods: serial, partial:K, parallel, gs; +acc after serial/partial:K adds the accumulation buffer; "
                 "+buf after parallel/serial/partial:K splats into a storage buffer copied into the maps")
      ->delimiter(',');
  app.add_option("--vir", options.vir_generators, "VIR point generators: compute, raster")->delimiter(',');
  app.add_option("--vir-set", options.vir_set,
                 "VIR tuning name=value (repeatable): any vir.* setting of the settings table without its \"vir.\" "
                 "(density=2, culling=0, hybrid=1, splat_read=atomic_only, ...; penumbra --list-shadow-settings lists them)");
  app.add_option("--vir-costs", options.vir_costs,
                 "VIR: the hybrid's cost constants from this file (written by --fit-costs; default: lavapipe's)");
  app.add_option("--fit-costs", options.fit_costs,
                 "VIR: fit the hybrid's cost constants from this run's VIR rows and write them to this file");
  bool no_holes = false;
  app.add_flag("--no-holes", no_holes, "VIR: skip the MVR coverage comparison (holes column NaN)");
  app.add_flag("--native-splat", options.native_splat,
               "VIR: also time a multithreaded C++ atomic-min splat of the same points (native_splat_ms)");
  app.add_flag("--quick", options.quick,
               "CI size: grid 160x90, views 1,8, res 256, frames 2, warmup 1, gt-strata 8 (explicit options win)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    options.help = app.help();
    return options;
  } catch (const CLI::ParseError& e) {
    return Error{std::string("penumbra-bench: ") + e.what() + " (see --help)"};
  }

  // --quick changes the defaults only, so `--quick --views 4` still means V = 4.
  if (options.quick) {
    if (grid_option->count() == 0) grid = "160x90";
    if (views->count() == 0) options.views = {1, 8};
    if (res->count() == 0) options.res = {256};
    if (frames->count() == 0) options.frames = 2;
    if (warmup->count() == 0) options.warmup = 1;
    if (strata->count() == 0) options.gt_strata = 8;
  } else if (options.frames < 5) {
    return Error{"penumbra-bench: --frames " + std::to_string(options.frames) +
                 ": at least 5 timed frames for a meaningful median (or --quick)"};
  }
  Result<std::pair<uint32_t, uint32_t>> size = parse_grid(grid);
  if (!size) return size.error();
  std::tie(options.width, options.height) = size.value();
  if (Status techniques = check_techniques(options.techniques); !techniques) return techniques.error();
  if (scenes.empty()) return Error{"penumbra-bench: --scene: give at least one scene"};
  Result<std::vector<std::string>> expanded = expand_scene_list(scenes, ladder_dir);
  if (!expanded) return expanded.error();
  options.scenes = std::move(expanded).value();
  options.out_dir = out_dir;
  options.cache_dir = cache_dir.empty() ? options.out_dir / "gt-cache" : std::filesystem::path(cache_dir);
  options.ground_truth = !no_ground_truth;
  options.holes = !no_holes;
  for (const std::string& splat : options.splats)
    if (!valid_splat(splat))
      return Error{"penumbra-bench: --splat " + splat + ": expected serial, partial:K (K >= 1), parallel or gs, optionally +acc or +buf"};
  for (const std::string& generator : options.vir_generators)
    if (generator != "compute" && generator != "raster")
      return Error{"penumbra-bench: --vir " + generator + ": expected compute or raster"};
  return options;
}

std::vector<BenchConfig> expand_sweep(const SweepOptions& options) {
  std::vector<BenchConfig> configs;
  BenchConfig base;
  base.width = options.width;
  base.height = options.height;
  base.warmup_frames = options.warmup;
  base.timed_frames = options.frames;
  base.time_s = options.time_s;
  base.normal_offset_texels = options.normal_offset_texels;
  base.slope_bias = options.slope_bias;
  base.depth_bias = options.depth_bias;
  for (const std::string& scene : options.scenes) {
    base.scene_path = scene;
    for (const std::string& technique : options.techniques) {
      base.technique = technique;
      if (is_pcss(technique)) {
        for (uint32_t res : options.res)
          for (uint32_t samples : options.pcss_samples) {
            BenchConfig config = base;
            config.views = 1;
            config.res = res;
            config.pcss_blocker_samples = config.pcss_filter_samples = samples;
            configs.push_back(config);
          }
      } else {
        const bool vir = technique == "vir";
        const std::vector<std::string> splats = vir ? options.splats : std::vector<std::string>{"parallel"};
        const std::vector<std::string> generators = vir ? options.vir_generators : std::vector<std::string>{"compute"};
        for (uint32_t views : options.views)
          for (uint32_t res : options.res)
            for (const std::string& generator : generators)
              for (const std::string& splat : splats) {
                BenchConfig config = base;
                config.views = views;
                config.res = res;
                config.splat = splat;
                config.vir_generator = generator;
                config.holes = options.holes;
                config.vir_set = options.vir_set;
                config.native_splat = options.native_splat;
                config.vir_costs = options.vir_costs;
                configs.push_back(config);
              }
      }
    }
  }
  return configs;
}

}  // namespace penumbra::bench
