#pragma once
// Sparse-set storage, one per component type: components live densely in one
// array, the entity owning each lives at the same position in a parallel
// array, and a paged sparse index maps an entity's slot index to that position.
// Iteration walks the dense arrays; lookup is two loads; removal swaps the last
// element into the hole, so the arrays never have gaps.
//
// Reference semantics: a reference or pointer to a component stays valid until
// a component *of the same type* is added (the array may grow and move) or
// removed (the last element is moved into the hole, and the dense order
// changes). Adding or removing other types never moves it. Views forbid both
// while they iterate; keep Entity ids, not component pointers, across frames.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/assert.h"
#include "ecs/component.h"
#include "ecs/entity.h"

namespace penumbra::ecs {

class Registry;

// The type-independent half: entity bookkeeping, shared by every storage so
// the Registry can query and remove components knowing only a ComponentId.
class StorageBase {
 public:
  static constexpr uint32_t kMissing = UINT32_MAX;

  explicit StorageBase(ComponentInfo info) : info_(info) {}
  virtual ~StorageBase() = default;
  StorageBase(const StorageBase&) = delete;
  StorageBase& operator=(const StorageBase&) = delete;

  const ComponentInfo& info() const { return info_; }
  size_t size() const { return entities_.size(); }
  bool empty() const { return entities_.empty(); }
  // Dense order: entities()[i] owns the i-th component.
  std::span<const Entity> entities() const { return entities_; }

  // Dense position of e's component, or kMissing. The full id is compared, so
  // a stale id never finds the component of its slot's new occupant.
  uint32_t index_of(Entity e) const {
    uint32_t page = e.index() / kPageSize;
    if (page >= pages_.size() || !pages_[page]) return kMissing;
    uint32_t pos = pages_[page][e.index() % kPageSize];
    return pos != kMissing && entities_[pos] == e ? pos : kMissing;
  }
  // Same, trying `hint` first: storages filled in the same order have aligned
  // dense arrays, and a view probing position i of the storage it walks
  // usually finds the entity at i in the others too (one compare, no page load).
  uint32_t index_of(Entity e, uint32_t hint) const {
    if (hint < entities_.size() && entities_[hint] == e) return hint;
    return index_of(e);
  }
  bool contains(Entity e) const { return index_of(e) != kMissing; }

 protected:
  friend class Registry;
  virtual void remove(Entity e) = 0;  // precondition: contains(e)

  void insert_entity(Entity e) {
    uint32_t page = e.index() / kPageSize;
    if (page >= pages_.size()) pages_.resize(page + 1);
    if (!pages_[page]) {
      pages_[page] = std::make_unique<uint32_t[]>(kPageSize);
      std::fill_n(pages_[page].get(), kPageSize, kMissing);
    }
    pages_[page][e.index() % kPageSize] = static_cast<uint32_t>(entities_.size());
    entities_.push_back(e);
  }
  // Dense position i gets the entity at old position order[i] (a
  // permutation); the derived class has moved its components the same way.
  void permute_entities(const std::vector<uint32_t>& order) {
    std::vector<Entity> entities;
    entities.reserve(order.size());
    for (uint32_t from : order) entities.push_back(entities_[from]);
    entities_ = std::move(entities);
    for (uint32_t i = 0; i < entities_.size(); ++i) sparse_entry(entities_[i]) = i;
  }
  // The order that puts the entities `leader` also holds first, in leader's
  // dense order, then the rest in their current order.
  std::vector<uint32_t> order_like(const StorageBase& leader) const {
    std::vector<uint32_t> order;
    order.reserve(entities_.size());
    std::vector<uint8_t> taken(entities_.size(), 0);
    for (Entity e : leader.entities())
      if (const uint32_t pos = index_of(e); pos != kMissing) {
        order.push_back(pos);
        taken[pos] = 1;
      }
    for (uint32_t i = 0; i < entities_.size(); ++i)
      if (!taken[i]) order.push_back(i);
    return order;
  }
  virtual void sort_like(const StorageBase& leader) = 0;

  // Moves the last entity into e's position; the derived class has already
  // done the same with the component.
  void swap_remove_entity(Entity e, uint32_t pos) {
    Entity last = entities_.back();
    entities_[pos] = last;
    sparse_entry(last) = pos;
    sparse_entry(e) = kMissing;
    entities_.pop_back();
  }

 private:
  static constexpr uint32_t kPageSize = 4096;
  uint32_t& sparse_entry(Entity e) { return pages_[e.index() / kPageSize][e.index() % kPageSize]; }

  ComponentInfo info_;
  std::vector<Entity> entities_;
  std::vector<std::unique_ptr<uint32_t[]>> pages_;  // allocated on first use
};

template <Component T>
class ComponentStorage final : public StorageBase {
 public:
  ComponentStorage() : StorageBase(component_info<T>()) {}

  // Values may be changed in place at any time; only the Registry changes
  // which entities have one.
  std::span<T> components() { return components_; }
  std::span<const T> components() const { return components_; }
  T& at(uint32_t pos) { return components_[pos]; }
  const T& at(uint32_t pos) const { return components_[pos]; }
  T* find(Entity e) {
    uint32_t pos = index_of(e);
    return pos == kMissing ? nullptr : &components_[pos];
  }
  const T* find(Entity e) const { return const_cast<ComponentStorage*>(this)->find(e); }

 private:
  friend class Registry;

  T& insert(Entity e, T value) {
    components_.push_back(std::move(value));
    insert_entity(e);
    return components_.back();
  }
  // Reorders the dense arrays as order_like(leader) says; values and
  // membership do not change, only where they sit.
  void sort_like(const StorageBase& leader) override {
    const std::vector<uint32_t> order = order_like(leader);
    std::vector<T> components;
    components.reserve(order.size());
    for (uint32_t from : order) components.push_back(std::move(components_[from]));
    components_ = std::move(components);
    permute_entities(order);
  }
  void remove(Entity e) override {
    uint32_t pos = index_of(e);
    PENUMBRA_ASSERT(pos != kMissing, "ComponentStorage<" + std::string(info().name) + ">::remove: " + to_string(e) +
                                         " has no component");
    if (pos + 1 != components_.size()) components_[pos] = std::move(components_.back());
    components_.pop_back();
    swap_remove_entity(e, pos);
  }

  std::vector<T> components_;
};

namespace detail {
template <class T>
StorageBase* make_storage() {
  return new ComponentStorage<T>();
}
}  // namespace detail

}  // namespace penumbra::ecs
