#pragma once
// Component identity and access sets. A component is any plain movable struct;
// each type gets a small dense ComponentId on first use (the Registry indexes
// its storages by it) and a readable name from type_name<T>(). ComponentSet is
// what systems declare as their reads and writes.
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ecs/type_name.h"

namespace penumbra::ecs {

using ComponentId = uint32_t;

// Plain value types only: no references, pointers-as-components, or cv-qualified
// storage (constness belongs to views and access declarations, not to data).
template <class T>
concept Component = std::is_object_v<T> && std::same_as<T, std::remove_cvref_t<T>> &&
                    std::is_move_constructible_v<T> && std::is_move_assignable_v<T>;

class StorageBase;

namespace detail {
ComponentId next_component_id();  // thread-safe counter
// Makes an empty ComponentStorage<T> (defined in component_storage.h, which
// this header includes at its end), so that a Registry can create the storage
// of a component it knows only from a ComponentInfo: Schedule::run creates
// every declared storage before systems run in parallel.
template <class T>
StorageBase* make_storage();
}

// Ids follow first-use order, which can differ between programs; nothing that
// must be deterministic (dumps, iteration) is ordered by them.
template <Component T>
ComponentId component_id() {
  static const ComponentId id = detail::next_component_id();
  return id;
}

struct ComponentInfo {
  ComponentId id = 0;
  std::string_view name = {};
  StorageBase* (*make_storage)() = nullptr;

  friend bool operator==(const ComponentInfo& a, const ComponentInfo& b) { return a.id == b.id; }
};

template <class T>
ComponentInfo component_info() {
  using Plain = std::remove_const_t<T>;
  return {component_id<Plain>(), kTypeName<Plain>, &detail::make_storage<Plain>};
}

// A small list in declaration order (systems declare a handful of components,
// so a vector scan beats any set).
struct ComponentSet {
  std::vector<ComponentInfo> items = {};

  bool contains(ComponentId id) const {
    for (const ComponentInfo& c : items)
      if (c.id == id) return true;
    return false;
  }
  bool empty() const { return items.empty(); }
  // "Transform, Velocity" or "-" when empty.
  std::string names() const;
};

template <class... Ts>
ComponentSet components() {
  return ComponentSet{{component_info<Ts>()...}};
}

}  // namespace penumbra::ecs

// The storage template, for detail::make_storage (see above).
#include "ecs/component_storage.h"
