#pragma once
// A view visits every entity that has all of the view's component types. It
// walks the dense arrays of the smallest storage and probes the others, so the
// cost follows the rarest component. `const` in the type list declares read
// access (the Registry checks it against the running system's declaration)
// and hands out const references.
//
//   registry.view<const Velocity, Transform>().each(
//       [&](Entity e, const Velocity& v, Transform& t) { ... });
//   for (auto [e, v, t] : registry.view<const Velocity, Transform>()) { ... }
//
// The storage to walk is picked when the view is made, so make views where
// they are used (they are a few pointers) rather than keeping them.
//
// While a view iterates, structural changes (create, destroy, add, remove) on
// its registry assert: they would move components under the loop. Record them
// in a CommandBuffer and apply it afterwards.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>

#include "ecs/component_storage.h"

namespace penumbra::ecs {

// Counts live iterations on a registry; copies count too, so a range-for
// iterator holds it for exactly as long as the loop lives. Atomic: systems of
// one stage iterate the same registry from several threads.
class IterationGuard {
 public:
  explicit IterationGuard(std::atomic<uint32_t>* depth) : depth_(depth) { ++*depth_; }
  IterationGuard(const IterationGuard& other) : depth_(other.depth_) { ++*depth_; }
  IterationGuard& operator=(const IterationGuard& other) {
    IterationGuard copy(other);
    std::swap(depth_, copy.depth_);
    return *this;
  }
  ~IterationGuard() { --*depth_; }

 private:
  std::atomic<uint32_t>* depth_;
};

template <class... Ts>
class View {
  static_assert(sizeof...(Ts) >= 1, "a view needs at least one component type");
  template <class T, class... Rest>
  static constexpr bool kDistinct = (!std::is_same_v<std::remove_const_t<T>, std::remove_const_t<Rest>> && ...);
  template <class T, class... Rest>
  static constexpr bool all_distinct() {
    if constexpr (sizeof...(Rest) == 0) return true;
    else return kDistinct<T, Rest...> && all_distinct<Rest...>();
  }
  static_assert(all_distinct<Ts...>(), "a view names each component type once");
  template <class T>
  using StorageOf = ComponentStorage<std::remove_const_t<T>>;
  static constexpr size_t kCount = sizeof...(Ts);
  using Indices = std::index_sequence_for<Ts...>;

 public:
  View(std::atomic<uint32_t>* iteration_depth, StorageOf<Ts>*... storages)
      : depth_(iteration_depth), storages_(storages...) {
    const StorageBase* all[] = {storages...};
    for (size_t i = 0; i < kCount; ++i) {
      if (driver_storage_ == nullptr || all[i]->size() < driver_storage_->size()) {
        driver_ = i;
        driver_storage_ = all[i];
      }
    }
  }

  // f(Entity, Ts&...) or f(Ts&...), for each entity with every component.
  template <class F>
  void each(F&& f) {
    IterationGuard guard(depth_);
    each_dispatch(f, Indices{});
  }

  // Upper bound on the entities visited: the smallest storage's size.
  size_t size_hint() const { return driver_storage_->size(); }
  bool contains(Entity e) const { return contains(e, Indices{}); }

  using Row = std::tuple<Entity, Ts&...>;
  struct End {};
  class Iterator {
   public:
    Iterator(View* view, uint32_t pos) : view_(view), pos_(pos), guard_(view->depth_) { skip_missing(); }
    Row operator*() const {
      Entity e = view_->driver_storage_->entities()[pos_];
      return view_->row(e, Indices{});
    }
    Iterator& operator++() {
      ++pos_;
      skip_missing();
      return *this;
    }
    bool operator==(End) const { return pos_ >= view_->driver_storage_->size(); }

   private:
    void skip_missing() {
      std::span<const Entity> entities = view_->driver_storage_->entities();
      while (pos_ < entities.size() && !view_->contains(entities[pos_])) ++pos_;
    }
    View* view_;
    uint32_t pos_;
    IterationGuard guard_;
  };
  Iterator begin() { return Iterator(this, 0); }
  End end() { return {}; }

 private:
  template <size_t I>
  auto* storage() const {
    return std::get<I>(storages_);
  }

  template <class F, size_t... I>
  void each_dispatch(F& f, std::index_sequence<I...>) {
    // Compile one loop per possible driver so the inner loop has no branch on it.
    ((driver_ == I ? (each_driven_by<I>(f, std::index_sequence<I...>{}), 0) : 0), ...);
  }

  template <size_t D, class F, size_t... I>
  void each_driven_by(F& f, std::index_sequence<I...>) {
    const std::span<const Entity> entities = storage<D>()->entities();
    const uint32_t count = static_cast<uint32_t>(entities.size());
    for (uint32_t i = 0; i < count; ++i) {
      const Entity e = entities[i];
      std::array<uint32_t, kCount> pos{(I == D ? i : storage<I>()->index_of(e, i))...};
      if (((pos[I] != StorageBase::kMissing) && ...)) {
        if constexpr (std::is_invocable_v<F&, Entity, Ts&...>)
          f(e, static_cast<Ts&>(storage<I>()->at(pos[I]))...);
        else
          f(static_cast<Ts&>(storage<I>()->at(pos[I]))...);
      }
    }
  }

  template <size_t... I>
  bool contains(Entity e, std::index_sequence<I...>) const {
    return (storage<I>()->contains(e) && ...);
  }
  template <size_t... I>
  Row row(Entity e, std::index_sequence<I...>) const {
    return Row(e, static_cast<Ts&>(*storage<I>()->find(e))...);
  }

  std::atomic<uint32_t>* depth_;
  std::tuple<StorageOf<Ts>*...> storages_;
  size_t driver_ = 0;
  const StorageBase* driver_storage_ = nullptr;
};

}  // namespace penumbra::ecs
