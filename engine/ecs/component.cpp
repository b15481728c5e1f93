#include "ecs/component.h"

#include <atomic>

namespace penumbra::ecs {

ComponentId detail::next_component_id() {
  static std::atomic<ComponentId> next{0};
  return next.fetch_add(1, std::memory_order_relaxed);
}

std::string ComponentSet::names() const {
  if (items.empty()) return "-";
  std::string out;
  for (const ComponentInfo& c : items) {
    if (!out.empty()) out += ", ";
    out += c.name;
  }
  return out;
}

}  // namespace penumbra::ecs
