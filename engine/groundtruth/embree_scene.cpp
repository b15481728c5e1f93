#include "groundtruth/embree_scene.h"

#include <cstring>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/assert.h"

namespace penumbra::groundtruth {

EmbreeScene::EmbreeScene() {
  device_ = rtcNewDevice(nullptr);
  PENUMBRA_ASSERT(device_ != nullptr,
                  "rtcNewDevice failed (error " + std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeScene::add_mesh(std::span<const glm::vec3> positions, std::span<const uint32_t> indices) {
  PENUMBRA_ASSERT(!committed_, "EmbreeScene::add_mesh after commit()");
  PENUMBRA_ASSERT(indices.size() % 3 == 0,
                  "EmbreeScene::add_mesh: " + std::to_string(indices.size()) + " indices is not whole triangles");
  for (uint32_t index : indices)
    PENUMBRA_ASSERT(index < positions.size(), "EmbreeScene::add_mesh: index " + std::to_string(index) + " >= " +
                                                  std::to_string(positions.size()) + " vertices");
  if (indices.empty()) return;

  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               sizeof(float) * 3, positions.size()));
  auto* triangles = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, sizeof(uint32_t) * 3, indices.size() / 3));
  for (size_t i = 0; i < positions.size(); ++i) std::memcpy(vertices + 3 * i, &positions[i], sizeof(float) * 3);
  std::memcpy(triangles, indices.data(), indices.size_bytes());
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);

  for (uint32_t index : indices) {
    const glm::vec3& p = positions[index];
    min_ = empty_ ? p : glm::min(min_, p);
    max_ = empty_ ? p : glm::max(max_, p);
    empty_ = false;
  }
}

void EmbreeScene::commit() {
  PENUMBRA_ASSERT(!committed_, "EmbreeScene::commit twice");
  PENUMBRA_ASSERT(!empty_, "EmbreeScene::commit without any triangles");
  rtcCommitScene(scene_);
  const RTCError error = rtcGetDeviceError(device_);
  PENUMBRA_ASSERT(error == RTC_ERROR_NONE, "rtcCommitScene failed (error " + std::to_string(static_cast<int>(error)) + ")");
  committed_ = true;
}

RTCScene EmbreeScene::handle() const {
  PENUMBRA_ASSERT(committed_, "EmbreeScene used for tracing before commit()");
  return scene_;
}

float EmbreeScene::diagonal() const { return glm::length(max_ - min_); }

}  // namespace penumbra::groundtruth
