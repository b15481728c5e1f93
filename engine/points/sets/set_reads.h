#pragma once
// How a traversal of a point set (a splat, the sampling-rate count) declares
// its reads to the frame graph: the counters as indirect dispatch arguments
// and as storage, the points as storage.
#include "fg/pass_builder.h"

namespace penumbra::points {

// `set` has `counters` and `points` (fg::BufferHandle); returned with the versions read.
template <typename PointSetRead>
PointSetRead read_point_set(fg::PassBuilder& b, PointSetRead set, fg::Stage stage) {
  b.read(set.counters, fg::Use::IndirectBuffer, fg::Stage::DrawIndirect);
  set.counters = b.read(set.counters, fg::Use::StorageRead, stage);
  set.points = b.read(set.points, fg::Use::StorageRead, stage);
  return set;
}

}  // namespace penumbra::points
