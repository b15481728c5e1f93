// penumbra-contentgen: writes Penumbra's demo scene as glTF 2.0 at a chosen
// triangle budget. See docs/CONTENT.md.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include <CLI/CLI.hpp>

#include "cage.h"
#include "occluders.h"
#include "scene_writer.h"
#include "shape_scene.h"
#include "skeleton.h"
#include "subdivide.h"

namespace pc = penumbra::contentgen;

namespace {

constexpr int kCharacters = 2;

// "10k", "2m", "150000" -> triangles; 0 when malformed.
size_t parse_complexity(const std::string& text) {
  if (text.empty()) return 0;
  size_t scale = 1, digits = text.size();
  const char last = text.back();
  if (last == 'k' || last == 'K') scale = 1000, --digits;
  if (last == 'm' || last == 'M') scale = 1000000, --digits;
  if (digits == 0) return 0;
  size_t value = 0;
  for (size_t i = 0; i < digits; ++i) {
    if (text[i] < '0' || text[i] > '9' || value > 100000000) return 0;
    value = value * 10 + static_cast<size_t>(text[i] - '0');
  }
  return value * scale;
}

struct Budget {
  int level = 1;        // subdivision level of the characters
  int occluder_k = 1;   // occluder tessellation factor
  int ground_cells = 1; // ground grid cells per side
  size_t characters = 0, occluders = 0, ground = 0;
  size_t total() const { return characters + occluders + ground; }
};

// Characters take the finest level within 70% of the target; occluders about
// half of the rest; the ground fills the remainder.
Budget plan(size_t target, size_t cage_quads) {
  Budget b;
  const double t = static_cast<double>(target);
  while (b.level < 7 &&
         static_cast<double>(kCharacters * pc::refined_triangle_count(cage_quads, b.level + 1)) <= 0.7 * t)
    ++b.level;
  b.characters = kCharacters * pc::refined_triangle_count(cage_quads, b.level);
  const double rest = std::max(0.0, t - static_cast<double>(b.characters));
  while (b.occluder_k < 400 && static_cast<double>(pc::occluder_triangle_count(b.occluder_k + 1)) <= 0.5 * rest)
    ++b.occluder_k;
  b.occluders = pc::occluder_triangle_count(b.occluder_k);
  const double ground = std::max(2.0, rest - static_cast<double>(b.occluders));
  b.ground_cells = std::max(1, static_cast<int>(std::lround(std::sqrt(ground / 2.0))));
  b.ground = pc::ground_triangle_count(b.ground_cells);
  return b;
}

// A float in [0, 1) from the engine's raw output (portable, unlike std distributions).
float unit(std::mt19937& rng) { return static_cast<float>(rng() >> 8) / 16777216.0f; }

void progress(int percent, const char* stage) { std::fprintf(stderr, "contentgen: [%3d%%] %s\n", percent, stage); }


// The synthetic ladder: two characters, gridded occluders and ground. Returns the planned triangle count.
size_t build_synthetic(size_t target, uint32_t seed, const pc::Cage& cage, pc::SceneContent& scene) {
  const Budget budget = plan(target, cage.quads.size());
  std::fprintf(stderr, "contentgen: plan: characters level %d, occluder factor %d, ground %dx%d cells\n",
               budget.level, budget.occluder_k, budget.ground_cells, budget.ground_cells);
  progress(10, "refining the cage with OpenSubdiv (positions and skin weights)");
  scene.bodies = {pc::subdivide_cage(cage, budget.level)};
  scene.bodies[0].name = "body";
  std::mt19937 rng(seed);
  const float jitter_a = unit(rng) - 0.5f, jitter_b = unit(rng) - 0.5f, hue = unit(rng);
  // The walker stands among the occluders (between the fence, the blade and a pillar); the other idles aside.
  scene.characters = {
      {"walker", {0.8f + 0.3f * jitter_a, 0.0f, 0.2f}, 0.9f + 0.4f * jitter_b, {0.2f, 0.35f + 0.3f * hue, 0.8f, 1.0f}},
      {"bystander", {-4.5f, 0.0f, 3.0f + 0.4f * jitter_b}, 0.5f + 0.4f * jitter_a, {0.8f, 0.3f, 0.2f + 0.3f * hue, 1.0f}},
  };
  progress(50, "tessellating the ground and the occluders");
  scene.statics = pc::make_static_objects(budget.occluder_k, budget.ground_cells);
  std::printf("characters %d x %zu (subdivision level %d), occluders %zu, ground %zu\n", kCharacters,
              scene.bodies[0].triangle_count(), budget.level, budget.occluders, budget.ground);
  return budget.total();
}

// The shape-dense ladder (shape_scene.h). Returns the planned triangle count.
size_t build_shape(size_t target, uint32_t seed, const pc::Cage& cage, pc::SceneContent& scene) {
  const pc::ShapeBudget budget = pc::plan_shape_scene(target, cage.quads.size());
  std::fprintf(stderr, "contentgen: plan: crowd of %d from level %d, %zu rocks, %d blades, %d cards, terrain %dx%d\n",
               pc::kCrowdSize, budget.crowd_level, budget.rock_levels.size(), budget.blades, budget.cards,
               budget.terrain_cells, budget.terrain_cells);
  std::vector<int> body_levels;
  scene.characters = pc::make_crowd(budget, seed, body_levels);
  progress(10, "refining the crowd's bodies with OpenSubdiv (positions and skin weights)");
  for (int level : body_levels) {
    scene.bodies.push_back(pc::subdivide_cage(cage, level));
    scene.bodies.back().name = "body_level" + std::to_string(level);
  }
  progress(50, "refining the rocks, raising the terrain, growing the grass");
  scene.statics = pc::make_shape_statics(budget, seed);
  std::printf("crowd %zu (%d characters, levels %d..%d), rocks %zu, grass %zu (%d blades, %d cards), terrain %zu\n",
              budget.crowd, pc::kCrowdSize, body_levels.back(), body_levels.front(), budget.rocks, budget.grass,
              budget.blades, budget.cards, budget.terrain);
  return budget.total();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes Penumbra's demo scene (ground, area light, occluders, skinned animated "
               "characters) as glTF 2.0 at a triangle budget."};
  std::string out;
  std::string complexity = "10k";
  std::string ladder = "synthetic";
  uint32_t seed = 1;
  app.add_option("--out", out, "output file: .gltf (with an external .bin beside it) or .glb")->required();
  app.add_option("--complexity", complexity, "total triangles: 10k, 100k, 500k, 2m, or a number (k/m suffix allowed)")
      ->capture_default_str();
  app.add_option("--ladder", ladder,
                 "synthetic: gridded occluders and ground, two characters; shape: density from shape (a crowd, "
                 "displaced rocks and a cliff, a heightfield, grass and cards)")
      ->check(CLI::IsMember({"synthetic", "shape"}))
      ->capture_default_str();
  app.add_option("--seed", seed, "varies the characters' placement and colours")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const size_t target = parse_complexity(complexity);
  if (target < 1000 || target > 50000000) {
    std::fprintf(stderr, "contentgen: --complexity '%s' must be 1000..50m triangles (e.g. 10k, 2m)\n",
                 complexity.c_str());
    return 2;
  }
  const bool gltf = out.size() > 5 && out.compare(out.size() - 5, 5, ".gltf") == 0;
  const bool glb = out.size() > 4 && out.compare(out.size() - 4, 4, ".glb") == 0;
  if (!gltf && !glb) {
    std::fprintf(stderr, "contentgen: --out '%s' must end in .gltf or .glb\n", out.c_str());
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();

  progress(0, "building the humanoid cage and skeleton");
  const pc::Cage cage = pc::make_humanoid_cage();
  pc::SceneContent scene;
  const size_t planned = ladder == "shape" ? build_shape(target, seed, cage, scene)
                                           : build_synthetic(target, seed, cage, scene);
  progress(60, "sampling the walk and idle clips");
  scene.clips = {pc::make_walk_clip(), pc::make_idle_clip()};

  size_t triangles = 0;
  for (const pc::Character& c : scene.characters) triangles += scene.bodies[static_cast<size_t>(c.body)].triangle_count();
  for (const pc::StaticObject& o : scene.statics) triangles += o.mesh.triangle_count();
  progress(70, "writing glTF");
  const std::string error = pc::write_scene(scene, out);
  if (!error.empty()) {
    std::fprintf(stderr, "contentgen: %s\n", error.c_str());
    return 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress(100, "done");
  std::printf("%s: %zu triangles (target %zu, %+.1f%%); %.2f s\n", out.c_str(), triangles, target,
              100.0 * (static_cast<double>(triangles) - static_cast<double>(target)) / static_cast<double>(target),
              seconds);
  return triangles == planned ? 0 : 1;
}
