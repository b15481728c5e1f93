#pragma once
// The Registry owns entities and their components: one sparse-set storage per
// component type, created on first use. Every misuse asserts with a message
// naming the entity and the component type: a stale or never-created id, a
// missing or duplicate component, a structural change (create, destroy, add,
// remove) while a view iterates or while a scheduled system runs (those go
// through the system's CommandBuffer), and, inside a system, an access the
// system did not declare — the schedule's conflict analysis trusts those
// declarations, so they are checked where the data is touched.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "ecs/component.h"
#include "ecs/component_storage.h"
#include "ecs/entity.h"
#include "ecs/view.h"

namespace penumbra::ecs {

// What the running system declared. Schedule::run installs it around each
// system call; outside a schedule it is null and nothing is checked.
struct SystemAccess {
  std::string_view name;
  const ComponentSet* reads = nullptr;
  const ComponentSet* writes = nullptr;
};

class Registry {
 public:
  Registry() = default;
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;
  // Moving a registry while a system runs or a view iterates on it is a bug;
  // the counters move as plain values.
  Registry(Registry&& other) noexcept;
  Registry& operator=(Registry&& other) noexcept;

  // --- entities --------------------------------------------------------------
  Entity create();
  // Removes the entity's components; its id (and every copy) becomes stale.
  void destroy(Entity e);
  bool alive(Entity e) const {
    uint32_t i = e.index();  // null's index is past every slot; pending ids carry a generation no slot reaches
    return i < slots_.size() && slots_[i].alive && slots_[i].generation == e.generation();
  }
  size_t alive_count() const { return alive_count_; }
  // Why `e` is or is not usable: "entity #5 gen 2 is stale: ...". Used in messages.
  std::string explain(Entity e) const;

  // --- components ------------------------------------------------------------
  template <Component T>
  T& add(Entity e, T value);  // asserts if e already has a T
  template <Component T>
  T& add_or_replace(Entity e, T value);
  template <Component T>
  void remove(Entity e);  // asserts if e has no T

  template <class T>
  bool has(Entity e) const;
  // get<const T> declares a read, get<T> a write (checked inside systems).
  template <class T>
  T& get(Entity e);
  template <class T>
  const T& get(Entity e) const;
  template <class T>
  T* try_get(Entity e);  // null if e has no T; e must be alive
  template <class T>
  const T* try_get(Entity e) const;

  template <class... Ts>
  View<Ts...> view();

  // Direct storage access (benchmarks, snapshots, serialization). Values may
  // be modified in place; membership changes only through the Registry. This
  // bypasses the declared-access checks, so systems use views and get().
  template <Component T>
  ComponentStorage<T>& storage();
  template <Component T>
  const ComponentStorage<T>* find_storage() const;
  const StorageBase* find_storage(ComponentId id) const;

  // Type-erased forms for CommandBuffer, which knows a component only by id.
  bool has_component(ComponentId id, Entity e) const;
  void remove_component(ComponentId id, Entity e);

  // Reorders Follower's dense array so that the entities Leader also holds
  // come first, in Leader's order (then the rest as they were). Churn
  // scatters the arrays of components added at different times; a view over
  // both then probes the sparse index for every entity instead of finding it
  // at the same position (docs/BENCHMARKS.md, "ECS": EcsUnaligned against
  // EcsRealigned). A structural change: not inside a system or a view.
  template <Component Follower, Component Leader>
  void align();

  // Creates the storage of a component known by its info (the schedule does
  // this for every declared component before systems run in parallel, so no
  // system creates one while another reads the storage table).
  void ensure_storage(const ComponentInfo& info);

  // --- schedule hooks ----------------------------------------------------------
  // The running system is per thread: systems of one stage run at the same
  // time on a thread pool, each checked against its own declaration. Null
  // ends the calling thread's system.
  void set_running_system(const SystemAccess* system);
  // The system running on the calling thread, or null.
  const SystemAccess* running_system() const;
  bool iterating() const { return iteration_depth_.load(std::memory_order_relaxed) > 0; }

 private:
  struct Slot {
    uint16_t generation = 0;
    bool alive = false;
  };

  void check_usable(Entity e, std::string_view op, std::string_view component) const {
    if (!alive(e)) [[unlikely]]
      fail_unusable(e, op, component);
  }
  void check_structural(std::string_view op, Entity e, std::string_view component) const {
    if (iterating() || systems_running_.load(std::memory_order_relaxed) != 0) [[unlikely]]
      fail_structural(op, e, component);
  }
  // Outside a schedule (no system running anywhere) this is one relaxed load.
  void check_access(const ComponentInfo& c, bool write, std::string_view op) const {
    if (systems_running_.load(std::memory_order_relaxed) != 0) [[unlikely]]
      if (const SystemAccess* running = running_system()) check_declared(*running, c, write, op);
  }
  void check_declared(const SystemAccess& running, const ComponentInfo& c, bool write, std::string_view op) const;
  template <class T>
  T* find_for(Entity e, std::string_view op);  // shared by get and try_get, `op` names the caller
  template <class T>
  const T* find_for(Entity e, std::string_view op) const;
  [[noreturn]] void fail_unusable(Entity e, std::string_view op, std::string_view component) const;
  [[noreturn]] void fail_structural(std::string_view op, Entity e, std::string_view component) const;
  [[noreturn]] void fail_missing(Entity e, std::string_view op, std::string_view component) const;
  [[noreturn]] void fail_duplicate(Entity e, std::string_view component) const;

