// The shadow stress cases at the edges of the input (shadow_stress.h has the
// stage and the fixture): a one-sided sheet, degenerate triangles, a far-away,
// tiny or huge scene, V at the device's limits, and determinism across runs
// and thread counts.
#include "shadow_stress.h"

namespace penumbra::render {
namespace {

using namespace stress;

TEST_F(ShadowStress, ThinOneSidedOccluderCastsItsShadow) {
  SceneBuilder b;
  b.ground(5.0f)
      .quad(glm::vec3(0.0f, 1.5f, 0.0f), glm::vec3(0.6f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 0.6f))  // x cross z = -y
      .light(glm::vec3(0.5f, 4.0f, 0.0f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(-3.0f, 4.0f, 6.0f), glm::vec3(0.0f, 0.5f, 0.0f));
  for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
    auto loop = make_loop(b.build(), settings_for(technique, 16, 512));
    ASSERT_TRUE(loop);
    const std::vector<float> v = render(*loop);
    auto ref = make_reference(*loop);
    const metrics::VisibilityImage truth = converged(*ref);
    const metrics::RegionStats s = compare(v, truth);
    // What a sheet that cast nothing would score: every pixel lit.
    const double unshadowed_rmse = compare(std::vector<float>(v.size(), 1.0f), truth).rmse;
    std::printf("one-sided sheet, %s: rmse %.4f (no shadow at all would be %.4f)\n",
                shadow_technique_name(technique).data(), s.rmse, unshadowed_rmse);
    ASSERT_GT(unshadowed_rmse, 0.1);
    // Measured 0.012 (MVR) and 0.010 (PCSS), against 0.19 for no shadow.
    EXPECT_LT(s.rmse, 0.03);
  }
}

// Zero-area triangles (a repeated index, three equal points, collinear
// points) and slivers 1e-6 m wide, in the air over the floor and inside the
// scene's bounds (so that they cannot move the light views' fit).
scene::Primitive degenerate_triangles() {
  scene::Primitive p;
  const auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    for (const glm::vec3& q : {a, b, c}) {
      p.indices.push_back(static_cast<uint32_t>(p.positions.size()));
      p.positions.push_back(q);
      p.normals.push_back(glm::vec3(0.0f, 1.0f, 0.0f));
    }
  };
  add(glm::vec3(-2.0f, 0.8f, 1.0f), glm::vec3(-2.0f, 0.8f, 1.0f), glm::vec3(-2.0f, 0.8f, 1.0f));  // a point
  add(glm::vec3(-2.0f, 0.2f, 0.0f), glm::vec3(-1.5f, 0.5f, 0.0f), glm::vec3(-1.0f, 0.8f, 0.0f));  // collinear
  add(glm::vec3(-2.0f, 0.9f, -1.0f), glm::vec3(2.0f, 0.9f, -1.0f), glm::vec3(2.0f, 0.9f, -1.0f + 1e-6f));  // sliver
  add(glm::vec3(1.0f, 0.7f, -2.0f), glm::vec3(1.0f, 0.7f, 2.0f), glm::vec3(1.0f + 1e-6f, 0.7f, 0.0f));    // sliver
  const auto first = static_cast<uint32_t>(p.positions.size() - 1);
  for (uint32_t i : {first, first, first - 1}) p.indices.push_back(i);  // a repeated index
  return p;
}

// 8. Degenerate and sliver triangles change nothing: no validation error, no
// NaN, and the image of the same scene without them.
TEST_F(ShadowStress, DegenerateTrianglesChangeNothing) {
  for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
    auto clean = make_loop(box_on_ground().build(), settings_for(technique, 16, 512));
    auto dirty = make_loop(box_on_ground().primitive(degenerate_triangles()).build(), settings_for(technique, 16, 512));
    ASSERT_TRUE(clean && dirty);
    const std::vector<float> a = render(*clean);
    const std::vector<float> b = render(*dirty);
    dump(std::string("clean_") + shadow_technique_name(technique).data(), a, kWidth, kHeight);
    dump(std::string("dirty_") + shadow_technique_name(technique).data(), b, kWidth, kHeight);
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += std::abs(a[i] - b[i]) > 0.1f ? 1 : 0;
    std::printf("degenerate triangles, %s: rms difference %.5f, %zu px differ by > 0.1, %zu non-finite\n",
                shadow_technique_name(technique).data(), rms_difference(a, b), differ, count_non_finite(b));
    EXPECT_EQ(count_non_finite(b), 0u);
    EXPECT_LT(rms_difference(a, b), 0.01);
  }
}

