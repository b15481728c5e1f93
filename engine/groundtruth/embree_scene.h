#pragma once
// One Embree device and static scene holding world-space triangle soups, the
// occluders and receivers of every ground-truth query. Add meshes, commit
// once, then trace from any number of threads.
#include <embree3/rtcore.h>

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

namespace penumbra::groundtruth {

class EmbreeScene {
 public:
  EmbreeScene();  // asserts that Embree starts (a broken install, not bad input)
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Three indices per triangle, each < positions.size() (asserted: the
  // caller's importer has validated the content). Only before commit().
  void add_mesh(std::span<const glm::vec3> positions, std::span<const uint32_t> indices);
  // Builds the BVH (robust, high quality). At least one mesh first.
  void commit();

  bool committed() const { return committed_; }
  RTCScene handle() const;  // asserts committed()

  // Diagonal of the bounding box of every vertex added.
  float diagonal() const;
  // How far shadow rays start off the surface, along its normal: 1e-4 of the
  // scene diagonal, large enough to clear float error at the hit point,
  // small against any feature a shadow map could resolve.
  float ray_offset() const { return 1e-4f * diagonal(); }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  glm::vec3 min_{0.0f};
  glm::vec3 max_{0.0f};
  bool empty_ = true;
  bool committed_ = false;
};

}  // namespace penumbra::groundtruth