  template <Component T>
  void create_storage(ComponentId id) {
    if (id >= storages_.size()) storages_.resize(id + 1);
    storages_[id] = std::make_unique<ComponentStorage<T>>();
  }

  std::vector<Slot> slots_;
  std::vector<uint32_t> free_slots_;  // LIFO: reuse the most recently freed slot
  size_t alive_count_ = 0;
  std::vector<std::unique_ptr<StorageBase>> storages_;  // indexed by ComponentId
  std::atomic<uint32_t> iteration_depth_ = 0;  // live views (IterationGuard), on any thread
  std::atomic<uint32_t> systems_running_ = 0;  // systems between set_running_system(s) and (null), on any thread
};

// --- template definitions -------------------------------------------------------

template <Component T>
ComponentStorage<T>& Registry::storage() {
  ComponentId id = component_id<T>();
  if (id >= storages_.size() || !storages_[id]) [[unlikely]]
    create_storage<T>(id);
  return static_cast<ComponentStorage<T>&>(*storages_[id]);
}

template <Component T>
const ComponentStorage<T>* Registry::find_storage() const {
  return static_cast<const ComponentStorage<T>*>(find_storage(component_id<T>()));
}

template <Component Follower, Component Leader>
void Registry::align() {
  check_structural("align", kNullEntity, kTypeName<Follower>);
  static_assert(!std::is_same_v<Follower, Leader>, "align a storage to another one");
  storage<Follower>().sort_like(storage<Leader>());
}

template <Component T>
T& Registry::add(Entity e, T value) {
  check_usable(e, "add", kTypeName<T>);
  check_structural("add", e, kTypeName<T>);
  ComponentStorage<T>& s = storage<T>();
  if (s.contains(e)) [[unlikely]]
    fail_duplicate(e, kTypeName<T>);
  return s.insert(e, std::move(value));
}

template <Component T>
T& Registry::add_or_replace(Entity e, T value) {
  check_usable(e, "add_or_replace", kTypeName<T>);
  check_structural("add_or_replace", e, kTypeName<T>);
  ComponentStorage<T>& s = storage<T>();
  if (T* existing = s.find(e)) return *existing = std::move(value);
  return s.insert(e, std::move(value));
}

template <Component T>
void Registry::remove(Entity e) {
  check_usable(e, "remove", kTypeName<T>);
  check_structural("remove", e, kTypeName<T>);
  ComponentStorage<T>& s = storage<T>();
  if (!s.contains(e)) [[unlikely]]
    fail_missing(e, "remove", kTypeName<T>);
  s.remove(e);
}

template <class T>
bool Registry::has(Entity e) const {
  using Plain = std::remove_const_t<T>;
  check_usable(e, "has", kTypeName<Plain>);
  check_access(component_info<Plain>(), false, "has");
  const ComponentStorage<Plain>* s = find_storage<Plain>();
  return s != nullptr && s->contains(e);
}

template <class T>
T* Registry::find_for(Entity e, std::string_view op) {
  using Plain = std::remove_const_t<T>;
  check_usable(e, op, kTypeName<Plain>);
  check_access(component_info<Plain>(), !std::is_const_v<T>, op);
  return storage<Plain>().find(e);
}

template <class T>
const T* Registry::find_for(Entity e, std::string_view op) const {
  using Plain = std::remove_const_t<T>;
  check_usable(e, op, kTypeName<Plain>);
  check_access(component_info<Plain>(), false, op);
  const ComponentStorage<Plain>* s = find_storage<Plain>();
  return s ? s->find(e) : nullptr;
}

template <class T>
T* Registry::try_get(Entity e) {
  return find_for<T>(e, "try_get");
}

template <class T>
const T* Registry::try_get(Entity e) const {
  return find_for<T>(e, "try_get");
}

template <class T>
T& Registry::get(Entity e) {
  T* c = find_for<T>(e, "get");
  if (c == nullptr) [[unlikely]]
    fail_missing(e, "get", kTypeName<std::remove_const_t<T>>);
  return *c;
}

template <class T>
const T& Registry::get(Entity e) const {
  const T* c = find_for<T>(e, "get");
  if (c == nullptr) [[unlikely]]
    fail_missing(e, "get", kTypeName<std::remove_const_t<T>>);
  return *c;
}

template <class... Ts>
View<Ts...> Registry::view() {
  (check_access(component_info<Ts>(), !std::is_const_v<Ts>, "view"), ...);
  return View<Ts...>(&iteration_depth_, &storage<std::remove_const_t<Ts>>()...);
}

}  // namespace penumbra::ecs
