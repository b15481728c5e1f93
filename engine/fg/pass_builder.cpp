// Setup-time declarations. Every misuse asserts here, at the line that made
// it, naming the pass and the resource, rather than surfacing later as a
// wrong barrier.
#include "fg/pass_builder.h"

#include "fg/frame_graph.h"

namespace penumbra::fg {
namespace {

std::string version_name(const detail::ResourceNode& r, uint32_t version) {
  return "'" + r.name + "' v" + std::to_string(version);
}

std::string pass_of(const detail::GraphState& s, uint32_t pass) { return "'" + s.passes[pass]->name + "'"; }

}  // namespace

ImageHandle PassBuilder::create_image(std::string_view name, const ImageDesc& desc) {
  return graph_.create_image(name, desc);
}

BufferHandle PassBuilder::create_buffer(std::string_view name, const BufferDesc& desc) {
  return graph_.create_buffer(name, desc);
}

ImageHandle PassBuilder::read(ImageHandle image, Use use, Stage stage) {
  return ImageHandle{image.id, access(image.id, image.version, true, use, stage, false)};
}

BufferHandle PassBuilder::read(BufferHandle buffer, Use use, Stage stage) {
  return BufferHandle{buffer.id, access(buffer.id, buffer.version, false, use, stage, false)};
}

ImageHandle PassBuilder::write(ImageHandle image, Use use, Stage stage) {
  return ImageHandle{image.id, access(image.id, image.version, true, use, stage, true)};
}

BufferHandle PassBuilder::write(BufferHandle buffer, Use use, Stage stage) {
  return BufferHandle{buffer.id, access(buffer.id, buffer.version, false, use, stage, true)};
}

void PassBuilder::side_effect() { graph_.state_.passes[pass_]->side_effect = true; }

const ImageDesc& PassBuilder::desc(ImageHandle image) const { return graph_.desc(image); }
const BufferDesc& PassBuilder::desc(BufferHandle buffer) const { return graph_.desc(buffer); }

// Records one declaration and returns the version the pass leaves behind.
uint32_t PassBuilder::access(ResourceId id, uint32_t version, bool is_image, Use use, Stage stage, bool write) {
  detail::GraphState& s = graph_.state_;
  detail::PassNode& pass = *s.passes[pass_];
  const std::string who = "pass " + pass_of(s, pass_);
  const std::string verb = write ? "write()" : "read()";
  graph_.checked(id, version, is_image, who + " " + verb);
  detail::ResourceNode& r = s.resources[id];
  const std::string what = who + " " + (write ? "writes " : "reads ") + version_name(r, version) + " as " + to_string(use);

  // The use must fit the resource and the call.
  PENUMBRA_ASSERT(use != Use::Present && use != Use::HostRead,
                  what + ": Present and HostRead are final states; use FrameGraph::present()/read_back()");
  PENUMBRA_ASSERT(is_image ? valid_for_image(use) : valid_for_buffer(use),
                  what + ": not a use for " + (is_image ? "an image" : "a buffer"));
  PENUMBRA_ASSERT(is_write(use) == write, what + ": " + to_string(use) + " is a " +
                                              (is_write(use) ? "write; declare it with write()" : "read; declare it with read()"));
  if (is_image) {
    const bool depth_use = use == Use::DepthAttachmentWrite || use == Use::DepthAttachmentRead;
    PENUMBRA_ASSERT(!depth_use || is_depth(r.image.format), what + ": the image is not a depth format");
    PENUMBRA_ASSERT(use != Use::ColorAttachment || !is_depth(r.image.format), what + ": the image is a depth format");
  }
  if (stage == Stage::None) stage = default_stage(use);
  PENUMBRA_ASSERT(stage != Stage::None, what + ": say in which shader stage (Stage::Vertex, Fragment, Compute...)");
  const ResourceState state{use_bit(use), stage, is_image ? layout_for(use) : Layout::Undefined};

  // A second declaration of the same resource in this pass merges into the first.
  for (ResourceAccess& a : pass.accesses) {
    if (a.resource != id) continue;
    PENUMBRA_ASSERT(version == a.version_read || version == a.version_written,
                    what + ": the pass already declared " + version_name(r, a.version_read));
    PENUMBRA_ASSERT(!is_image || a.state.layout == state.layout,
                    what + " (" + to_string(state.layout) + ") but also as " + describe_uses(a.state.uses) + " (" +
                        to_string(a.state.layout) + "); a pass sees an image in one layout");
    a.state.uses |= state.uses;
    a.state.stages |= state.stages;
    if (write && !a.writes) {
      const uint32_t latest = static_cast<uint32_t>(r.versions.size() - 1);
      PENUMBRA_ASSERT(a.version_read == latest, what + ": stale, " + version_name(r, latest) + " exists");
      a.writes = true;
      a.version_written = latest + 1;
      r.versions.emplace_back().producer = pass_;
    }
    return write ? a.version_written : version;
  }

  // A new declaration must name the latest version: an older one is stale.
  const uint32_t latest = static_cast<uint32_t>(r.versions.size() - 1);
  if (version != latest) {
    const uint32_t writer = r.versions[version + 1].producer;
    PENUMBRA_ASSERT(false, who + " uses stale handle " + version_name(r, version) + ": pass " + pass_of(s, writer) +
                               " wrote v" + std::to_string(version + 1) + " and the latest is v" +
                               std::to_string(latest) + "; use the handle write() returned");
  }
  PENUMBRA_ASSERT(write || r.imported || r.versions[version].producer != kNoPass,
                  what + ", but nothing wrote it: a transient's contents are undefined until a pass writes them");

  ResourceAccess a;
  a.resource = id;
  a.name = r.name;
  a.is_image = is_image;
  a.version_read = version;
  a.version_written = version;
  a.writes = write;
  a.state = state;
  // Reading, or writing over (which keeps the contents), depends on the version's producer.
  r.versions[version].readers.push_back(pass_);
  if (write) {
    a.version_written = version + 1;
    r.versions.emplace_back().producer = pass_;
  }
  pass.accesses.push_back(a);
  s.compiled = false;
  return a.version_written;
}

}  // namespace penumbra::fg
