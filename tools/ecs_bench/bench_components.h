#pragma once
// The data both benchmarks move around, and the two naive layouts the ECS is
// measured against: a std::vector of structs holding optional components
// (contiguous, but every object pays for every component and every loop checks
// every object) and heap-allocated objects behind unique_ptr (the classic
// object-per-entity design, one allocation per object).
#include <memory>
#include <optional>

namespace penumbra::ecs::bench {

struct Position {
  float x = 0, y = 0, z = 0;
};
struct Velocity {
  float x = 0, y = 0, z = 0;
};
struct Mass {
  float inverse = 1;
};

inline void integrate(Position& p, const Velocity& v, const Mass& m, float dt) {
  const float scale = dt * m.inverse;
  p.x += v.x * scale;
  p.y += v.y * scale;
  p.z += v.z * scale;
}

struct OptionalObject {
  std::optional<Position> position;
  std::optional<Velocity> velocity;
  std::optional<Mass> mass;
};

struct HeapObject {
  Position position;
  Velocity velocity;
  std::unique_ptr<Mass> mass;  // optional part: null when absent
};

inline Velocity velocity_for(int i) { return {0.001f * static_cast<float>(i % 97), 1.0f, -0.5f}; }
inline Mass mass_for(int i) { return {1.0f / static_cast<float>(1 + i % 7)}; }

}  // namespace penumbra::ecs::bench
