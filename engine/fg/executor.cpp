// FrameGraph::execute() and what a pass sees while it runs (PassContext).
#include <chrono>

#include "fg/frame_graph.h"

namespace penumbra::fg {
namespace {

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void FrameGraph::execute(Backend& backend) {
  PENUMBRA_ASSERT(state_.compiled, "execute() needs a successful compile() of this frame's passes");
  CompiledGraph& c = state_.result;
  timings_ = FrameTimings{};
  timings_.frame_index = state_.frame;
  timings_.culled = c.culled;
  timings_.skipped = state_.skipped;
  timings_.cpu_begin_ms = now_ms();

  backend.begin_frame(state_.frame);
  for (CompiledPass& pass : c.passes) run_pass(pass, backend);
  for (Barrier& b : c.final_barriers) b.physical = state_.resources[b.resource].physical;
  backend.final_barriers(c.final_barriers);
  backend.end_frame();
  backend.collect_timings(timings_.passes);

  // The next frame's first barrier on each pooled object waits for this
  // frame's last use: of a shared slot, its last occupant's.
  std::vector<uint8_t> superseded(c.resources.size(), 0);
  for (const ResourceInfo& info : c.resources)
    if (info.aliases != kInvalidResource) superseded[info.aliases] = 1;
  for (const ResourceInfo& info : c.resources) {
    if (info.pool_slot >= 0 && !superseded[info.id])
      pool_.remember_state(static_cast<uint32_t>(info.pool_slot), info.end_state);
  }
  pool_.end_frame(state_.frame, backend);
}

void FrameGraph::run_pass(CompiledPass& pass, Backend& backend) {
  // Realize transients on first need, then give the barriers their objects.
  for (const ResourceAccess& a : pass.accesses) {
    detail::ResourceNode& r = state_.resources[a.resource];
    const int slot = state_.result.resources[a.resource].pool_slot;
    if (!r.imported && r.physical == 0) r.physical = pool_.realize(static_cast<uint32_t>(slot), backend);
  }
  for (Barrier& b : pass.barriers) b.physical = state_.resources[b.resource].physical;

  backend.barriers(pass, pass.barriers);
  backend.begin_pass(pass);
  PassContext ctx(*this, pass, backend);
  const double start = now_ms();
  state_.passes[pass.declaration]->run(ctx);
  const double end = now_ms();
  backend.end_pass(pass);
  timings_.passes.push_back(PassTiming{pass.name, end - start, 0.0, GpuClock::None, start - timings_.cpu_begin_ms});
}

void FrameGraph::collect_gpu_timings(Backend& backend) { backend.collect_timings(timings_.passes); }

const ResourceAccess& PassContext::declared(ResourceId id, uint32_t version, bool is_image) const {
  const auto& resources = graph_.state_.resources;
  PENUMBRA_ASSERT(id < resources.size(), "pass '" + pass_.name + "' used an invalid handle in execute");
  const detail::ResourceNode& r = resources[id];
  PENUMBRA_ASSERT(r.is_image == is_image, "pass '" + pass_.name + "': '" + r.name + "' is not an " +
                                              (is_image ? "image" : "buffer"));
  const std::string what = "pass '" + pass_.name + "' accesses '" + r.name + "' v" + std::to_string(version) +
                           " in execute";
  for (const ResourceAccess& a : pass_.accesses) {
    if (a.resource != id) continue;
    const std::string declared_as = a.writes ? "v" + std::to_string(a.version_read) + " -> v" +
                                                   std::to_string(a.version_written) + " (write)"
                                             : "v" + std::to_string(a.version_read) + " (read)";
    PENUMBRA_ASSERT(version == a.version_read || version == a.version_written,
                    what + " but declared it in setup as " + declared_as);
    return a;
  }
  PENUMBRA_ASSERT(false, what + " but did not declare it in setup");
  return pass_.accesses.front();  // unreachable
}

PhysicalImage PassContext::image(ImageHandle handle) const {
  const ResourceAccess& a = declared(handle.id, handle.version, true);
  const detail::ResourceNode& r = graph_.state_.resources[handle.id];
  return PhysicalImage{r.physical, r.image, a.state.layout, a.state.uses};
}

PhysicalBuffer PassContext::buffer(BufferHandle handle) const {
  const ResourceAccess& a = declared(handle.id, handle.version, false);
  const detail::ResourceNode& r = graph_.state_.resources[handle.id];
  return PhysicalBuffer{r.physical, r.buffer, a.state.uses};
}

}  // namespace penumbra::fg
