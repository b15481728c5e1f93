#include "points/hybrid/raster_or_points.h"

#include <algorithm>
#include <cmath>

namespace penumbra::points {

namespace {

// The area the mesh covers seen along `axis` (world), bounded through its
// object-space projected areas: a direction d in object space sees at most
// Σ area·|n·d| ≤ Σ_k |d_k| area_k. The model's columns carry its scale.
double projected_area(const MeshFootprint& mesh, glm::vec3 axis) {
  const glm::mat3 m(mesh.model);
  const float det = std::abs(glm::determinant(m));
  if (det <= 0.0f) return 0.0;
  // A surface element n dA maps to det · M^-T n dA, whose component along
  // axis is det · dot(n, M^-1 axis).
  const glm::vec3 d = glm::inverse(m) * axis;
  return static_cast<double>(det) * glm::dot(glm::abs(d), mesh.axis_areas);
}

}  // namespace

MeshPrice price_mesh(const MeshFootprint& mesh, const HybridViews& views, const HybridCosts& costs) {
  MeshPrice price;
  const double depth = std::max<double>(glm::dot(mesh.centre - views.eye, views.axis), views.near);
  const double texel = std::max<double>(views.texel_per_depth * depth, 1e-9);
  const double full = static_cast<double>(views.resolution) * views.resolution;
  price.texels = std::min(projected_area(mesh, views.axis) / (texel * texel), full);
  const double v = views.count;
  price.raster_ns = v * (static_cast<double>(mesh.raster_triangles) * costs.raster_triangle_view +
                         price.texels * costs.raster_texel);
  const double points = price.texels * costs.points_per_texel;
  price.points_ns = static_cast<double>(mesh.triangles) * costs.generate_triangle +
                    points * (costs.generate_point + v * costs.point_view);
  return price;
}

uint32_t choose_outline(const OutlineLevels& levels, const glm::mat4& model, glm::vec3 centre, glm::vec3 half_extent,
                        const HybridViews& views) {
  const glm::mat3 m(model);
  const float scale = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
  const float reach = glm::dot(half_extent, glm::abs(views.axis));
  const float nearest = std::max(glm::dot(centre - views.eye, views.axis) - reach, views.near);
  const float allowed = views.outline_texels * views.texel_per_depth * nearest;
  uint32_t chosen = 0;
  for (uint32_t level = 1; level < std::min<uint32_t>(levels.count, kOutlineLevels); ++level)
    if (levels.error[level] * scale <= allowed) chosen = level;
  return chosen;
}

std::vector<uint8_t> choose_raster(std::span<const MeshFootprint> meshes, const HybridViews& views,
                                   const HybridCosts& costs) {
  std::vector<uint8_t> raster(meshes.size());
  for (size_t i = 0; i < meshes.size(); ++i) raster[i] = price_mesh(meshes[i], views, costs).raster() ? 1 : 0;
  return raster;
}

}  // namespace penumbra::points
