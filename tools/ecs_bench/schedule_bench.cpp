// The parallel schedule (Schedule::set_threads, oneTBB) against running the
// same systems one after the other, and against the naive alternative of a
// std::thread per system per stage. Four independent systems, each
// integrating its own 250k entities (so they share a stage), then one system
// reading all four (the next stage). Arg: threads (1: serial).
#include <benchmark/benchmark.h>

#include <thread>
#include <vector>

#include "bench_components.h"
#include "ecs/registry.h"
#include "ecs/schedule.h"

namespace penumbra::ecs::bench {
namespace {

constexpr int kPerSystem = 250'000;
constexpr float kDt = 1.0f / 60.0f;

template <int N>
struct Body {  // a Position of its own per system, so the four do not conflict
  Position p;
};

template <int N>
void integrate_own(Registry& registry, CommandBuffer&, const FrameContext&) {
  registry.view<Body<N>, const Velocity, const Mass>().each(
      [](Body<N>& b, const Velocity& v, const Mass& m) { integrate(b.p, v, m, kDt); });
}

struct Sum {
  float x = 0;
};
void sum_all(Registry& registry, CommandBuffer&, const FrameContext&) {
  float x = 0;
  registry.view<const Body<0>>().each([&](const Body<0>& b) { x += b.p.x; });
  registry.view<const Body<1>>().each([&](const Body<1>& b) { x += b.p.x; });
  registry.view<const Body<2>>().each([&](const Body<2>& b) { x += b.p.x; });
  registry.view<const Body<3>>().each([&](const Body<3>& b) { x += b.p.x; });
  registry.view<Sum>().each([&](Sum& s) { s.x = x; });
}

template <int N>
void populate(Registry& registry) {
  for (int i = 0; i < kPerSystem; ++i) {
    const Entity e = registry.create();
    registry.add(e, Body<N>{});
    registry.add(e, Velocity{1.0f, 0.5f * static_cast<float>(i % 7), 0.0f});
    registry.add(e, Mass{1.0f});
  }
}

Registry make_world() {
  Registry registry;
  populate<0>(registry);
  populate<1>(registry);
  populate<2>(registry);
  populate<3>(registry);
  registry.add(registry.create(), Sum{});
  return registry;
}

Schedule make_schedule() {
  Schedule s;
  const ComponentSet inputs = components<Velocity, Mass>();
  s.add_system({.name = "a", .reads = inputs, .writes = components<Body<0>>(), .run = &integrate_own<0>});
  s.add_system({.name = "b", .reads = inputs, .writes = components<Body<1>>(), .run = &integrate_own<1>});
  s.add_system({.name = "c", .reads = inputs, .writes = components<Body<2>>(), .run = &integrate_own<2>});
  s.add_system({.name = "d", .reads = inputs, .writes = components<Body<3>>(), .run = &integrate_own<3>});
  s.add_system({.name = "sum", .reads = components<Body<0>, Body<1>, Body<2>, Body<3>>(),
                .writes = components<Sum>(), .after = {"a", "b", "c", "d"}, .run = &sum_all});
  return s;
}

void BM_Schedule_Tbb(benchmark::State& state) {
  Registry registry = make_world();
  Schedule schedule = make_schedule();
  schedule.set_threads(static_cast<uint32_t>(state.range(0)));
  for (auto _ : state) schedule.run(registry, {});
  state.SetItemsProcessed(state.iterations() * 4 * kPerSystem);
}

// The same stage with one std::thread per system, joined before the next
// stage (no pool): what a hand-rolled fork-join costs.
void BM_Schedule_ThreadPerSystem(benchmark::State& state) {
  Registry registry = make_world();
  CommandBuffer commands("bench");
  const FrameContext frame{};
  const SystemFn stage[4] = {&integrate_own<0>, &integrate_own<1>, &integrate_own<2>, &integrate_own<3>};
  for (auto _ : state) {
    std::vector<std::thread> threads;
    for (SystemFn fn : stage) threads.emplace_back([&, fn] {
      CommandBuffer own("bench");
      fn(registry, own, frame);
    });
    for (std::thread& t : threads) t.join();
    sum_all(registry, commands, frame);
  }
  state.SetItemsProcessed(state.iterations() * 4 * kPerSystem);
}

// An empty schedule step per stage: the dispatch overhead alone.
void noop(Registry&, CommandBuffer&, const FrameContext&) {}
void BM_Schedule_EmptySystemsOverhead(benchmark::State& state) {
  Registry registry;
  Schedule s;
  for (int i = 0; i < 8; ++i) s.add_system({.name = "noop" + std::to_string(i), .run = &noop});
  s.set_threads(static_cast<uint32_t>(state.range(0)));
  for (auto _ : state) s.run(registry, {});
  state.SetItemsProcessed(state.iterations() * 8);
}

}  // namespace

BENCHMARK(BM_Schedule_Tbb)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Schedule_ThreadPerSystem)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Schedule_EmptySystemsOverhead)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace penumbra::ecs::bench
