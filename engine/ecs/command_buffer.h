#pragma once
// Deferred structural changes. Systems (and any loop over a view) record
// create / destroy / add / remove here instead of changing the Registry under
// their feet; apply() replays the commands in recorded order at a phase
// boundary. Schedule gives every system its own buffer and applies them in
// system declaration order, so the result does not depend on which system
// happened to run first.
//
// create() returns a *pending* id: later commands in the same buffer may use it
// (add components, destroy it), and apply() maps it to the entity it creates.
// The Registry rejects pending ids, and they mean nothing to another buffer or
// after apply(); apply() returns the real ids, in create() order.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ecs/component.h"
#include "ecs/entity.h"
#include "ecs/registry.h"

namespace penumbra::ecs {

class CommandBuffer {
 public:
  // `label` names the buffer in assertion messages; Schedule uses the system's name.
  explicit CommandBuffer(std::string label = "unnamed") : label_(std::move(label)) {}
  CommandBuffer(CommandBuffer&&) = default;
  CommandBuffer& operator=(CommandBuffer&&) = default;

  Entity create();
  void destroy(Entity e);
  template <Component T>
  void add(Entity e, T value);
  template <Component T>
  void remove(Entity e);

  // Replays every command in recorded order, then clears the buffer. A
  // command whose target is not alive at that point, an add of a component
  // the entity already has or a remove of one it lacks asserts, naming this
  // buffer, the command's position and the entity. Returns the created
  // entities: pending entity #k became result[k].
  std::vector<Entity> apply(Registry& registry);

  void clear();
  size_t size() const { return commands_.size(); }
  bool empty() const { return commands_.empty(); }
  const std::string& label() const { return label_; }

 private:
  enum class Op : uint8_t { Create, Destroy, Add, Remove };
  struct Command {
    Op op;
    Entity entity;            // may be pending
    ComponentInfo component;  // Add / Remove
    uint32_t value_slot = 0;  // Add: index into the component's value pool
  };
  // Values waiting to be added, one typed pool per component so recording
  // allocates nothing once the buffer has warmed up.
  struct ValuePool {
    virtual ~ValuePool() = default;
    virtual void add_to(Registry& registry, Entity e, uint32_t slot) = 0;
    virtual void clear() = 0;
  };
  template <Component T>
  struct ValuePoolOf final : ValuePool {
    std::vector<T> values;
    void add_to(Registry& registry, Entity e, uint32_t slot) override { registry.add<T>(e, std::move(values[slot])); }
    void clear() override { values.clear(); }
  };

  void check_target(Entity e, std::string_view op, std::string_view component) const;
  std::string describe(size_t position, Entity target) const;

  std::string label_;
  std::vector<Command> commands_;
  std::vector<std::unique_ptr<ValuePool>> pools_;  // indexed by ComponentId
  uint32_t pending_count_ = 0;
};

template <Component T>
void CommandBuffer::add(Entity e, T value) {
  check_target(e, "add", kTypeName<T>);
  const ComponentId id = component_id<T>();
  if (id >= pools_.size()) pools_.resize(id + 1);
  if (!pools_[id]) pools_[id] = std::make_unique<ValuePoolOf<T>>();
  std::vector<T>& values = static_cast<ValuePoolOf<T>&>(*pools_[id]).values;
  commands_.push_back({Op::Add, e, component_info<T>(), static_cast<uint32_t>(values.size())});
  values.push_back(std::move(value));
}

template <Component T>
void CommandBuffer::remove(Entity e) {
  check_target(e, "remove", kTypeName<T>);
  commands_.push_back({Op::Remove, e, component_info<T>(), 0});
}

}  // namespace penumbra::ecs
