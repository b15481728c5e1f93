#pragma once
// A small particle simulation as a schedule of ten systems over four phases,
// for the tests that run one schedule several ways (shuffled, on several
// threads) and compare every byte of the registry afterwards.
#include <cmath>
#include <span>
#include <vector>

#include "ecs/schedule.h"
#include "ecs_test_support.h"

namespace penumbra::ecs::particles {

using test_support::Position;
using test_support::Velocity;

struct Wind {
  float x = 0;
};
struct Spawner {
  float origin = 0;
  int period = 1;
  int counter = 0;
};
struct Lifetime {
  int frames_left = 0;
};
struct Pulse {
  float phase = 0;
};
struct Color {
  float r = 0, g = 0, b = 0;
};
struct Bounds {
  float min_x = 0, max_x = 0;
};
struct DrawStats {
  float checksum = 0;
  int count = 0;
};

inline void gust(Registry& r, CommandBuffer&, const FrameContext& frame) {
  r.view<Wind>().each([&](Wind& w) { w.x = std::sin(static_cast<float>(frame.frame_index) * 0.3f); });
}
inline void spawn(Registry& r, CommandBuffer& commands, const FrameContext&) {
  r.view<Spawner>().each([&](Spawner& s) {
    if (++s.counter % s.period != 0) return;
    Entity p = commands.create();
    commands.add(p, Position{s.origin, 0, 0});
    commands.add(p, Velocity{0.1f * static_cast<float>(s.counter), 1, 0});
    commands.add(p, Lifetime{3 + s.counter % 5});
    commands.add(p, Pulse{s.origin});
    commands.add(p, Color{});
  });
}
inline void age(Registry& r, CommandBuffer& commands, const FrameContext&) {
  r.view<Lifetime>().each([&](Entity e, Lifetime& l) {
    if (--l.frames_left == 0) commands.destroy(e);
  });
}
inline void steer(Registry& r, CommandBuffer&, const FrameContext&) {
  float wind = 0;
  r.view<const Wind>().each([&](const Wind& w) { wind = w.x; });
  r.view<Velocity>().each([&](Velocity& v) { v.x = v.x * 0.9f + wind; });
}
inline void integrate(Registry& r, CommandBuffer&, const FrameContext& frame) {
  r.view<const Velocity, Position>().each([&](const Velocity& v, Position& p) {
    p.x += v.x * frame.dt_s;
    p.y += v.y * frame.dt_s;
  });
}
inline void pulse(Registry& r, CommandBuffer&, const FrameContext& frame) {
  r.view<Pulse>().each([&](Pulse& p) { p.phase += frame.dt_s * 2.5f; });
}
inline void tint(Registry& r, CommandBuffer&, const FrameContext&) {
  r.view<const Pulse, Color>().each([](const Pulse& p, Color& c) {
    c.r = 0.5f + 0.5f * std::sin(p.phase);
    c.g = 0.5f + 0.5f * std::cos(p.phase);
  });
}
inline void fade(Registry& r, CommandBuffer&, const FrameContext&) {
  r.view<const Lifetime, Color>().each([](const Lifetime& l, Color& c) { c.b = 1.0f / static_cast<float>(1 + l.frames_left); });
}
inline void bounds(Registry& r, CommandBuffer&, const FrameContext&) {
  Bounds b{1e9f, -1e9f};
  r.view<const Position>().each([&](const Position& p) {
    b.min_x = std::min(b.min_x, p.x);
    b.max_x = std::max(b.max_x, p.x);
  });
  r.view<Bounds>().each([&](Bounds& out) { out = b; });
}
inline void pack(Registry& r, CommandBuffer&, const FrameContext&) {
  DrawStats stats;
  r.view<const Position, const Color>().each([&](const Position& p, const Color& c) {
    stats.checksum = stats.checksum * 0.5f + p.x * c.r + p.y * c.g + c.b;  // order-sensitive on purpose
    ++stats.count;
  });
  r.view<DrawStats>().each([&](DrawStats& out) { out = stats; });
}

inline Schedule particle_schedule() {
  Schedule s;
  s.add_system({.name = "gust", .phase = Phase::Input, .writes = components<Wind>(), .run = &gust});
  s.add_system({.name = "spawn", .phase = Phase::Simulate, .writes = components<Spawner>(), .run = &spawn});
  s.add_system({.name = "age", .phase = Phase::Simulate, .writes = components<Lifetime>(), .run = &age});
  s.add_system({.name = "steer", .phase = Phase::Simulate, .reads = components<Wind>(), .writes = components<Velocity>(),
                .run = &steer});
  s.add_system({.name = "integrate", .phase = Phase::Simulate, .reads = components<Velocity>(),
                .writes = components<Position>(), .after = {"steer"}, .run = &integrate});
  s.add_system({.name = "pulse", .phase = Phase::Simulate, .writes = components<Pulse>(), .run = &pulse});
  s.add_system({.name = "tint", .phase = Phase::Simulate, .reads = components<Pulse>(), .writes = components<Color>(),
                .after = {"pulse"}, .run = &tint});
  s.add_system({.name = "fade", .phase = Phase::Simulate, .reads = components<Lifetime>(), .writes = components<Color>(),
                .after = {"age", "tint"}, .run = &fade});
  s.add_system({.name = "bounds", .phase = Phase::Hierarchy, .reads = components<Position>(),
                .writes = components<Bounds>(), .run = &bounds});
  s.add_system({.name = "pack", .phase = Phase::Extract, .reads = components<Position, Color>(),
                .writes = components<DrawStats>(), .run = &pack});
  return s;
}

inline void populate(Registry& registry) {
  Entity world = registry.create();
  registry.add(world, Wind{});
  registry.add(world, Bounds{});
  registry.add(world, DrawStats{});
  for (int i = 0; i < 3; ++i) registry.add(registry.create(), Spawner{static_cast<float>(i) * 10, i + 1, 0});
}

// Every entity id and every component byte, in dense order.
template <class T>
inline void append_storage(const Registry& registry, std::vector<unsigned char>& out) {
  const ComponentStorage<T>* storage = registry.find_storage<T>();
  if (storage == nullptr) return;
  for (Entity e : storage->entities())
    out.insert(out.end(), reinterpret_cast<const unsigned char*>(&e), reinterpret_cast<const unsigned char*>(&e + 1));
  std::span<const T> values = storage->components();
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(values.data());
  out.insert(out.end(), bytes, bytes + values.size_bytes());
}

inline std::vector<unsigned char> snapshot(const Registry& registry) {
  std::vector<unsigned char> out;
  append_storage<Wind>(registry, out);
  append_storage<Spawner>(registry, out);
  append_storage<Lifetime>(registry, out);
  append_storage<Position>(registry, out);
  append_storage<Velocity>(registry, out);
  append_storage<Pulse>(registry, out);
  append_storage<Color>(registry, out);
  append_storage<Bounds>(registry, out);
  append_storage<DrawStats>(registry, out);
  size_t alive = registry.alive_count();
  out.insert(out.end(), reinterpret_cast<unsigned char*>(&alive), reinterpret_cast<unsigned char*>(&alive + 1));
  return out;
}

}  // namespace penumbra::ecs::particles
