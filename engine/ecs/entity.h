#pragma once
// Entities are 32-bit generational ids: the low 22 bits index a slot in the
// Registry, the high 10 bits count how often that slot has been reused. A copy
// of an id kept after its entity was destroyed (a "stale" id) no longer matches
// its slot's generation, so the registry can tell it from the slot's new
// occupant instead of silently handing out someone else's components.
#include <cstdint>
#include <functional>
#include <string>

namespace penumbra::ecs {

struct Entity {
  static constexpr uint32_t kIndexBits = 22;
  static constexpr uint32_t kGenerationBits = 10;
  static constexpr uint32_t kIndexMask = (1u << kIndexBits) - 1;
  static constexpr uint32_t kGenerationMask = (1u << kGenerationBits) - 1;
  // The top generation never names a live entity. It marks ids a CommandBuffer
  // hands out before the entity exists ("pending", index = the buffer's create
  // ordinal) and the null id. A slot whose generation would reach it is retired
  // rather than wrapped, so a stale id can never alias a later occupant.
  static constexpr uint32_t kPendingGeneration = kGenerationMask;
  static constexpr uint32_t kMaxGeneration = kPendingGeneration - 1;
  static constexpr uint32_t kMaxIndex = kIndexMask - 1;  // kIndexMask is null's index

  uint32_t bits = UINT32_MAX;  // default-constructed ids are null

  static constexpr Entity from_parts(uint32_t index, uint32_t generation) {
    return Entity{(generation << kIndexBits) | (index & kIndexMask)};
  }
  static constexpr Entity pending(uint32_t ordinal) { return from_parts(ordinal, kPendingGeneration); }

  constexpr uint32_t index() const { return bits & kIndexMask; }
  constexpr uint32_t generation() const { return bits >> kIndexBits; }
  constexpr bool is_null() const { return bits == UINT32_MAX; }
  constexpr bool is_pending() const { return generation() == kPendingGeneration && !is_null(); }

  friend constexpr auto operator<=>(Entity, Entity) = default;
};

inline constexpr Entity kNullEntity{};

// "entity #5 gen 2", "pending entity #3", "null entity": the form every ECS
// message uses to name an entity.
inline std::string to_string(Entity e) {
  if (e.is_null()) return "null entity";
  if (e.is_pending()) return "pending entity #" + std::to_string(e.index());
  return "entity #" + std::to_string(e.index()) + " gen " + std::to_string(e.generation());
}

}  // namespace penumbra::ecs

template <>
struct std::hash<penumbra::ecs::Entity> {
  size_t operator()(penumbra::ecs::Entity e) const noexcept { return std::hash<uint32_t>{}(e.bits); }
};
