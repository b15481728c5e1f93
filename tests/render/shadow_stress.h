#pragma once
// The stage, helpers and fixture of the shadow stress tests
// (shadow_stress_test.cpp: geometry at its limits; shadow_stress_limits_test.cpp:
// degenerate input, placement, V's limits, determinism).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "gpu/testing/gpu_test_fixture.h"
#include "groundtruth/visibility.h"
#include "metrics/error_stats.h"
#include "metrics/png.h"
#include "render/asset_scene.h"
#include "frame/frame_loop.h"
#include "scene_builder.h"
#include "support/frame_captures.h"

namespace penumbra::render::stress {


constexpr uint32_t kWidth = 160, kHeight = 90;

using scene_building::facing;
using scene_building::kDown;
using scene_building::SceneBuilder;

// The common stage: a 10 m floor, a 1 m box resting on it, a 1 m light up and
// to the side (the box's shadow falls towards -x, where the camera sees it).
// Not at z = 0.5: a light in the plane of the box's +z face makes that face an
// ill-posed receiver (the reference's rays run along it), which no tolerance
// should have to absorb.
inline SceneBuilder box_on_ground(glm::vec3 translation = glm::vec3(0.0f), float scale = 1.0f, float light_size = 1.0f) {
  SceneBuilder b(translation, scale);
  b.ground(5.0f)
      .box(glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0.5f))
      .light(glm::vec3(1.5f, 4.0f, 1.2f), kDown, light_size, light_size)
      .camera(glm::vec3(-3.0f, 4.0f, 6.0f), glm::vec3(-0.5f, 0.3f, 0.0f));
  return b;
}

