// make_overlay_model: what the overlay shows, gathered from the frame graph's
// timings and pool and VIR's counters. No ImGui and no Vulkan here.
#include <algorithm>
#include <numeric>

#include "fg/transient_pool.h"
#include "game/overlay.h"
#include "points/vir_points.h"

namespace penumbra::game {
namespace {

std::vector<OverlayPassNote> notes(const std::vector<fg::CulledPass>& passes) {
  std::vector<OverlayPassNote> out;
  for (const fg::CulledPass& pass : passes) out.push_back({pass.name, pass.reason});
  return out;
}

}  // namespace

uint64_t transient_bytes(const fg::TransientPool& pool) {
  uint64_t bytes = 0;
  for (uint32_t i = 0; i < pool.slot_count(); ++i) {
    const fg::TransientPool::Slot& slot = pool.slot(i);
    if (!slot.live || slot.physical == 0) continue;  // vacant, or not created yet
    bytes += slot.key.is_image ? fg::image_bytes(slot.key.image) : slot.key.buffer.size;
  }
  return bytes;
}

OverlayModel make_overlay_model(const OverlaySources& sources) {
  OverlayModel model;
  // PlotLines takes floats; milliseconds lose nothing visible in them.
  for (double ms : sources.frame_ms) model.frame_ms.push_back(static_cast<float>(ms));
  const double total_ms = std::accumulate(sources.frame_ms.begin(), sources.frame_ms.end(), 0.0);
  if (total_ms > 0.0) model.fps = 1000.0 * static_cast<double>(sources.frame_ms.size()) / total_ms;

  for (const fg::PassTiming& pass : sources.timings.passes)
    model.passes.push_back({pass.name, pass.cpu_ms, pass.gpu_ms, pass.gpu_clock});
  model.culled = notes(sources.timings.culled);
  model.skipped = notes(sources.timings.skipped);

  if (const points::PointStats* points = sources.points) {
    model.vir = true;
    model.point_lod = points->lod;
    // Slot 0 of a set is the splatted level (PointSetStats).
    if (points->static_set.exists) {
      model.static_points = points->static_set.points(0);
      model.culled_points += points->static_set.culled.at(0);
      model.overflow_points += points->static_set.overflow();
      model.overflow_at_limit |= points->static_set.overflow_at_limit;
    }
    for (const points::NamedPointSetStats& set : points->dynamic_sets) {
      if (!set.stats.exists) continue;
      model.dynamic_points += set.stats.points(0);
      model.culled_points += set.stats.culled.at(0);
      model.overflow_points += set.stats.overflow();
      model.overflow_at_limit |= set.stats.overflow_at_limit;
    }
  }
  if (const render::HybridPlan* plan = sources.hybrid) {
    model.raster_meshes = plan->raster_meshes;
    model.point_meshes = plan->point_meshes;
    model.unbindable_meshes = plan->unbindable_meshes;
    model.spilled_meshes = plan->spilled_meshes;
    model.raster_triangles = plan->raster_triangles;
    model.point_triangles = plan->point_triangles;
  }
  model.transient_mb = static_cast<double>(transient_bytes(sources.transients)) / 1e6;
  model.validation_errors = sources.validation_errors;
  model.reload_error = std::string(sources.reload_error);
  return model;
}

void FrameTimeHistory::add(double frame_ms) {
  ms_.push_back(frame_ms);
  // A few hundred entries at most: erasing from the front costs nothing measurable.
  if (ms_.size() > capacity_) ms_.erase(ms_.begin(), ms_.end() - static_cast<std::ptrdiff_t>(capacity_));
}

}  // namespace penumbra::game
