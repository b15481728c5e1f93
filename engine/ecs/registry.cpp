#include "ecs/registry.h"

namespace penumbra::ecs {

namespace {

// The system running on this thread and the registry it runs on (a thread
// runs at most one system at a time; a test may hold several registries).
thread_local const Registry* t_registry = nullptr;
thread_local const SystemAccess* t_system = nullptr;

std::string op_name(std::string_view op, std::string_view component) {
  std::string out(op);
  if (!component.empty()) out += "<" + std::string(component) + ">";
  return out;
}

}  // namespace

Registry::Registry(Registry&& other) noexcept
    : slots_(std::move(other.slots_)),
      free_slots_(std::move(other.free_slots_)),
      alive_count_(other.alive_count_),
      storages_(std::move(other.storages_)),
      iteration_depth_(other.iteration_depth_.load()),
      systems_running_(other.systems_running_.load()) {}

Registry& Registry::operator=(Registry&& other) noexcept {
  slots_ = std::move(other.slots_);
  free_slots_ = std::move(other.free_slots_);
  alive_count_ = other.alive_count_;
  storages_ = std::move(other.storages_);
  iteration_depth_ = other.iteration_depth_.load();
  systems_running_ = other.systems_running_.load();
  return *this;
}

void Registry::set_running_system(const SystemAccess* system) {
  if (system != nullptr) {
    PENUMBRA_ASSERT(t_system == nullptr, "Registry: system '" + std::string(system->name) +
                                             "' started on a thread that still runs system '" +
                                             std::string(t_system ? t_system->name : "") + "'");
    t_registry = this;
    t_system = system;
    systems_running_.fetch_add(1, std::memory_order_relaxed);
  } else if (t_registry == this) {
    t_registry = nullptr;
    t_system = nullptr;
    systems_running_.fetch_sub(1, std::memory_order_relaxed);
  }
}

const SystemAccess* Registry::running_system() const { return t_registry == this ? t_system : nullptr; }

void Registry::ensure_storage(const ComponentInfo& info) {
  PENUMBRA_ASSERT(info.make_storage != nullptr,
                  "Registry::ensure_storage: " + std::string(info.name) + " has no storage factory");
  if (info.id >= storages_.size()) storages_.resize(info.id + 1);
  if (!storages_[info.id]) storages_[info.id].reset(info.make_storage());
}

Entity Registry::create() {
  check_structural("create", kNullEntity, {});
  uint32_t index;
  if (!free_slots_.empty()) {
    index = free_slots_.back();
    free_slots_.pop_back();
  } else {
    PENUMBRA_ASSERT(slots_.size() <= Entity::kMaxIndex,
                    "Registry::create: all " + std::to_string(Entity::kMaxIndex + 1) + " entity slots are in use or retired");
    index = static_cast<uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  slots_[index].alive = true;
  ++alive_count_;
  return Entity::from_parts(index, slots_[index].generation);
}

void Registry::destroy(Entity e) {
  check_usable(e, "destroy", {});
  check_structural("destroy", e, {});
  for (const std::unique_ptr<StorageBase>& s : storages_)
    if (s && s->contains(e)) s->remove(e);
  Slot& slot = slots_[e.index()];
  slot.alive = false;
  slot.generation = static_cast<uint16_t>(slot.generation + 1);
  --alive_count_;
  // A slot that has used up its generations is retired instead of wrapping to
  // 0, where stale ids from its first life would look alive again.
  if (slot.generation <= Entity::kMaxGeneration) free_slots_.push_back(e.index());
}

std::string Registry::explain(Entity e) const {
  if (e.is_null()) return "the null entity names no entity";
  if (e.is_pending())
    return to_string(e) + " was made by CommandBuffer::create and exists only once that buffer is applied";
  const std::string name = to_string(e);
  const uint32_t i = e.index();
  if (i >= slots_.size()) return name + " was never created by this registry";
  const Slot& slot = slots_[i];
  if (slot.alive && slot.generation == e.generation()) return name + " is alive";
  if (e.generation() > slot.generation) return name + " was never created by this registry (slot " +
                                               std::to_string(i) + " is at gen " + std::to_string(slot.generation) + ")";
  std::string now = slot.alive ? "now holds " + to_string(Entity::from_parts(i, slot.generation))
                    : slot.generation > Entity::kMaxGeneration ? "is retired"
                                                               : "is free";
  return name + " is stale: it was destroyed and slot " + std::to_string(i) + " " + now;
}

const StorageBase* Registry::find_storage(ComponentId id) const {
  return id < storages_.size() ? storages_[id].get() : nullptr;
}

bool Registry::has_component(ComponentId id, Entity e) const {
  const StorageBase* s = find_storage(id);
  check_usable(e, "has", s ? s->info().name : std::string_view{});
  if (s != nullptr) check_access(s->info(), false, "has");
  return s != nullptr && s->contains(e);
}

void Registry::remove_component(ComponentId id, Entity e) {
  StorageBase* s = id < storages_.size() ? storages_[id].get() : nullptr;
  const std::string name = s ? std::string(s->info().name) : "component #" + std::to_string(id);
  check_usable(e, "remove", name);
  check_structural("remove", e, name);
  if (s == nullptr || !s->contains(e)) fail_missing(e, "remove", name);
  s->remove(e);
}

void Registry::check_declared(const SystemAccess& running, const ComponentInfo& c, bool write,
                              std::string_view op) const {
  const bool declared_write = running.writes && running.writes->contains(c.id);
  const bool declared_read = running.reads && running.reads->contains(c.id);
  if (declared_write || (!write && declared_read)) return;
  const std::string what = op_name(op, c.name);
  const std::string system = "system '" + std::string(running.name) + "'";
  if (declared_read)
    assert_failed("declared write access", system + ": " + what + " writes " + std::string(c.name) +
                  ", which the system declares read-only; use " + op_name(op, "const " + std::string(c.name)) +
                  " or add it to .writes", __FILE__, __LINE__);
  assert_failed("declared access", system + ": " + what + " touches " + std::string(c.name) +
                ", which the system does not declare; add it to .reads or .writes so the schedule can order it",
                __FILE__, __LINE__);
}

void Registry::fail_unusable(Entity e, std::string_view op, std::string_view component) const {
  assert_failed("alive(entity)", op_name(op, component) + ": " + explain(e), __FILE__, __LINE__);
}

void Registry::fail_structural(std::string_view op, Entity e, std::string_view component) const {
  std::string what = op_name(op, component) + "(" + (e.is_null() ? std::string() : to_string(e)) + ")";
  if (systems_running_.load(std::memory_order_relaxed) != 0)
    assert_failed("no structural change in a system", what + " during system '" +
                  std::string(running_system() ? running_system()->name : "(on another thread)") +
                  "': structural changes in a phase go through the system's CommandBuffer, applied at the "
                  "phase boundary", __FILE__, __LINE__);
  assert_failed("no structural change while iterating", what + " while a view is iterating: it would move "
                "components under the loop; record it in a CommandBuffer and apply it after the loop",
                __FILE__, __LINE__);
}

void Registry::fail_missing(Entity e, std::string_view op, std::string_view component) const {
  assert_failed("has component", op_name(op, component) + ": " + to_string(e) + " has no " + std::string(component),
                __FILE__, __LINE__);
}

void Registry::fail_duplicate(Entity e, std::string_view component) const {
  assert_failed("no duplicate component", op_name("add", component) + ": " + to_string(e) + " already has a " +
                std::string(component) + " (add_or_replace overwrites)", __FILE__, __LINE__);
}

}  // namespace penumbra::ecs
