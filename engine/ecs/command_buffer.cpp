#include "ecs/command_buffer.h"

namespace penumbra::ecs {

namespace {

const char* op_name(int op) {
  static const char* const names[] = {"create", "destroy", "add", "remove"};
  return names[op];
}

}  // namespace

Entity CommandBuffer::create() {
  PENUMBRA_ASSERT(pending_count_ <= Entity::kMaxIndex, "CommandBuffer '" + label_ + "': too many creates in one buffer");
  Entity pending = Entity::pending(pending_count_++);
  commands_.push_back({Op::Create, pending, {}, 0});
  return pending;
}

void CommandBuffer::destroy(Entity e) {
  check_target(e, "destroy", {});
  commands_.push_back({Op::Destroy, e, {}, 0});
}

void CommandBuffer::check_target(Entity e, std::string_view op, std::string_view component) const {
  if (!e.is_null() && (!e.is_pending() || e.index() < pending_count_)) [[likely]]
    return;
  std::string what = "CommandBuffer '" + label_ + "': " + std::string(op) +
                     (component.empty() ? "" : "<" + std::string(component) + ">");
  PENUMBRA_ASSERT(!e.is_null(), what + "(null entity)");
  PENUMBRA_ASSERT(false, what + "(" + to_string(e) + "): that pending id was not made by this buffer (it has made " +
                             std::to_string(pending_count_) +
                             "); pending ids are local to the buffer that created them");
}

std::string CommandBuffer::describe(size_t position, Entity target) const {
  const Command& c = commands_[position];
  std::string what = op_name(static_cast<int>(c.op));
  if (c.op == Op::Add || c.op == Op::Remove) what += "<" + std::string(c.component.name) + ">";
  std::string entity = to_string(c.entity);
  if (c.entity != target) entity += " (now " + to_string(target) + ")";
  return "CommandBuffer '" + label_ + "' command " + std::to_string(position + 1) + " of " +
         std::to_string(commands_.size()) + ", " + what + "(" + entity + ")";
}

std::vector<Entity> CommandBuffer::apply(Registry& registry) {
  PENUMBRA_ASSERT(registry.running_system() == nullptr && !registry.iterating(),
                  "CommandBuffer '" + label_ + "': apply() inside a system or a view loop; buffers are applied "
                  "at phase boundaries");
  std::vector<Entity> created;
  created.reserve(pending_count_);
  for (size_t i = 0; i < commands_.size(); ++i) {
    const Command& c = commands_[i];
    if (c.op == Op::Create) {
      created.push_back(registry.create());
      continue;
    }
    // Recording checked that a pending id's create came earlier in this buffer.
    const Entity target = c.entity.is_pending() ? created[c.entity.index()] : c.entity;
    PENUMBRA_ASSERT(registry.alive(target), describe(i, target) + ": " + registry.explain(target));
    switch (c.op) {
      case Op::Destroy:
        registry.destroy(target);
        break;
      case Op::Add:
        PENUMBRA_ASSERT(!registry.has_component(c.component.id, target),
                        describe(i, target) + ": the entity already has a " + std::string(c.component.name));
        pools_[c.component.id]->add_to(registry, target, c.value_slot);
        break;
      case Op::Remove:
        PENUMBRA_ASSERT(registry.has_component(c.component.id, target),
                        describe(i, target) + ": the entity has no " + std::string(c.component.name));
        registry.remove_component(c.component.id, target);
        break;
      case Op::Create:
        break;
    }
  }
  clear();
  return created;
}

void CommandBuffer::clear() {
  commands_.clear();
  for (std::unique_ptr<ValuePool>& pool : pools_)
    if (pool) pool->clear();
  pending_count_ = 0;
}

}  // namespace penumbra::ecs
