// The GPU skinning pass against a CPU evaluation of the same formulas (morph
// targets, then linear blend skinning with up to 8 influences, normals by the
// inverse-transpose), under validation; and the pass's presence in the plan
// only when something was posed.
#include <gtest/gtest.h>

#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "fg/frame_graph.h"
#include "fg/plan_dump.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "render/gpu_skinning.h"

namespace penumbra::render {
namespace {

struct TestMesh {
  SkinnedMeshData data;
  std::vector<glm::mat4> palette;
  std::vector<float> morph_weights;
};

// A strip of vertices with 8 influences each (two joints carry all weight
// for some, every slot is used for others) and one morph target.
TestMesh make_test_mesh() {
  TestMesh m;
  const uint32_t n = 16;
  m.data.vertex_count = n;
  m.data.influence_count = 8;
  m.data.target_count = 1;
  m.data.joint_count = 3;
  for (uint32_t v = 0; v < n; ++v) {
    const float y = static_cast<float>(v) * 0.25f;
    m.data.bind_vertices.insert(m.data.bind_vertices.end(), {0.5f, y, 0.1f * static_cast<float>(v % 3), 1.0f, 0.0f, 0.0f});
    uint16_t joints[8] = {0, 1, 2, 0, 1, 2, 0, 1};
    float weights[8] = {0.4f, 0.3f, 0.1f, 0.05f, 0.05f, 0.05f, 0.03f, 0.02f};
    if (v % 2 == 0) {
      const float w = y / 4.0f;
      float two[8] = {1.0f - w, w, 0, 0, 0, 0, 0, 0};
      std::memcpy(weights, two, sizeof(weights));
    }
    for (int k = 0; k < 4; ++k) m.data.joints_packed.push_back(uint32_t{joints[2 * k]} | (uint32_t{joints[2 * k + 1]} << 16));
    m.data.weights.insert(m.data.weights.end(), weights, weights + 8);
    m.data.morph_deltas.insert(m.data.morph_deltas.end(), {0.0f, 0.0f, 0.2f * y, 0.0f, 0.3f, 0.0f});
  }
  m.palette = {glm::mat4(1.0f), glm::rotate(glm::translate(glm::mat4(1.0f), {0, 1, 0}), 0.7f, glm::vec3(0, 0, 1)),
               glm::scale(glm::translate(glm::mat4(1.0f), {0.3f, -0.2f, 0.5f}), glm::vec3(1.5f, 0.8f, 1.2f))};
  m.morph_weights = {0.6f};
  return m;
}

std::vector<float> cpu_skin(const TestMesh& m) {
  std::vector<float> out;
  const SkinnedMeshData& d = m.data;
  for (uint32_t v = 0; v < d.vertex_count; ++v) {
    glm::vec3 p(d.bind_vertices[v * 6], d.bind_vertices[v * 6 + 1], d.bind_vertices[v * 6 + 2]);
    glm::vec3 n(d.bind_vertices[v * 6 + 3], d.bind_vertices[v * 6 + 4], d.bind_vertices[v * 6 + 5]);
    for (uint32_t t = 0; t < d.target_count; ++t) {
      const float* delta = &d.morph_deltas[(t * d.vertex_count + v) * 6];
      p += m.morph_weights[t] * glm::vec3(delta[0], delta[1], delta[2]);
      n += m.morph_weights[t] * glm::vec3(delta[3], delta[4], delta[5]);
    }
    glm::mat4 blend(0.0f);
    for (uint32_t k = 0; k < 8; ++k) {
      const uint32_t word = d.joints_packed[v * 4 + k / 2];
      const uint32_t joint = (k % 2 == 0) ? (word & 0xFFFF) : (word >> 16);
      blend += d.weights[v * 8 + k] * m.palette[joint];
    }
    p = glm::vec3(blend * glm::vec4(p, 1.0f));
    n = glm::normalize(glm::transpose(glm::inverse(glm::mat3(blend))) * n);
    out.insert(out.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
  }
  return out;
}

class GpuSkinningTest : public GpuTest {};

TEST_F(GpuSkinningTest, MatchesCpuSkinningAndRunsOnlyWhenPosed) {
  auto skinning = GpuSkinning::create(device());
  ASSERT_TRUE(skinning.ok()) << skinning.error().message;
  const TestMesh mesh = make_test_mesh();
  const uint32_t id = skinning.value()->add_mesh(mesh.data);
  {
    fg_vulkan::VulkanBackend backend(device(), {.frames_in_flight = 1});
    fg::FrameGraph graph;
    auto run_frame = [&](bool posed) {
      graph.reset();
      const SkinJob job{id, mesh.palette, mesh.morph_weights};
      std::vector<SkinJob> jobs;
      if (posed) jobs.push_back(job);
      std::vector<SkinGroup> groups;
      if (!jobs.empty()) groups.push_back({"skin", jobs});
      skinning.value()->add_passes(graph, backend.frame_resources(backend.acquire_frame_slot(graph.frame_index())), groups);
      EXPECT_TRUE(graph.compile().ok());
      graph.execute(backend);
      backend.wait_all();
    };

    run_frame(true);
    EXPECT_NE(fg::plan_text(graph).find("] skin (declared"), std::string::npos) << fg::plan_text(graph);
    const std::vector<uint8_t> bytes = read_buffer(device(), skinning.value()->skinned_vertices(id));
    std::vector<float> gpu(bytes.size() / 4);
    std::memcpy(gpu.data(), bytes.data(), bytes.size());
    const std::vector<float> cpu = cpu_skin(mesh);
    ASSERT_EQ(gpu.size(), cpu.size());
    for (size_t i = 0; i < cpu.size(); ++i) EXPECT_NEAR(gpu[i], cpu[i], 1e-5f) << "float " << i;

    // Nothing posed: no skin pass in the plan, last frame's vertices stay.
    run_frame(false);
    EXPECT_EQ(fg::plan_text(graph).find("skin (declared"), std::string::npos) << fg::plan_text(graph);
    EXPECT_EQ(read_buffer(device(), skinning.value()->skinned_vertices(id)), bytes);
    graph.release_transients(backend);
  }
}

}  // namespace
}  // namespace penumbra::render
