#include "subdivide.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <numeric>

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

namespace penumbra::contentgen {
namespace {

using namespace OpenSubdiv;

// The primvar PrimvarRefiner interpolates: position and one weight per joint.
struct SkinVertex {
  float p[3];
  float w[kJointCount];

  void Clear() {
    std::fill(std::begin(p), std::end(p), 0.0f);
    std::fill(std::begin(w), std::end(w), 0.0f);
  }
  void AddWithWeight(const SkinVertex& src, float weight) {
    for (int i = 0; i < 3; ++i) p[i] += weight * src.p[i];
    for (int j = 0; j < kJointCount; ++j) w[j] += weight * src.w[j];
  }
};

// Keep the four largest weights (ties broken by joint index), renormalized.
void keep_four(const SkinVertex& v, std::array<uint8_t, 4>& joints, glm::vec4& weights) {
  std::array<int, kJointCount> order;
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&v](int a, int b) { return v.w[a] > v.w[b]; });
  float sum = 0.0f;
  for (int i = 0; i < 4; ++i) sum += std::max(0.0f, v.w[order[static_cast<size_t>(i)]]);
  for (int i = 0; i < 4; ++i) {
    const int j = order[static_cast<size_t>(i)];
    const float w = std::max(0.0f, v.w[j]) / sum;
    joints[static_cast<size_t>(i)] = static_cast<uint8_t>(j);
    weights[i] = w;
  }
  // Zero tiny weights and renormalize once more so the sum is 1 to float precision.
  float total = 0.0f;
  for (int i = 0; i < 4; ++i) {
    if (weights[i] < 1e-4f) weights[i] = 0.0f;
    total += weights[i];
  }
  weights /= total;
  // The glTF validator wants unused slots (zero weight) to name joint 0.
  for (int i = 0; i < 4; ++i)
    if (weights[i] == 0.0f) joints[static_cast<size_t>(i)] = 0;
}

// The primvar of a static mesh: its position only.
struct PointVertex {
  float p[3];

  void Clear() { std::fill(std::begin(p), std::end(p), 0.0f); }
  void AddWithWeight(const PointVertex& src, float weight) {
    for (int i = 0; i < 3; ++i) p[i] += weight * src.p[i];
  }
};

// A Catmull-Clark refiner of a closed quad mesh, refined `level` times.
std::unique_ptr<Far::TopologyRefiner> refine_quads(size_t vertex_count, const std::vector<std::array<int, 4>>& quads,
                                                   int level) {
  std::vector<int> verts_per_face(quads.size(), 4);
  std::vector<int> face_verts;
  for (const auto& q : quads) face_verts.insert(face_verts.end(), q.begin(), q.end());

  Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(vertex_count);
  desc.numFaces = static_cast<int>(quads.size());
  desc.numVertsPerFace = verts_per_face.data();
  desc.vertIndicesPerFace = face_verts.data();

  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
  return refiner;
}

// Interpolates `verts` (level 0 filled, room for every level) up to `level`; returns the finest level's first vertex.
template <typename Vertex>
Vertex* interpolate_levels(const Far::TopologyRefiner& refiner, std::vector<Vertex>& verts, int level) {
  Far::PrimvarRefiner primvar(refiner);
  Vertex* src = verts.data();
  for (int l = 1; l <= level; ++l) {
    Vertex* dst = src + refiner.GetLevel(l - 1).GetNumVertices();
    primvar.Interpolate(l, src, dst);
    src = dst;
  }
  return src;
}

// The finest level's quads, each split into two triangles.
void append_triangles(const Far::TopologyLevel& last, MeshData& mesh) {
  mesh.indices.reserve(static_cast<size_t>(last.GetNumFaces()) * 6);
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fv = last.GetFaceVertices(f);
    const uint32_t a = static_cast<uint32_t>(fv[0]), b = static_cast<uint32_t>(fv[1]);
    const uint32_t c = static_cast<uint32_t>(fv[2]), d = static_cast<uint32_t>(fv[3]);
    mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
  }
}

}  // namespace

MeshData subdivide_quads(const std::vector<glm::vec3>& positions, const std::vector<std::array<int, 4>>& quads,
                         int level) {
  const std::unique_ptr<Far::TopologyRefiner> refiner = refine_quads(positions.size(), quads, level);
  std::vector<PointVertex> verts(static_cast<size_t>(refiner->GetNumVerticesTotal()));
  for (size_t i = 0; i < positions.size(); ++i) verts[i] = {{positions[i].x, positions[i].y, positions[i].z}};
  const PointVertex* src = interpolate_levels(*refiner, verts, level);
  const Far::TopologyLevel& last = refiner->GetLevel(level);
  MeshData mesh;
  for (int i = 0; i < last.GetNumVertices(); ++i) mesh.positions.push_back({src[i].p[0], src[i].p[1], src[i].p[2]});
  append_triangles(last, mesh);
  compute_smooth_normals(mesh);
  return mesh;
}

MeshData subdivide_cage(const Cage& cage, int level) {
  const std::unique_ptr<Far::TopologyRefiner> refiner = refine_quads(cage.positions.size(), cage.quads, level);

  // All levels in one array, level 0 first, as in OpenSubdiv's tutorials.
  std::vector<SkinVertex> verts(static_cast<size_t>(refiner->GetNumVerticesTotal()));
  for (size_t i = 0; i < cage.positions.size(); ++i) {
    SkinVertex& v = verts[i];
    v.p[0] = cage.positions[i].x;
    v.p[1] = cage.positions[i].y;
    v.p[2] = cage.positions[i].z;
    std::copy(cage.weights[i].begin(), cage.weights[i].end(), v.w);
  }
  const SkinVertex* src = interpolate_levels(*refiner, verts, level);

  const Far::TopologyLevel& last = refiner->GetLevel(level);
  MeshData mesh;
  const int nv = last.GetNumVertices();
  mesh.positions.reserve(static_cast<size_t>(nv));
  mesh.joints.resize(static_cast<size_t>(nv));
  mesh.weights.resize(static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i) {
    const SkinVertex& v = src[i];
    mesh.positions.push_back({v.p[0], v.p[1], v.p[2]});
    keep_four(v, mesh.joints[static_cast<size_t>(i)], mesh.weights[static_cast<size_t>(i)]);
  }
  append_triangles(last, mesh);
  compute_smooth_normals(mesh);
  return mesh;
}

void compute_smooth_normals(MeshData& mesh) {
  std::vector<glm::vec3> acc(mesh.positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const glm::vec3 n = glm::cross(mesh.positions[i1] - mesh.positions[i0],
                                   mesh.positions[i2] - mesh.positions[i0]);
    acc[i0] += n;
    acc[i1] += n;
    acc[i2] += n;
  }
  mesh.normals.resize(acc.size());
  for (size_t i = 0; i < acc.size(); ++i) {
    const float len = glm::length(acc[i]);
    mesh.normals[i] = len > 1e-12f ? acc[i] / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

}  // namespace penumbra::contentgen
