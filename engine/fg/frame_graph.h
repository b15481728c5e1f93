#pragma once
// The frame graph: passes declare what they read and write; compile() culls
// what no sink needs, orders the rest, computes lifetimes, backs transients
// from a pool and derives one barrier batch per pass; execute() runs it on a
// Backend. Rebuilt every frame (reset(), then add the passes again); the
// transient pool and the frame index persist.
//
//   struct Shade { ImageHandle color; ImageHandle shadow; };
//   const Shade& s = graph.add_pass<Shade>("shade",
//       [&](PassBuilder& b, Shade& d) {
//         d.shadow = b.read(shadow, Use::SampledRead, Stage::Fragment);
//         d.color = b.write(swapchain, Use::ColorAttachment);
//       },
//       [](const Shade& d, PassContext& ctx) { ... ctx.image(d.color).handle ... });
//   graph.present(s.color);
#include <concepts>
#include <map>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/result.h"
#include "fg/backend.h"
#include "fg/compiled.h"
#include "fg/handles.h"
#include "fg/nodes.h"
#include "fg/pass_builder.h"
#include "fg/pass_context.h"
#include "fg/resources.h"
#include "fg/timing.h"
#include "fg/transient_pool.h"

namespace penumbra::fg {

class FrameGraph {
 public:
  explicit FrameGraph(uint32_t pool_max_idle_frames = 3) : pool_(pool_max_idle_frames) {}
  ~FrameGraph();
  FrameGraph(const FrameGraph&) = delete;
  FrameGraph& operator=(const FrameGraph&) = delete;

  // setup(PassBuilder&, Data&) runs now; execute(const Data&, PassContext&)
  // runs in execute() if the pass survives culling. Pass names are unique.
  template <class Data, class Setup, class Execute>
    requires std::invocable<Setup&, PassBuilder&, Data&> &&
             std::invocable<Execute&, const Data&, PassContext&>
  const Data& add_pass(std::string_view name, Setup&& setup, Execute&& execute) {
    auto node = std::make_unique<detail::TypedPassNode<Data, std::decay_t<Execute>>>(
        std::decay_t<Execute>(std::forward<Execute>(execute)));
    Data& data = node->data;
    const uint32_t index = begin_pass(name, std::move(node));
    PassBuilder builder(*this, index);
    setup(builder, data);
    return data;
  }

  // Transients: contents undefined at first use; backed by the pool.
  ImageHandle create_image(std::string_view name, const ImageDesc& desc);
  BufferHandle create_buffer(std::string_view name, const BufferDesc& desc);
  // External objects (swapchain image, persistent buffer) as opaque backend
  // handles, with the state they are in now and, optionally, the state they
  // must be left in (a final barrier is added after their last use).
  ImageHandle import_image(std::string_view name, const ImageDesc& desc, uint64_t physical,
                           ResourceState initial, std::optional<ResourceState> final_state = std::nullopt);
  BufferHandle import_buffer(std::string_view name, const BufferDesc& desc, uint64_t physical,
                             ResourceState initial, std::optional<ResourceState> final_state = std::nullopt);

  // Persistent (history) resources: objects whose contents outlive the frame
  // (kept points, kept static maps, skinned vertices). The graph imports one
  // in the state the last compiled frame that used it left it in and, after
  // this frame compiles, remembers the state it ends in, by name, across
  // reset(); no end-state bookkeeping in the pass's owner. The first import,
  // or one whose physical object or description changed since (it was
  // reallocated), starts undefined: contents discarded.
  ImageHandle import_persistent_image(std::string_view name, const ImageDesc& desc, uint64_t physical);
  BufferHandle import_persistent_buffer(std::string_view name, const BufferDesc& desc, uint64_t physical);
  // Forgets every remembered state (the owner destroyed its objects).
  void clear_history() { history_.clear(); }

  // Sinks: what the frame is for. present() needs an imported image and ends
  // it in Layout::Present. read_back() keeps the writers of this version alive;
  // an imported buffer without a final state ends in HostRead.
  void present(ImageHandle image);
  void read_back(ImageHandle image);
  void read_back(BufferHandle buffer);
  // Records that a system chose not to add pass `name` this frame (its
  // output from an earlier frame still holds, e.g. cached points), so the
  // plan and the timings show it skipped, beside the culled ones.
  void skip_pass(std::string_view name, std::string_view reason);
  // The system adding the passes that follow (the ECS schedule's Render
  // phase sets it around each of its systems); plans, traces and the
  // schedule's printout name it beside each pass. Empty: no owner.
  void set_pass_owner(std::string_view owner) { state_.owner = std::string(owner); }
  // Order `before` ahead of `after` (both must exist). Ordering only: it
  // keeps nothing alive.
  void add_dependency(std::string_view before, std::string_view after);

  // The numbered recipe in compiler.cpp. Fails (with the passes named) on a
  // dependency cycle; misuse during setup asserts instead.
  [[nodiscard]] Status compile();
  // Runs the compiled frame: see backend.h for the call sequence.
  void execute(Backend& backend);
  // Asks the backend again for GPU times of the last executed frame (e.g.
  // after waiting for its fence).
  void collect_gpu_timings(Backend& backend);
  // Next frame: drops passes and resources (handles become invalid), keeps the pool.
  void reset();
  // Destroys every pooled object; call before the backend goes away.
  void release_transients(Backend& backend);

  uint64_t frame_index() const { return state_.frame; }
  bool is_compiled() const { return state_.compiled; }
  const CompiledGraph& compiled() const;
  // Whether a pass of that name was added this frame.
  bool has_pass(std::string_view name) const;
  // The newest version declared so far this frame of the image named `name`
  // (a capture or debugging tool's way to a resource it did not create);
  // invalid when there is none.
  ImageHandle latest_image(std::string_view name) const;
  // The passes systems chose not to add this frame (skip_pass), in call order.
  const std::vector<CulledPass>& skipped() const { return state_.skipped; }
  const FrameTimings& last_timings() const { return timings_; }
  const TransientPool& pool() const { return pool_; }

  const ImageDesc& desc(ImageHandle image) const;
  const BufferDesc& desc(BufferHandle buffer) const;
  const std::string& name(ResourceId id) const;
  // The state a resource is left in (after compile): the final state if one
  // was given, else its last use. Feed it as next frame's initial state.
  ResourceState end_state(ResourceId id) const;

 private:
  friend class PassBuilder;
  friend class PassContext;
  friend std::string plan_text(const FrameGraph& graph);
  friend std::string plan_dot(const FrameGraph& graph);
  uint32_t begin_pass(std::string_view name, std::unique_ptr<detail::PassNode> node);
  ResourceId add_resource(std::string_view name, bool is_image, bool imported);
  const detail::ResourceNode& checked(ResourceId id, uint32_t version, bool is_image, std::string_view what) const;
  void mark_sink(ResourceId id, uint32_t version, bool is_image, std::string_view what);
  void run_pass(CompiledPass& pass, Backend& backend);

  void remember_persistent();  // after compile
  detail::GraphState state_;
  std::map<std::string, detail::History, std::less<>> history_;  // by resource name (ordered: deterministic)
  TransientPool pool_;
  FrameTimings timings_;
};

}  // namespace penumbra::fg
