// Graphviz view of the frame graph: passes as boxes, resource versions as
// ellipses, reads (version -> pass) and writes (pass -> version) as edges, a
// dotted edge from the version a write overwrites. What culling removed is
// dashed and gray, so the picture shows why a pass did not run.
#include <vector>

#include "fg/frame_graph.h"
#include "fg/plan_dump.h"

namespace penumbra::fg {
namespace {

constexpr const char* kDimmed = "style=dashed, color=gray, fontcolor=gray";

std::string escaped(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out;
}

std::string pass_id(uint32_t declaration) { return "p" + std::to_string(declaration); }
std::string version_id(ResourceId id, size_t v) { return "r" + std::to_string(id) + "_" + std::to_string(v); }

// A version is worth a node if a pass produced it, or it is an imported
// resource's incoming contents that someone uses.
bool shown(const detail::ResourceNode& r, size_t v) {
  return r.versions[v].producer != kNoPass || (r.imported && !r.versions[v].readers.empty());
}

bool only_culled_touch(const detail::GraphState& s, const detail::VersionNode& v) {
  if (v.sink) return false;
  if (v.producer != kNoPass && !s.passes[v.producer]->culled) return false;
  for (uint32_t reader : v.readers) {
    if (!s.passes[reader]->culled) return false;
  }
  return true;
}

}  // namespace

std::string plan_dot(const FrameGraph& graph) {
  (void)graph.compiled();  // asserts unless compiled: culling decides the styling
  const detail::GraphState& s = graph.state_;
  std::string out = "digraph frame_graph {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n"
                    "  edge [fontname=\"Helvetica\", fontsize=10];\n";
  for (const auto& p : s.passes) {
    std::string label = escaped(p->name) + (p->culled ? "\\nculled" : "\\n#" + std::to_string(p->order));
    out += "  " + pass_id(p->declaration) + " [shape=box, label=\"" + label + "\"";
    if (p->culled) out += std::string(", ") + kDimmed;
    out += "];\n";
  }
  for (size_t id = 0; id < s.resources.size(); ++id) {
    const detail::ResourceNode& r = s.resources[id];
    for (size_t v = 0; v < r.versions.size(); ++v) {
      if (!shown(r, v)) continue;
      std::string label = escaped(r.name) + " v" + std::to_string(v) + "\\n" +
                          (r.is_image ? describe(r.image) : describe(r.buffer));
      if (r.versions[v].sink) label += "\\nsink";
      out += "  " + version_id(static_cast<ResourceId>(id), v) + " [shape=ellipse, label=\"" + label + "\"";
      if (r.imported) out += ", peripheries=2";
      if (only_culled_touch(s, r.versions[v])) out += std::string(", ") + kDimmed;
      out += "];\n";
    }
  }
  for (const auto& p : s.passes) {
    const std::string dim = p->culled ? std::string(", ") + kDimmed : "";
    for (const ResourceAccess& a : p->accesses) {
      const detail::ResourceNode& r = s.resources[a.resource];
      const std::string use = describe_uses(a.state.uses);
      if (!a.writes) {
        out += "  " + version_id(a.resource, a.version_read) + " -> " + pass_id(p->declaration) + " [label=\"" +
               use + "\"" + dim + "];\n";
        continue;
      }
      if (shown(r, a.version_read)) {
        out += "  " + version_id(a.resource, a.version_read) + " -> " + pass_id(p->declaration) +
               " [style=dotted" + (p->culled ? ", color=gray" : "") + "];\n";
      }
      out += "  " + pass_id(p->declaration) + " -> " + version_id(a.resource, a.version_written) + " [label=\"" +
             use + "\"" + dim + "];\n";
    }
  }
  return out + "}\n";
}

}  // namespace penumbra::fg
