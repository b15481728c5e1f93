#pragma once
// Human-readable dumps of a compiled graph, deterministic byte for byte (same
// graph, same text), so tests compare them against golden files and a person
// can diff two frames.
#include <string>

#include "fg/compiled.h"

namespace penumbra::fg {

class FrameGraph;

// The plan: execution order with each pass's reads/writes (resource, version,
// use) and barrier batch, culled passes and why, resource lifetimes with
// descriptors, pool assignment and final barriers. Requires compile().
std::string plan_text(const FrameGraph& graph);
// Graphviz: passes as boxes, resource versions as ellipses, read and write
// edges; culled passes, and resources only they touch, dashed and gray.
std::string plan_dot(const FrameGraph& graph);
// One barrier on one line, as both dumps and the null backend print it:
// "'depth' DepthAttachmentWrite@DepthTests/DepthAttachment -> SampledRead@Fragment/ShaderReadOnly".
std::string describe(const Barrier& barrier);

}  // namespace penumbra::fg
