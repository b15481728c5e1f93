// Iterating 1M entities: position += velocity * dt * inverse_mass, reading a
// third component. "AllHaveMass": every entity has all three components (the
// naive layouts' best case). "TenthHaveMass": only every tenth entity has a
// Mass, so the ECS view walks the small Mass storage while the naive layouts
// test every object.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "bench_components.h"
#include "ecs/registry.h"

namespace penumbra::ecs::bench {
namespace {

constexpr int kEntities = 1'000'000;
constexpr float kDt = 1.0f / 60.0f;

bool has_mass(int i, int mass_every) { return i % mass_every == 0; }

void BM_Iterate_Ecs(benchmark::State& state) {
  const int mass_every = static_cast<int>(state.range(0));
  Registry registry;
  for (int i = 0; i < kEntities; ++i) {
    Entity e = registry.create();
    registry.add(e, Position{});
    registry.add(e, velocity_for(i));
    if (has_mass(i, mass_every)) registry.add(e, mass_for(i));
  }
  for (auto _ : state) {
    registry.view<Position, const Velocity, const Mass>().each(
        [](Position& p, const Velocity& v, const Mass& m) { integrate(p, v, m, kDt); });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}

// Every entity has all three, but Velocity and Mass were added in a scrambled
// order (as after churn), so the dense arrays are not aligned and each probe
// goes through the sparse index instead of the same-position shortcut.
// Every entity has all three components, added in scrambled orders.
void add_scrambled(Registry& registry) {
  std::vector<Entity> entities;
  for (int i = 0; i < kEntities; ++i) {
    entities.push_back(registry.create());
    registry.add(entities.back(), Position{});
  }
  const uint64_t stride = 7919;  // prime, coprime with kEntities: a full permutation
  for (uint32_t k = 0; k < kEntities; ++k) {
    uint32_t i = static_cast<uint32_t>((k * stride) % kEntities);
    registry.add(entities[i], velocity_for(static_cast<int>(i)));
  }
  for (uint32_t k = 0; k < kEntities; ++k) {
    uint32_t i = static_cast<uint32_t>(kEntities - 1 - (k * stride) % kEntities);
    registry.add(entities[i], mass_for(static_cast<int>(i)));
  }
}

void iterate_all(benchmark::State& state, Registry& registry) {
  for (auto _ : state) {
    registry.view<Position, const Velocity, const Mass>().each(
        [](Position& p, const Velocity& v, const Mass& m) { integrate(p, v, m, kDt); });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}

// Every entity has all three, but Velocity and Mass were added in a scrambled
// order (as after churn), so the dense arrays are not aligned and each probe
// goes through the sparse index instead of the same-position shortcut.
void BM_Iterate_EcsUnaligned(benchmark::State& state) {
  Registry registry;
  add_scrambled(registry);
  iterate_all(state, registry);
}

// The same world after Registry::align has put Velocity and Mass in
// Position's order once.
void BM_Iterate_EcsRealigned(benchmark::State& state) {
  Registry registry;
  add_scrambled(registry);
  registry.align<Velocity, Position>();
  registry.align<Mass, Position>();
  iterate_all(state, registry);
}

// What realigning the two 1M-entity storages costs, to weigh against what it saves per iteration.
void BM_AlignTwoStorages(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    auto registry = std::make_unique<Registry>();
    add_scrambled(*registry);
    state.ResumeTiming();
    registry->align<Velocity, Position>();
    registry->align<Mass, Position>();
    benchmark::ClobberMemory();
    state.PauseTiming();
    registry.reset();
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}

void BM_Iterate_NaiveOptionalStructs(benchmark::State& state) {
  const int mass_every = static_cast<int>(state.range(0));
  std::vector<OptionalObject> objects(kEntities);
  for (int i = 0; i < kEntities; ++i) {
    objects[i].position = Position{};
    objects[i].velocity = velocity_for(i);
    if (has_mass(i, mass_every)) objects[i].mass = mass_for(i);
  }
  for (auto _ : state) {
    for (OptionalObject& o : objects)
      if (o.position && o.velocity && o.mass) integrate(*o.position, *o.velocity, *o.mass, kDt);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}

void BM_Iterate_NaiveHeapObjects(benchmark::State& state) {
  const int mass_every = static_cast<int>(state.range(0));
  std::vector<std::unique_ptr<HeapObject>> objects;
  objects.reserve(kEntities);
  for (int i = 0; i < kEntities; ++i) {
    auto o = std::make_unique<HeapObject>();
    o->velocity = velocity_for(i);
    if (has_mass(i, mass_every)) o->mass = std::make_unique<Mass>(mass_for(i));
    objects.push_back(std::move(o));
  }
  for (auto _ : state) {
    for (const std::unique_ptr<HeapObject>& o : objects)
      if (o->mass) integrate(o->position, o->velocity, *o->mass, kDt);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kEntities);
}

// Argument: one entity in N has a Mass.
BENCHMARK(BM_Iterate_Ecs)->ArgName("mass_every")->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Iterate_EcsUnaligned)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Iterate_EcsRealigned)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlignTwoStorages)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Iterate_NaiveOptionalStructs)->ArgName("mass_every")->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Iterate_NaiveHeapObjects)->ArgName("mass_every")->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace penumbra::ecs::bench