// 9. The same scene moved far away, shrunk or blown up (camera and light
// with it): its error against its own reference stays what it was.
struct Placement {
  const char* name;
  glm::vec3 translation;
  float scale;
  double bound;  // on |rmse - rmse(identity)|; 0: beyond the range, only recorded
};

// Bounds: the 1e-3 on |rmse - rmse(identity)| for translations by 1e3
// and 1e4 and scales by 1e-3 and 1e3. Measured (MVR 16 x 512^2, 320x180):
// 0.00001 at 1e3, 0.00013 at 1e4, 0.00000 at scale 1e-3, 0.00014 at scale 1e3.
// That needs camera-relative data end to end: model matrices, views and the
// resolve's inverse formed in double on the CPU (FramePacket), and the
// reference traced on camera-relative triangles (render::ray_tracing_frame).
// Before that, 1e3 gave 0.0152 and 1e4 0.48. Beyond the range: 0.0022 at 1e5
// and 0.0069 at 1e6 (float vertex positions themselves, 1 cm apart at 1e5),
// recorded in docs/BENCHMARKS.md, not asserted.
TEST_F(ShadowStress, TranslatedAndScaledScenesKeepTheirError) {
  const Placement placements[] = {
      {"identity", glm::vec3(0.0f), 1.0f, 0.0},      {"scale 1e-3", glm::vec3(0.0f), 1e-3f, 1e-3},
      {"scale 1e3", glm::vec3(0.0f), 1e3f, 1e-3},    {"translate 1e3", glm::vec3(1e3f), 1.0f, 1e-3},
      {"translate 1e2", glm::vec3(1e2f), 1.0f, 1e-3}, {"translate 3e2", glm::vec3(3e2f), 1.0f, 1e-3},
      {"translate 1e4", glm::vec3(1e4f), 1.0f, 1e-3}, {"translate 1e5", glm::vec3(1e5f), 1.0f, 0.0},
      {"translate 1e6", glm::vec3(1e6f), 1.0f, 0.0}, {"scale 1e-5", glm::vec3(0.0f), 1e-5f, 0.0},
      {"scale 1e5", glm::vec3(0.0f), 1e5f, 0.0}};
  double baseline = 0.0;
  std::vector<float> baseline_gpu, baseline_truth;
  // gpu/ref drift: RMS change of the GPU image and of the reference against
  // the untransformed ones (which of the two moved).
  std::printf("%-14s %8s %9s %9s %9s %9s %7s %7s\n", "placement", "rmse", "delta", "receivers", "gpu drift",
              "ref drift", "leak", "over");
  for (const Placement& placement : placements) {
    auto loop = make_loop(box_on_ground(placement.translation, placement.scale).build(),
                          settings_for(ShadowTechnique::Mvr, 16, 512), 320, 180);
    ASSERT_TRUE(loop);
    const std::vector<float> v = render(*loop);
    auto ref = make_reference(*loop);
    const metrics::VisibilityImage truth = matched(*ref, *loop);
    dump(std::string("placement_") + placement.name, v, 320, 180, &truth);
    const metrics::RegionStats s = compare(v, truth);
    if (baseline_gpu.empty()) {  // the first placement is the identity
      baseline = s.rmse;
      baseline_gpu = v;
      baseline_truth = truth.visibility;
    }
    const double delta = std::abs(s.rmse - baseline);
    std::printf("%-14s %8.5f %9.5f %9zu %9.5f %9.5f %7.4f %7.4f%s\n", placement.name, s.rmse, delta, s.pixel_count,
                rms_difference(v, baseline_gpu), rms_difference(truth.visibility, baseline_truth), s.light_leak_rate,
                s.over_shadow_rate, delta > 1e-3 ? "  (off by > 1e-3)" : "");
    if (placement.bound > 0.0) {
      EXPECT_LE(delta, placement.bound) << placement.name;
    }
  }
}

