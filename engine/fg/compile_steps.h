#pragma once
// Internal: the steps of FrameGraph::compile(), in the order it calls them.
// Each reads what the previous ones left in the GraphState.
#include "core/result.h"
#include "fg/nodes.h"
#include "fg/transient_pool.h"

namespace penumbra::fg::detail {

void count_references(GraphState& s);                 // 1 (compiler.cpp)
void cull_from_sinks(GraphState& s);                  // 2
Status order_passes(GraphState& s);                   // 3
void compute_lifetimes(GraphState& s);                // 4
void assign_transients(GraphState& s, TransientPool& pool);  // 5 (transient_assignment.cpp)
void derive_barriers(GraphState& s);                  // 6 (barriers.cpp)

}  // namespace penumbra::fg::detail
