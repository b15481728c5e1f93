// The content generator's stages: cage topology and weights, OpenSubdiv
// refinement, skeleton and clips, occluder triangle budgets.
#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "cage.h"
#include "occluders.h"
#include "skeleton.h"
#include "subdivide.h"

namespace pc = penumbra::contentgen;

namespace {

// Six times the signed volume: positive when a closed mesh's triangles face outwards.
double signed_volume6(const pc::MeshData& m) {
  double v = 0.0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    v += glm::dot(a, glm::cross(b, c));
  }
  return v;
}

}  // namespace

TEST(Cage, IsClosedAndConsistentlyOriented) {
  const pc::Cage cage = pc::make_humanoid_cage();
  ASSERT_EQ(cage.quads.size(), 104u);
  std::map<std::pair<int, int>, int> edges;
  for (const auto& q : cage.quads)
    for (int i = 0; i < 4; ++i) ++edges[{q[static_cast<size_t>(i)], q[static_cast<size_t>((i + 1) % 4)]}];
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << "directed edge used twice";
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "boundary edge " << edge.first << "-" << edge.second;
  }
  for (const pc::JointWeights& w : cage.weights) {
    float sum = 0.0f;
    for (float x : w) sum += x;
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
  }
}

TEST(Subdivide, RefinesPositionsAndWeights) {
  const pc::Cage cage = pc::make_humanoid_cage();
  for (int level = 1; level <= 3; ++level) {
    const pc::MeshData body = pc::subdivide_cage(cage, level);
    EXPECT_EQ(body.triangle_count(), pc::refined_triangle_count(cage.quads.size(), level));
    EXPECT_GT(signed_volume6(body), 0.0) << "triangles face inwards";
    ASSERT_EQ(body.weights.size(), body.positions.size());
    for (size_t i = 0; i < body.positions.size(); ++i) {
      const glm::vec4 w = body.weights[i];
      EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-5f);
      for (int k = 0; k < 4; ++k) {
        EXPECT_GE(w[k], 0.0f);
        EXPECT_LT(body.joints[i][static_cast<size_t>(k)], pc::kJointCount);
        if (w[k] == 0.0f) {
          EXPECT_EQ(body.joints[i][static_cast<size_t>(k)], 0);
        }
      }
      EXPECT_NEAR(glm::length(body.normals[i]), 1.0f, 1e-5f);
    }
  }
}

TEST(Subdivide, WeightsFollowTheBody) {
  const pc::MeshData body = pc::subdivide_cage(pc::make_humanoid_cage(), 2);
  for (size_t i = 0; i < body.positions.size(); ++i) {
    const glm::vec3 p = body.positions[i];
    // The largest influence comes first (ties aside); check the extremities.
    const float w0 = body.weights[i].x;
    const int j0 = body.joints[i][0];
    if (p.y > 1.75f) {
      EXPECT_TRUE(j0 == pc::kHead && w0 > 0.5f) << "head vertex on joint " << j0;
    }
    if (p.y < 0.3f && p.x > 0.0f) {
      EXPECT_TRUE(j0 == pc::kLowerLegL && w0 > 0.9f) << "left foot on joint " << j0;
    }
    if (p.y < 0.3f && p.x < 0.0f) {
      EXPECT_TRUE(j0 == pc::kLowerLegR && w0 > 0.9f) << "right foot on joint " << j0;
    }
  }
}

TEST(Skeleton, InverseBindMatricesUndoTheBindPose) {
  const auto& defs = pc::joint_defs();
  ASSERT_EQ(defs.size(), static_cast<size_t>(pc::kJointCount));
  const std::vector<glm::mat4> ibm = pc::inverse_bind_matrices();
  for (int j = 0; j < pc::kJointCount; ++j) {
    EXPECT_LT(defs[static_cast<size_t>(j)].parent, j) << "parents come first";
    const glm::vec4 origin = ibm[static_cast<size_t>(j)] * glm::vec4(pc::bind_position(j), 1.0f);
    EXPECT_NEAR(glm::length(glm::vec3(origin)), 0.0f, 1e-6f);
  }
}

TEST(Skeleton, ClipsLoopWithUnitQuaternions) {
  for (const pc::Clip& clip : {pc::make_walk_clip(), pc::make_idle_clip()}) {
    ASSERT_GE(clip.times.size(), 2u);
    EXPECT_EQ(clip.times.front(), 0.0f);
    for (size_t k = 1; k < clip.times.size(); ++k) EXPECT_GT(clip.times[k], clip.times[k - 1]);
    ASSERT_EQ(clip.rotations.size(), static_cast<size_t>(pc::kJointCount));
    for (const auto& track : clip.rotations) {
      ASSERT_EQ(track.size(), clip.times.size());
      EXPECT_EQ(track.front(), track.back()) << clip.name << " does not loop";
      for (const glm::quat& q : track) EXPECT_NEAR(glm::length(q), 1.0f, 1e-5f);
    }
    EXPECT_EQ(clip.hips_translation.front(), clip.hips_translation.back());
  }
  EXPECT_NEAR(pc::make_walk_clip().times.back(), 2.0f, 1e-6f);
  EXPECT_NEAR(pc::make_idle_clip().times.back(), 4.0f, 1e-6f);
}

TEST(Occluders, CountsMatchTheBuiltMeshes) {
  for (int k = 1; k <= 4; ++k) {
    const std::vector<pc::StaticObject> objects = pc::make_static_objects(k, 7 * k);
    ASSERT_GE(objects.size(), 7u);
    EXPECT_EQ(objects[0].mesh.triangle_count(), pc::ground_triangle_count(7 * k));
    size_t occluders = 0;
    for (size_t i = 1; i < objects.size(); ++i) {
      occluders += objects[i].mesh.triangle_count();
      EXPECT_GT(signed_volume6(objects[i].mesh), 0.0) << objects[i].mesh.name << " faces inwards";
    }
    EXPECT_EQ(occluders, pc::occluder_triangle_count(k));
  }
}
