// The shape-dense ladder (tools/contentgen/shape_scene.h): its budgets hold, its
// triangles come from shape (few lie flat in a plane with all their neighbours,
// unlike the synthetic ladder's grids), its rocks are closed, and the crowd
// spans several subdivision levels.
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "cage.h"
#include "occluders.h"
#include "shape_scene.h"
#include "subdivide.h"

namespace pc = penumbra::contentgen;

namespace {

size_t cage_quads() { return pc::make_humanoid_cage().quads.size(); }

glm::vec3 face_normal(const pc::MeshData& m, size_t t) {
  const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float len = glm::length(n);
  return len > 0.0f ? n / len : glm::vec3(0.0f);
}

// Triangles whose every edge neighbour has the same face normal (to 1e-4): what a
// planar-outline simplifier removes for free.
size_t flat_triangles(const pc::MeshData& m) {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<size_t>> by_edge;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (size_t e = 0; e < 3; ++e) {
      const uint32_t a = m.indices[t + e], b = m.indices[t + (e + 1) % 3];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  std::set<size_t> bent;
  for (const auto& [edge, faces] : by_edge)
    for (size_t i = 0; i + 1 < faces.size(); ++i)
      if (glm::length(face_normal(m, faces[i]) - face_normal(m, faces[i + 1])) > 1e-4f) {
        bent.insert(faces[i]);
        bent.insert(faces[i + 1]);
      }
  return m.triangle_count() - bent.size();
}

double flat_fraction(const std::vector<pc::StaticObject>& objects) {
  size_t flat = 0, total = 0;
  for (const pc::StaticObject& o : objects) {
    flat += flat_triangles(o.mesh);
    total += o.mesh.triangle_count();
  }
  return static_cast<double>(flat) / static_cast<double>(total);
}

}  // namespace

TEST(ShapeScene, PlansEveryLadderSizeWithinOnePercent) {
  for (size_t target : {size_t{10000}, size_t{100000}, size_t{500000}, size_t{2000000}}) {
    const pc::ShapeBudget b = pc::plan_shape_scene(target, cage_quads());
    EXPECT_NEAR(static_cast<double>(b.total()), static_cast<double>(target), 0.01 * static_cast<double>(target))
        << target;
    EXPECT_GT(b.terrain, target / 20) << "the terrain's grid is what makes the total fine-grained";
  }
}

TEST(ShapeScene, BuiltMeshesMatchThePlan) {
  const pc::ShapeBudget b = pc::plan_shape_scene(100000, cage_quads());
  const std::vector<pc::StaticObject> statics = pc::make_shape_statics(b, 1);
  size_t triangles = 0;
  for (const pc::StaticObject& o : statics) triangles += o.mesh.triangle_count();
  EXPECT_EQ(triangles, b.rocks + b.grass + b.terrain);
  std::vector<int> levels;
  const std::vector<pc::Character> crowd = pc::make_crowd(b, 1, levels);
  ASSERT_EQ(crowd.size(), static_cast<size_t>(pc::kCrowdSize));
  size_t crowd_triangles = 0;
  for (const pc::Character& c : crowd)
    crowd_triangles += pc::refined_triangle_count(cage_quads(), levels[static_cast<size_t>(c.body)]);
  EXPECT_EQ(crowd_triangles, b.crowd);
  EXPECT_EQ(levels.size(), 3u) << "a crowd at several subdivision levels";
  for (const pc::Character& c : crowd)
    EXPECT_FLOAT_EQ(c.translation.y, pc::terrain_height(c.translation.x, c.translation.z)) << c.name;
}

TEST(ShapeScene, DensityComesFromShapeNotFromFlatGrids) {
  const pc::ShapeBudget b = pc::plan_shape_scene(100000, cage_quads());
  EXPECT_LT(flat_fraction(pc::make_shape_statics(b, 1)), 0.05);
  // The synthetic ladder at the same size, for contrast: almost all flat (so the measure can tell).
  EXPECT_GT(flat_fraction(pc::make_static_objects(8, 150)), 0.9);
}

TEST(ShapeScene, RocksAreClosedAndFaceOutwards) {
  const pc::ShapeBudget b = pc::plan_shape_scene(10000, cage_quads());
  const std::vector<pc::StaticObject> statics = pc::make_shape_statics(b, 1);
  int rocks = 0;
  for (const pc::StaticObject& o : statics) {
    if (o.material != 2) continue;
    ++rocks;
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t < o.mesh.indices.size(); t += 3)
      for (size_t e = 0; e < 3; ++e) ++directed[{o.mesh.indices[t + e], o.mesh.indices[t + (e + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
      ASSERT_EQ(count, 1) << o.mesh.name;
      ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << o.mesh.name << ": open edge";
    }
    double volume6 = 0.0;
    for (size_t t = 0; t < o.mesh.indices.size(); t += 3) {
      const glm::dvec3 p0 = o.mesh.positions[o.mesh.indices[t]], p1 = o.mesh.positions[o.mesh.indices[t + 1]],
                       p2 = o.mesh.positions[o.mesh.indices[t + 2]];
      volume6 += glm::dot(p0, glm::cross(p1, p2));
    }
    EXPECT_GT(volume6, 0.0) << o.mesh.name << " faces inwards";
  }
  EXPECT_EQ(rocks, 6);
}

TEST(ShapeScene, TerrainHasReliefAtTheFinestCells) {
  // The height changes between neighbouring 5 cm samples almost everywhere: no flat cell to merge.
  int flat = 0, samples = 0;
  for (float x = -6.0f; x < 6.0f; x += 0.37f)
    for (float z = -6.0f; z < 6.0f; z += 0.41f, ++samples)
      if (std::abs(pc::terrain_height(x + 0.05f, z) - pc::terrain_height(x, z)) < 1e-5f) ++flat;
  EXPECT_LT(flat, samples / 100);
}
