// Throughput of the native splat bound: 600,000 random points into 16 views of 1024x1024, in
// point-view pairs per second. The GPU compute splat must reach at least 80% of this in the same run.
#include "splat_native/native_splat.h"

#include <cstdint>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

namespace {

using penumbra::tools::clear_depths;
using penumbra::tools::native_splat;
using penumbra::tools::NativeSplatInput;

constexpr size_t kPoints = 600'000;
constexpr size_t kViews = 16;
constexpr uint32_t kResolution = 1024;

struct Scene {
  std::vector<glm::vec4> points;
  std::vector<glm::mat4> view_proj;
};

// Points in [-1, 1]^3; views on a ring around it looking at the origin, all seeing the whole box.
Scene make_scene() {
  std::mt19937 rng(7u);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Scene scene;
  scene.points.reserve(kPoints);
  for (size_t i = 0; i < kPoints; ++i) scene.points.emplace_back(unit(rng), unit(rng), unit(rng), 1.0f);
  for (size_t v = 0; v < kViews; ++v) {
    const float angle = 6.2831853f * static_cast<float>(v) / static_cast<float>(kViews);
    const glm::vec3 eye(4.0f * std::cos(angle), 0.5f * unit(rng), 4.0f * std::sin(angle));
    scene.view_proj.push_back(glm::perspectiveRH_ZO(0.9f, 1.0f, 1.0f, 8.0f) *
                              glm::lookAtRH(eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f)));
  }
  return scene;
}

void BM_NativeSplat(benchmark::State& state) {
  static const Scene scene = make_scene();
  const NativeSplatInput input{scene.points, scene.view_proj, kResolution};
  std::vector<uint32_t> depth(kViews * kResolution * kResolution);
  const auto threads = static_cast<uint32_t>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    clear_depths(depth);
    state.ResumeTiming();
    native_splat(input, depth, threads);
    benchmark::DoNotOptimize(depth.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kPoints * kViews));
  state.counters["threads"] = static_cast<double>(threads);
}
BENCHMARK(BM_NativeSplat)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
