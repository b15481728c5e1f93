// Entity churn: a world of 100k live entities (Position + Velocity) in which
// each iteration destroys 10k of them, scattered (a fixed pseudo-random
// sequence), and creates 10k replacements with both components — the pattern
// of particles or projectiles dying at different times. Every variant keeps a
// handle per live entity and replaces it in place.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "bench_components.h"
#include "ecs/command_buffer.h"
#include "ecs/registry.h"

namespace penumbra::ecs::bench {
namespace {

constexpr int kLive = 100'000;
constexpr int kChurn = 10'000;

// A fixed permutation of 0..kLive-1 (LCG-driven Fisher-Yates), so every
// variant destroys the same victims in the same order.
std::vector<int> victim_order() {
  std::vector<int> order(kLive);
  std::iota(order.begin(), order.end(), 0);
  uint32_t state = 12345;
  for (int i = kLive - 1; i > 0; --i) {
    state = state * 1664525u + 1013904223u;
    std::swap(order[i], order[state % static_cast<uint32_t>(i + 1)]);
  }
  return order;
}

template <class ReplaceOne>
void churn(benchmark::State& state, ReplaceOne&& replace_one, auto&& after_batch) {
  const std::vector<int> order = victim_order();
  size_t cursor = 0;
  for (auto _ : state) {
    for (int i = 0; i < kChurn; ++i) {
      replace_one(order[cursor], static_cast<int>(cursor));
      cursor = (cursor + 1) % order.size();
    }
    after_batch();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kChurn);
}

// The kLive entities with Position + Velocity both ECS variants start from.
std::vector<Entity> populate(Registry& registry) {
  std::vector<Entity> live;
  for (int i = 0; i < kLive; ++i) {
    live.push_back(registry.create());
    registry.add(live.back(), Position{});
    registry.add(live.back(), velocity_for(i));
  }
  return live;
}

void BM_Churn_Ecs(benchmark::State& state) {
  Registry registry;
  std::vector<Entity> live = populate(registry);
  churn(
      state,
      [&](int slot, int serial) {
        registry.destroy(live[slot]);
        Entity e = registry.create();
        registry.add(e, Position{});
        registry.add(e, velocity_for(serial));
        live[slot] = e;
      },
      [] {});
}

// The same through a CommandBuffer, as a system would do it: record the whole
// batch, apply at the phase boundary.
void BM_Churn_EcsCommandBuffer(benchmark::State& state) {
  Registry registry;
  std::vector<Entity> live = populate(registry);
  CommandBuffer commands("churn");
  std::vector<int> replaced_slots;
  churn(
      state,
      [&](int slot, int serial) {
        commands.destroy(live[slot]);
        Entity e = commands.create();
        commands.add(e, Position{});
        commands.add(e, velocity_for(serial));
        replaced_slots.push_back(slot);
      },
      [&] {
        std::vector<Entity> created = commands.apply(registry);
        for (size_t i = 0; i < created.size(); ++i) live[replaced_slots[i]] = created[i];
        replaced_slots.clear();
      });
}

void BM_Churn_NaiveOptionalStructs(benchmark::State& state) {
  // Slots are reused in place; a handle is the slot index (no stale detection).
  std::vector<OptionalObject> objects(kLive);
  for (int i = 0; i < kLive; ++i) {
    objects[i].position = Position{};
    objects[i].velocity = velocity_for(i);
  }
  churn(
      state,
      [&](int slot, int serial) {
        objects[slot] = OptionalObject{};
        objects[slot].position = Position{};
        objects[slot].velocity = velocity_for(serial);
      },
      [] {});
}

void BM_Churn_NaiveHeapObjects(benchmark::State& state) {
  std::vector<std::unique_ptr<HeapObject>> objects;
  for (int i = 0; i < kLive; ++i) {
    objects.push_back(std::make_unique<HeapObject>());
    objects.back()->velocity = velocity_for(i);
  }
  churn(
      state,
      [&](int slot, int serial) {
        objects[slot].reset();
        objects[slot] = std::make_unique<HeapObject>();
        objects[slot]->velocity = velocity_for(serial);
      },
      [] {});
}

BENCHMARK(BM_Churn_Ecs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Churn_EcsCommandBuffer)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Churn_NaiveOptionalStructs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Churn_NaiveHeapObjects)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace penumbra::ecs::bench
