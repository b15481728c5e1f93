// Declaring the graph: resources, sinks, explicit dependencies, reset. The
// compile steps are in compiler.cpp and barriers.cpp, execution in executor.cpp.
#include "fg/frame_graph.h"

#include "core/log.h"

namespace penumbra::fg {

FrameGraph::~FrameGraph() {
  if (pool_.realized_count() > 0) {
    PENUMBRA_WARN("frame graph destroyed holding %u pooled GPU objects; call release_transients() first",
                  pool_.realized_count());
  }
}

uint32_t FrameGraph::begin_pass(std::string_view name, std::unique_ptr<detail::PassNode> node) {
  for (const auto& pass : state_.passes) {
    PENUMBRA_ASSERT(pass->name != name, "two passes are named '" + std::string(name) + "'; pass names are unique");
  }
  state_.compiled = false;
  node->name = std::string(name);
  node->owner = state_.owner;
  node->declaration = static_cast<uint32_t>(state_.passes.size());
  state_.passes.push_back(std::move(node));
  return state_.passes.back()->declaration;
}

ResourceId FrameGraph::add_resource(std::string_view name, bool is_image, bool imported) {
  for (const auto& r : state_.resources) {
    PENUMBRA_ASSERT(r.name != name, "two resources are named '" + std::string(name) + "'; resource names are unique");
  }
  state_.compiled = false;
  detail::ResourceNode node;
  node.name = std::string(name);
  node.is_image = is_image;
  node.imported = imported;
  state_.resources.push_back(std::move(node));
  return static_cast<ResourceId>(state_.resources.size() - 1);
}

const detail::ResourceNode& FrameGraph::checked(ResourceId id, uint32_t version, bool is_image,
                                                std::string_view what) const {
  const std::string kind = is_image ? "image" : "buffer";
  PENUMBRA_ASSERT(id < state_.resources.size(), std::string(what) + ": invalid or out-of-date " + kind +
                                                    " handle (id " + std::to_string(id) + "; was the graph reset?)");
  const detail::ResourceNode& r = state_.resources[id];
  PENUMBRA_ASSERT(r.is_image == is_image, std::string(what) + ": handle names '" + r.name + "', which is not an " + kind);
  PENUMBRA_ASSERT(version < r.versions.size(), std::string(what) + ": '" + r.name + "' has no version v" +
                                                   std::to_string(version));
  return r;
}

ImageHandle FrameGraph::create_image(std::string_view name, const ImageDesc& desc) {
  PENUMBRA_ASSERT(desc.format != Format::Undefined && desc.width > 0 && desc.height > 0 && desc.layers > 0,
                  "image '" + std::string(name) + "' has an empty or formatless descriptor");
  const ResourceId id = add_resource(name, true, false);
  state_.resources[id].image = desc;
  return ImageHandle{id, 0};
}

BufferHandle FrameGraph::create_buffer(std::string_view name, const BufferDesc& desc) {
  PENUMBRA_ASSERT(desc.size > 0, "buffer '" + std::string(name) + "' has size 0");
  const ResourceId id = add_resource(name, false, false);
  state_.resources[id].buffer = desc;
  return BufferHandle{id, 0};
}

ImageHandle FrameGraph::import_image(std::string_view name, const ImageDesc& desc, uint64_t physical,
                                     ResourceState initial, std::optional<ResourceState> final_state) {
  PENUMBRA_ASSERT(physical != 0, "imported image '" + std::string(name) + "' has no physical handle");
  const ResourceId id = add_resource(name, true, true);
  detail::ResourceNode& r = state_.resources[id];
  r.image = desc;
  r.physical = physical;
  r.initial = initial;
  r.final_state = final_state;
  return ImageHandle{id, 0};
}

BufferHandle FrameGraph::import_buffer(std::string_view name, const BufferDesc& desc, uint64_t physical,
                                       ResourceState initial, std::optional<ResourceState> final_state) {
  PENUMBRA_ASSERT(physical != 0, "imported buffer '" + std::string(name) + "' has no physical handle");
  const ResourceId id = add_resource(name, false, true);
  detail::ResourceNode& r = state_.resources[id];
  r.buffer = desc;
  r.physical = physical;
  r.initial = ResourceState{initial.uses, initial.stages, Layout::Undefined};  // buffers have no layout
  if (final_state) r.final_state = ResourceState{final_state->uses, final_state->stages, Layout::Undefined};
  return BufferHandle{id, 0};
}

ImageHandle FrameGraph::import_persistent_image(std::string_view name, const ImageDesc& desc, uint64_t physical) {
  ResourceState initial = ResourceState::undefined();
  const auto found = history_.find(name);
  if (found != history_.end() && found->second.is_image && found->second.physical == physical &&
      found->second.image == desc)
    initial = found->second.state;
  const ImageHandle handle = import_image(name, desc, physical, initial);
  state_.resources[handle.id].persistent = true;
  return handle;
}

BufferHandle FrameGraph::import_persistent_buffer(std::string_view name, const BufferDesc& desc, uint64_t physical) {
  ResourceState initial = ResourceState::undefined();
  const auto found = history_.find(name);
  if (found != history_.end() && !found->second.is_image && found->second.physical == physical &&
      found->second.buffer == desc)
    initial = found->second.state;
  const BufferHandle handle = import_buffer(name, desc, physical, initial);
  state_.resources[handle.id].persistent = true;
  return handle;
}

void FrameGraph::remember_persistent() {
  for (size_t id = 0; id < state_.resources.size(); ++id) {
    const detail::ResourceNode& r = state_.resources[id];
    if (!r.persistent) continue;
    history_[r.name] = detail::History{r.physical, r.is_image, r.image, r.buffer,
                                       end_state(static_cast<ResourceId>(id))};
  }
}

void FrameGraph::mark_sink(ResourceId id, uint32_t version, bool is_image, std::string_view what) {
  checked(id, version, is_image, what);
  detail::ResourceNode& r = state_.resources[id];
  const uint32_t latest = static_cast<uint32_t>(r.versions.size() - 1);
  PENUMBRA_ASSERT(version == latest, std::string(what) + " got stale handle '" + r.name + "' v" +
                                         std::to_string(version) + ": v" + std::to_string(latest) +
                                         " is the latest; use the handle write() returned");
  state_.compiled = false;
  r.versions[version].sink = true;
}

void FrameGraph::present(ImageHandle image) {
  mark_sink(image.id, image.version, true, "present()");
  detail::ResourceNode& r = state_.resources[image.id];
  PENUMBRA_ASSERT(r.imported, "present() needs an imported image (a swapchain image); '" + r.name + "' is transient");
  const ResourceState present_state = ResourceState::of(Use::Present);
  PENUMBRA_ASSERT(!r.final_state || *r.final_state == present_state,
                  "present() of '" + r.name + "', which was imported with another final state");
  r.final_state = present_state;
}

void FrameGraph::read_back(ImageHandle image) { mark_sink(image.id, image.version, true, "read_back()"); }

void FrameGraph::read_back(BufferHandle buffer) {
  mark_sink(buffer.id, buffer.version, false, "read_back()");
  detail::ResourceNode& r = state_.resources[buffer.id];
  if (r.imported && !r.final_state) r.final_state = ResourceState::of(Use::HostRead);
}

void FrameGraph::add_dependency(std::string_view before, std::string_view after) {
  auto find = [&](std::string_view name) {
    for (const auto& pass : state_.passes) {
      if (pass->name == name) return pass->declaration;
    }
    PENUMBRA_ASSERT(false, "add_dependency(): no pass named '" + std::string(name) + "'");
    return kNoPass;
  };
  const uint32_t b = find(before);
  const uint32_t a = find(after);
  PENUMBRA_ASSERT(a != b, "add_dependency(): pass '" + std::string(before) + "' cannot run before itself");
  state_.compiled = false;
  state_.dependencies.emplace_back(b, a);
}

void FrameGraph::skip_pass(std::string_view name, std::string_view reason) {
  state_.skipped.push_back(
      CulledPass{static_cast<uint32_t>(state_.passes.size()), std::string(name), std::string(reason), state_.owner});
}

bool FrameGraph::has_pass(std::string_view name) const {
  for (const auto& pass : state_.passes)
    if (pass->name == name) return true;
  return false;
}

ImageHandle FrameGraph::latest_image(std::string_view name) const {
  for (size_t id = 0; id < state_.resources.size(); ++id) {
    const detail::ResourceNode& r = state_.resources[id];
    if (r.is_image && r.name == name)
      return {static_cast<ResourceId>(id), static_cast<uint32_t>(r.versions.size() - 1)};
  }
  return {};
}

void FrameGraph::reset() {
  state_.owner.clear();
  state_.skipped.clear();
  state_.passes.clear();
  state_.resources.clear();
  state_.dependencies.clear();
  state_.result = CompiledGraph{};
  state_.compiled = false;
  ++state_.frame;
}

void FrameGraph::release_transients(Backend& backend) { pool_.release_all(backend); }

const CompiledGraph& FrameGraph::compiled() const {
  PENUMBRA_ASSERT(state_.compiled, "the frame graph has not been compiled (call compile() after adding passes)");
  return state_.result;
}

const ImageDesc& FrameGraph::desc(ImageHandle image) const {
  return checked(image.id, image.version, true, "desc()").image;
}

const BufferDesc& FrameGraph::desc(BufferHandle buffer) const {
  return checked(buffer.id, buffer.version, false, "desc()").buffer;
}

const std::string& FrameGraph::name(ResourceId id) const {
  PENUMBRA_ASSERT(id < state_.resources.size(), "name(): no resource with id " + std::to_string(id));
  return state_.resources[id].name;
}

ResourceState FrameGraph::end_state(ResourceId id) const {
  const CompiledGraph& c = compiled();
  PENUMBRA_ASSERT(id < c.resources.size(), "end_state(): no resource with id " + std::to_string(id));
  return c.resources[id].end_state;
}

}  // namespace penumbra::fg
