// The text plan and the Graphviz view of a compiled frame graph. Both walk
// only vectors in declaration or execution order, so they are byte-for-byte
// deterministic.
#include "fg/plan_dump.h"

#include "fg/frame_graph.h"

namespace penumbra::fg {
namespace {

std::string quoted(const std::string& name) { return "'" + name + "'"; }

std::string describe_access(const ResourceAccess& a) {
  std::string out = a.writes ? "write " : "read  ";
  out += quoted(a.name) + " v" + std::to_string(a.version_read);
  if (a.writes) out += " -> v" + std::to_string(a.version_written);
  return out + " as " + describe(a.state, a.is_image);
}

std::string pass_range(const ResourceInfo& r) {
  if (!r.used()) return "unused";
  return "passes " + std::to_string(r.first_pass) + ".." + std::to_string(r.last_pass);
}

void dump_barriers(std::string& out, const std::vector<Barrier>& batch, const std::string& indent) {
  if (batch.empty()) {
    out += indent + "barriers: none\n";
    return;
  }
  out += indent + "barriers:\n";
  for (const Barrier& b : batch) out += indent + "  " + describe(b) + "\n";
}

std::string describe_resource(const ResourceInfo& r, const detail::ResourceNode& node, const CompiledGraph& c) {
  std::string out = quoted(r.name) + (r.is_image ? " image " : " buffer ") + (r.imported ? "imported " : "transient ");
  out += (r.is_image ? describe(r.image) : describe(r.buffer)) + ": " + pass_range(r);
  out += ", v0..v" + std::to_string(r.versions - 1);
  if (r.used()) out += ", uses " + describe_uses(r.uses);
  for (size_t v = 0; v < node.versions.size(); ++v) {
    if (node.versions[v].sink) out += ", sink v" + std::to_string(v);
  }
  if (r.imported) {
    out += ", initial " + describe(r.initial, r.is_image);
    if (node.final_state) out += ", final " + describe(*node.final_state, r.is_image);
  } else if (r.pool_slot >= 0) {
    out += ", pool slot " + std::to_string(r.pool_slot) + (r.pool_reused ? " (reused)" : " (new)");
    if (r.aliases != kInvalidResource)
      out += ", aliases " + quoted(c.resources[r.aliases].name) + (r.aliases_memory ? " (its memory)" : "");
  }
  return out;
}

}  // namespace

std::string describe(const Barrier& b) {
  return quoted(b.name) + " " + describe(b.src, b.is_image) + " -> " + describe(b.dst, b.is_image);
}

std::string plan_text(const FrameGraph& graph) {
  const CompiledGraph& c = graph.compiled();
  const detail::GraphState& s = graph.state_;
  std::string out = "frame graph plan, frame " + std::to_string(graph.frame_index()) + ": " +
                    std::to_string(c.passes.size()) + " passes executed, " + std::to_string(c.culled.size()) +
                    " culled\n\nexecution order:\n";
  for (const CompiledPass& p : c.passes) {
    out += "  [" + std::to_string(p.index) + "] " + p.name + " (declared " + std::to_string(p.declaration) +
           (p.side_effect ? ", side effect" : "") + (p.owner.empty() ? "" : ", system " + p.owner) + ")\n";
    for (const ResourceAccess& a : p.accesses) out += "      " + describe_access(a) + "\n";
    dump_barriers(out, p.barriers, "      ");
  }
  out += "\nculled:\n";
  if (c.culled.empty()) out += "  none\n";
  for (const CulledPass& p : c.culled) {
    out += "  " + p.name + " (declared " + std::to_string(p.declaration) +
           (p.owner.empty() ? "" : ", system " + p.owner) + "): " + p.reason + "\n";
  }
  if (!s.skipped.empty()) {  // only frames that skip something (older plans read the same)
    out += "\nskipped:\n";
    for (const CulledPass& p : s.skipped)
      out += "  " + p.name + (p.owner.empty() ? "" : " (system " + p.owner + ")") + ": " + p.reason + "\n";
  }
  out += "\nresources:\n";
  for (const ResourceInfo& r : c.resources) out += "  " + describe_resource(r, s.resources[r.id], c) + "\n";
  if (c.aliased_bytes > 0)  // only frames that alias (older plans read the same)
    out += "  aliasing: " + std::to_string(c.aliased_bytes) +
           " bytes saved: transients in the object (same description) or the memory (another) of an earlier one "
           "whose lifetime ended\n";
  out += "\nfinal barriers:\n";
  if (c.final_barriers.empty()) out += "  none\n";
  for (const Barrier& b : c.final_barriers) out += "  " + describe(b) + "\n";
  return out;
}

}  // namespace penumbra::fg