// A floor and a wall running through the light's plane beside the light.
inline SceneBuilder wall_through_the_light_plane() {
  SceneBuilder b;
  b.ground(5.0f)
      .quad(glm::vec3(-1.5f, 2.0f, 0.0f), glm::vec3(0.0f, 2.0f, 0.0f), glm::vec3(0.0f, 0.0f, 2.0f))
      .light(glm::vec3(0.0f, 2.0f, 0.0f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(3.0f, 3.0f, 6.0f), glm::vec3(-1.0f, 1.5f, 0.0f));
  return b;
}

inline ShadowSettings settings_for(ShadowTechnique technique, uint32_t views = 16, uint32_t resolution = 512) {
  ShadowSettings s;
  s.technique = technique;
  s.views = views;
  s.resolution = resolution;
  return s;
}

// ---------------------------------------------------------------------------
// Image checks.

inline size_t count_non_finite(const std::vector<float>& v) {
  size_t n = 0;
  for (float x : v) n += std::isfinite(x) ? 0 : 1;
  return n;
}

inline size_t count_outside_unit(const std::vector<float>& v) {
  size_t n = 0;
  for (float x : v) n += (x >= 0.0f && x <= 1.0f) ? 0 : 1;  // NaN counts too
  return n;
}

// FNV-1a over the bytes: bit-identical images, identical hashes.
inline uint64_t hash_of(const std::vector<float>& v) {
  uint64_t h = 14695981039346656037ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());
  for (size_t i = 0; i < v.size() * sizeof(float); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

// With PENUMBRA_TEST_DUMP_DIR set, writes `v` (and its reference, if given)
// as PNGs there: for a look at a failure.
inline void dump(const std::string& name, const std::vector<float>& v, uint32_t width, uint32_t height,
          const metrics::VisibilityImage* reference = nullptr) {
  const char* dir = std::getenv("PENUMBRA_TEST_DUMP_DIR");
  if (dir == nullptr) return;
  metrics::VisibilityImage image{width, height, v, std::vector<uint8_t>(v.size(), 1)};
  (void)metrics::write_visibility_png(std::string(dir) + "/" + name + ".png", image);
  std::ofstream(std::string(dir) + "/" + name + ".f32", std::ios::binary)
      .write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
  if (reference == nullptr) return;
  std::ofstream(std::string(dir) + "/" + name + "_ref.f32", std::ios::binary)
      .write(reinterpret_cast<const char*>(reference->visibility.data()),
             static_cast<std::streamsize>(reference->visibility.size() * sizeof(float)));
  std::ofstream(std::string(dir) + "/" + name + "_mask.u8", std::ios::binary)
      .write(reinterpret_cast<const char*>(reference->receiver_mask.data()),
             static_cast<std::streamsize>(reference->receiver_mask.size()));
  (void)metrics::write_visibility_png(std::string(dir) + "/" + name + "_ref.png", *reference);
  (void)metrics::write_error_map_png(std::string(dir) + "/" + name + "_err.png", image, *reference, 0.5f);
}

inline double rms_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (double{a[i]} - b[i]) * (double{a[i]} - b[i]);
  return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

// ---------------------------------------------------------------------------
// The fixture: a frame loop over a scene made in code, its visibility, and the
// ground truth of the same frame.

struct Reference {
  groundtruth::EmbreeScene scene;
  groundtruth::Camera camera;
  groundtruth::RectLight light;
  groundtruth::Receivers receivers;  // every receiver (silhouettes still in)
  groundtruth::Receivers compared;   // without silhouettes: what the error statistics use
  std::vector<glm::vec3> samples;    // the frame's light samples
};

class ShadowStress : public GpuTest {
 protected:
  std::unique_ptr<FrameLoop> make_loop(std::shared_ptr<const scene::Asset> asset, const ShadowSettings& settings,
                                       uint32_t width = kWidth, uint32_t height = kHeight) {
    FrameLoopOptions options;
    options.width = width;
    options.height = height;
    options.scene_asset = std::move(asset);
    options.shadow_settings = settings;
    options.captures.push_back("visibility");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }

  static std::vector<float> render(FrameLoop& loop) {
    const Status status = loop.render_offscreen();
    EXPECT_TRUE(status.ok()) << status.error().message;
    std::vector<float> v = test_support::captured_floats(loop, "visibility");
    EXPECT_EQ(v.size(), size_t{loop.width()} * loop.height());
    return v;
  }

  // The ground truth for the frame `loop` drew last.
  static std::unique_ptr<Reference> make_reference(FrameLoop& loop) {
    auto ref = std::make_unique<Reference>();
    // Camera-relative, like the GPU's data: a scene far from the origin keeps its detail.
    const RayTracingFrame frame = ray_tracing_frame(loop.registry(), loop.scene().asset, loop.packet());
    ref->scene.add_mesh(frame.positions, frame.indices);
    ref->scene.commit();
    ref->camera = {frame.view_proj, glm::vec3(0.0f), loop.width(), loop.height()};
    ref->light = {frame.light_center, frame.light_axis_u, frame.light_axis_v, frame.light_half_width,
                  frame.light_half_height};
    ref->samples = frame.light_samples;
    ref->receivers = groundtruth::trace_receivers(ref->scene, ref->camera);
    ref->compared = ref->receivers;
    groundtruth::exclude_silhouettes(ref->compared, ref->camera.position);
    return ref;
  }

  // Traced from exactly the light samples the GPU used this frame.
  static metrics::VisibilityImage matched(const Reference& ref, const FrameLoop& loop) {
    (void)loop;
    return groundtruth::render_matched(ref.scene, ref.compared, ref.samples).image;
  }
  static metrics::VisibilityImage converged(const Reference& ref, uint32_t strata = 16) {
    return groundtruth::render_converged(ref.scene, ref.compared, ref.light, {.strata_per_axis = strata}).image;
  }

  static metrics::RegionStats compare(const std::vector<float>& gpu, const metrics::VisibilityImage& reference,
                                      float bad_threshold = 0.1f) {
    return metrics::compare_visibility(reference.width, reference.height, gpu, reference.visibility,
                                       reference.receiver_mask, {.bad_threshold = bad_threshold})
        .receivers;
  }
};

// 1. Nothing to draw but a light: no zero-size buffer or image (the validation
// layer would report it), and every pixel is sky, visibility 1.
// With and without a camera node (without one, the camera frames the empty
// bounds).

}  // namespace penumbra::render::stress