// 10. V at both ends: one view is a hard shadow; the most views a resolve
// reads (PENUMBRA_MAX_LIGHT_VIEWS, its uniform buffer, or fewer where the
// device's image layers or uniform range end first) are accepted and render,
// and one more is refused with a message that names the limit.
TEST_F(ShadowStress, ViewCountAtTheDeviceLimits) {
  auto loop = make_loop(box_on_ground().build(), settings_for(ShadowTechnique::Mvr, 1, 256));
  ASSERT_TRUE(loop);
  const std::vector<float> one = render(*loop);
  ASSERT_EQ(loop->packet().area.views.size(), 1u);
  auto ref = make_reference(*loop);
  const metrics::RegionStats s = compare(one, matched(*ref, *loop), 0.5f);
  std::printf("V = 1: |e| > 0.5 at %.4f of %zu receivers\n", s.bad_rate, s.pixel_count);
  EXPECT_LE(s.bad_rate, 0.01);

  const auto& limits = device().properties.limits;
  const uint32_t views = std::min({uint32_t{PENUMBRA_MAX_LIGHT_VIEWS}, limits.maxImageArrayLayers,
                                   static_cast<uint32_t>(limits.maxUniformBufferRange / sizeof(shader::ShadowView))});
  const Status at_max = loop->set_shadow_settings(settings_for(ShadowTechnique::Mvr, views, 256));
  ASSERT_TRUE(at_max.ok()) << at_max.error().message;
  const Status beyond = loop->set_shadow_settings(settings_for(ShadowTechnique::Mvr, views + 1, 256));
  ASSERT_FALSE(beyond.ok());
  std::printf("V = %u: %s\n", views + 1, beyond.error().message.c_str());
  // The settings table's range (1..PENUMBRA_MAX_LIGHT_VIEWS) or, on a device
  // whose uniform buffers or layers hold fewer, the device's "at most N".
  EXPECT_NE(beyond.error().message.find(std::to_string(views)), std::string::npos) << beyond.error().message;

  ASSERT_TRUE(loop->set_shadow_settings(settings_for(ShadowTechnique::Mvr, views, 256)).ok());
  const auto start = std::chrono::steady_clock::now();
  const std::vector<float> many = render(*loop);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(loop->packet().area.views.size(), views);
  const metrics::RegionStats m = compare(many, matched(*make_reference(*loop), *loop));  // this frame's samples
  std::printf("V = %u, R = 256: %.2f s, rmse %.4f against matched, %zu non-finite\n", views, seconds, m.rmse,
              count_non_finite(many));
  EXPECT_EQ(count_non_finite(many), 0u);
  // Measured 0.0109 at V = 256 (and 0.0108 at 2048 when the resolve read its
  // views from a storage buffer): the map's 256^2 texels limit it, not V.
  EXPECT_LT(m.rmse, 0.03);
}

// 11. The same frame twice in one process gives the same bits. With
// PENUMBRA_DETERMINISM_OUT set, the hashes go to that file: ctest runs this
// under LP_NUM_THREADS=1 and =2 and compares the two files.
TEST_F(ShadowStress, DeterminismAcrossRunsAndThreads) {
  std::string hashes;
  for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
    auto first = make_loop(box_on_ground().build(), settings_for(technique, 16, 256));
    auto second = make_loop(box_on_ground().build(), settings_for(technique, 16, 256));
    ASSERT_TRUE(first && second);
    const std::vector<float> a = render(*first);
    const std::vector<float> b = render(*second);
    EXPECT_EQ(hash_of(a), hash_of(b));
    EXPECT_EQ(a, b);
    char line[64];
    std::snprintf(line, sizeof(line), "%s %016llx\n", shadow_technique_name(technique).data(),
                  static_cast<unsigned long long>(hash_of(a)));
    hashes += line;
  }
  std::printf("%s", hashes.c_str());
  if (const char* path = std::getenv("PENUMBRA_DETERMINISM_OUT")) {
    std::ofstream out(path, std::ios::trunc);
    out << hashes;
    EXPECT_TRUE(out.good()) << path;
  }
}


}  // namespace
}  // namespace penumbra::render
