// Numerical-stability stress cases of the area-light shadow techniques (MVR,
// PCSS) on lavapipe, under validation: scenes built in code that push one
// thing to its limit each (an empty scene, a zero-size light, a light shut in
// a box, receivers behind the light's plane, a contact shadow, a grazing
// light, a one-sided sheet, degenerate triangles, a far-away or tiny or huge
// scene, V at its limits, determinism), measured against the Embree ground
// truth of the same frame where there is one. Every tolerance quotes the
// value measured on lavapipe when it was set.
// (shadow_stress_limits_test.cpp has the rest.)
#include "shadow_stress.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

using namespace stress;

TEST_F(ShadowStress, EmptySceneRendersAllLit) {
  SceneBuilder with_camera, without_camera;
  with_camera.light(glm::vec3(0.0f, 3.0f, 0.0f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(0.0f, 2.0f, 5.0f), glm::vec3(0.0f));
  without_camera.light(glm::vec3(0.0f, 3.0f, 0.0f), kDown, 1.0f, 1.0f);
  for (const SceneBuilder* b : {&with_camera, &without_camera}) {
    for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
      auto loop = make_loop(b->build(), settings_for(technique, 4, 64));
      ASSERT_TRUE(loop);
      const std::vector<float> v = render(*loop);
      size_t not_one = 0;
      for (float x : v) not_one += x == 1.0f ? 0 : 1;
      std::printf("empty scene (%s camera), %s: %zu of %zu pixels not 1\n", b == &with_camera ? "a" : "no",
                  shadow_technique_name(technique).data(), not_one, v.size());
      EXPECT_EQ(not_one, 0u);
    }
  }
}

// 2. A zero-size light is a point light: both techniques give the one-ray
// hard shadow from its centre.
TEST_F(ShadowStress, ZeroSizeLightIsAOneRayHardShadow) {
  const SceneBuilder b = box_on_ground(glm::vec3(0.0f), 1.0f, 0.0f);
  for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
    auto loop = make_loop(b.build(), settings_for(technique, 16, 512), 320, 180);
    ASSERT_TRUE(loop);
    const std::vector<float> v = render(*loop);
    ASSERT_EQ(loop->packet().area.samples.size(), 1u);
    auto ref = make_reference(*loop);
    const metrics::VisibilityImage truth = matched(*ref, *loop);
    dump(std::string("zero_size_") + shadow_technique_name(technique).data(), v, 320, 180, &truth);
    const metrics::RegionStats s = compare(v, truth, 0.5f);
    std::printf("zero-size light, %s: rmse %.4f, |e| > 0.5 at %.4f of %zu receivers\n",
                shadow_technique_name(technique).data(), s.rmse, s.bad_rate, s.pixel_count);
    // Measured 0.0004 for both (14 px; rmse 0.019); the bound is the 1%.
    EXPECT_LE(s.bad_rate, 0.01);
  }
}

// 3. A light shut in a closed box: nothing outside gets any of it.
TEST_F(ShadowStress, LightInsideAClosedBoxLightsNothingOutside) {
  SceneBuilder b;
  b.ground(5.0f)
      .box(glm::vec3(0.0f, 2.0f, 0.0f), glm::vec3(0.5f))
      .light(glm::vec3(0.0f, 2.0f, 0.0f), kDown, 0.4f, 0.4f)
      .camera(glm::vec3(0.0f, 4.0f, 6.0f), glm::vec3(0.0f));
  for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
    auto loop = make_loop(b.build(), settings_for(technique, 16, 256));
    ASSERT_TRUE(loop);
    // VIR's hardest case: the walls run up to the light's plane, where the
    // views' texels shrink to nothing at the edges of their 85-degree frusta
    // (a wall there is magnified up to 16 times, but only down its slope).
    // With isotropic sampling that asked for 22 M points at level 0, more
    // than one level's 8.4 M; sampling dense down the slope and coarse along
    // it (vir_triangle.glsl) needs 3.5 M. The first frame grows the
    // capacity from its default and says so; the second is whole.
    if (technique == ShadowTechnique::Vir) {
      render(*loop);
      const points::PointStats& first = loop->point_stats();
      std::printf("light in a box, vir, first frame: %s\n", describe(first).c_str());
      EXPECT_GT(first.static_set.overflow(), 0u) << "an overflow must be reported, never silent";
    }
    const std::vector<float> v = render(*loop);
    if (technique == ShadowTechnique::Vir) {
      std::printf("light in a box, vir: %s\n", describe(loop->point_stats()).c_str());
      EXPECT_EQ(loop->point_stats().static_set.overflow(), 0u);
    }
    auto ref = make_reference(*loop);
    dump(std::string("in_box_") + shadow_technique_name(technique).data(), v, kWidth, kHeight);
    float brightest = 0.0f;
    double sum = 0.0;
    size_t receivers = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      if (!ref->receivers.mask[i]) continue;
      ++receivers;
      sum += v[i];
      brightest = std::max(brightest, v[i]);
    }
    std::printf("light in a box, %s: mean %.4f, brightest %.4f of %zu receivers, %zu non-finite\n",
                shadow_technique_name(technique).data(), sum / static_cast<double>(receivers), brightest, receivers,
                count_non_finite(v));
    EXPECT_EQ(count_non_finite(v), 0u);
    // Measured 0 for both. Before the fixes: 1 on the whole floor (MVR and
    // PCSS: a view 700 tangent units wide, see light_view.cpp) and on the
    // box's top (PCSS: lit as outside the view before the tangent-plane test).
    EXPECT_LE(brightest, 0.02f);
  }
}

// 3b. VIR on a wall that runs through the light's plane: its near end is
// split again and again (vir_split.glsl), and every part must make its
// points. Watertight against MVR's maps of the same frame. Measured before
// the split went breadth first: lavapipe cut the depth-first walk short
// (its 65,535-iteration loop limit) and a box's walls lost two thirds of
// their texels.
TEST_F(ShadowStress, VirWallThroughTheLightPlaneIsWatertight) {
  const std::shared_ptr<const scene::Asset> asset = wall_through_the_light_plane().build();
  std::vector<std::vector<float>> maps;
  points::PointStats vir_stats;
  for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Vir}) {
    FrameLoopOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.scene_asset = asset;
    options.shadow_settings = settings_for(technique, 8, 256);
    options.captures.push_back("shadow_maps");
    auto loop = FrameLoop::create(device(), options);
    ASSERT_TRUE(loop.ok()) << loop.error().message;
    for (int frame = 0; frame < 2; ++frame) ASSERT_TRUE(loop.value()->render_offscreen().ok());
    maps.push_back(test_support::captured_floats(*loop.value(), "shadow_maps"));
    if (technique == ShadowTechnique::Vir) vir_stats = loop.value()->point_stats();
  }
  ASSERT_EQ(maps[0].size(), maps[1].size());
  uint64_t covered = 0, holes = 0;
  for (size_t i = 0; i < maps[0].size(); ++i) {
    if (!(maps[0][i] < 1.0f)) continue;
    ++covered;
    holes += !std::isfinite(maps[1][i]);
  }
  std::printf("wall through the light plane, vir: %s; %llu of %llu covered texels are holes\n",
              describe(vir_stats).c_str(), static_cast<unsigned long long>(holes),
              static_cast<unsigned long long>(covered));
  EXPECT_GT(vir_stats.static_set.pieces, 0u) << "the wall must have been split";
  EXPECT_EQ(vir_stats.static_set.overflow(), 0u);
  EXPECT_GT(covered, maps[0].size() / 4);
  EXPECT_LE(holes, covered / 1000) << "every part of the split wall makes its points";
}

// 3c. The split levels adapt: a generation runs only as many as the last one
// needed, and a part that wants to split deeper makes the set again with all
// of them. Moving the light closer to the wall asks for deeper splits than
// the far position used; after that the set must equal a fresh one made at
// the near position (else the parts past the old depth stay too dense).
TEST_F(ShadowStress, VirSplitLevelsGrowWhenTheLightMovesCloser) {
  const std::shared_ptr<const scene::Asset> asset = wall_through_the_light_plane().build();
  auto moving = make_loop(asset, settings_for(ShadowTechnique::Vir, 8, 256));
  auto fresh = make_loop(asset, settings_for(ShadowTechnique::Vir, 8, 256));
  ASSERT_TRUE(moving && fresh);
  AreaLight& light = moving->registry().get<AreaLight>(moving->scene().light);
  light.shape.center.x += 2.0f;  // 3.5 m from the wall
  for (int frame = 0; frame < 3; ++frame) render(*moving);
  const uint32_t far_levels = moving->point_stats().static_set.split_levels;
  light.shape.center.x -= 2.0f;  // back to 1.5 m, where the fresh loop's light is
  for (int frame = 0; frame < 4; ++frame) render(*moving);
  for (int frame = 0; frame < 2; ++frame) render(*fresh);
  const points::PointSetStats& a = moving->point_stats().static_set;
  const points::PointSetStats& b = fresh->point_stats().static_set;
  std::printf("split levels: far %u, near %u (fresh %u); points %llu against %llu\n", far_levels, a.split_levels,
              b.split_levels, static_cast<unsigned long long>(a.points(0)), static_cast<unsigned long long>(b.points(0)));
  ASSERT_LT(far_levels, b.split_levels) << "the test needs the near light to split deeper";
  EXPECT_EQ(a.split_levels, b.split_levels);
  EXPECT_EQ(a.points(0), b.points(0));
}

// 4. Receivers behind or on the light's plane: a wall through it, a light
// shining sideways over a floor that runs on behind it, a light lying in the
// floor's plane. Whatever the techniques make of those, no NaN or Inf, and
// every value in [0, 1].
TEST_F(ShadowStress, ReceiversBehindOrOnTheLightPlaneStayFinite) {
  SceneBuilder wall = wall_through_the_light_plane();
  SceneBuilder sideways;
  sideways.ground(5.0f)
      .box(glm::vec3(1.5f, 0.5f, 0.0f), glm::vec3(0.3f))
      .light(glm::vec3(0.0f, 1.0f, 0.0f), facing(glm::vec3(1.0f, 0.0f, 0.0f)), 1.0f, 1.0f)
      .camera(glm::vec3(0.0f, 5.0f, 7.0f), glm::vec3(0.0f));
  SceneBuilder in_plane;
  in_plane.ground(5.0f)
      .box(glm::vec3(1.5f, 0.5f, 0.0f), glm::vec3(0.3f))
      .light(glm::vec3(0.0f, 0.0f, 0.0f), kDown, 1.0f, 1.0f)
      .camera(glm::vec3(0.0f, 5.0f, 7.0f), glm::vec3(0.0f));
  const std::pair<const char*, SceneBuilder*> scenes[] = {
      {"wall through the light plane", &wall}, {"light shining sideways", &sideways}, {"light in the floor", &in_plane}};
  for (const auto& [name, builder] : scenes) {
    auto loop = make_loop(builder->build(), settings_for(ShadowTechnique::Mvr, 16, 256));
    ASSERT_TRUE(loop);
    for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
      ASSERT_TRUE(loop->set_shadow_settings(settings_for(technique, 16, 256)).ok());
      const std::vector<float> v = render(*loop);
      std::printf("%s, %s: %zu non-finite, %zu outside [0,1]\n", name, shadow_technique_name(technique).data(),
                  count_non_finite(v), count_outside_unit(v));
      EXPECT_EQ(count_non_finite(v), 0u) << name;
      EXPECT_EQ(count_outside_unit(v), 0u) << name;
    }
  }
}

// The ground pixels that touch the box in the image (a 3x3 neighbour on the
// box) and that the reference has fully dark: where a contact shadow leaks.
// Not those that also touch a lit pixel: there a rasterizer and a ray through
// the pixel centre may pick different surfaces (the lit face next door), which
// measures coverage, not the shadow.
// Receivers are camera-relative: the floor is at y = ground_y.
std::vector<size_t> contact_ring(const groundtruth::Receivers& r, const metrics::VisibilityImage& reference,
                                 float ground_y) {
  const auto on_ground = [&](size_t i) { return r.mask[i] && std::abs(r.positions[i].y - ground_y) < 1e-3f; };
  const auto on_box = [&](size_t i) { return r.mask[i] && r.positions[i].y > ground_y + 1e-3f; };
  std::vector<size_t> ring;
  for (uint32_t y = 1; y + 1 < r.height; ++y)
    for (uint32_t x = 1; x + 1 < r.width; ++x) {
      const size_t i = size_t{y} * r.width + x;
      if (!on_ground(i) || reference.visibility[i] > 0.0f) continue;
      bool touches_box = false, touches_light = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto j = static_cast<size_t>(static_cast<int>(i) + dy * static_cast<int>(r.width) + dx);
          touches_box = touches_box || on_box(j);
          touches_light = touches_light || (r.mask[j] && reference.visibility[j] > 0.1f);
        }
      if (touches_box && !touches_light) ring.push_back(i);
    }
  return ring;
}

// 5. A box resting on the floor: its shadow reaches right up to its foot, no
// light leaks in under the edge (the classic peter-panning of depth biases).
TEST_F(ShadowStress, ContactShadowDoesNotLeakAtTheFootOfABox) {
  for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
    // The stage seen from close by, so that the box's shadowed foot (its -x
    // side) runs across a hundred pixels.
    SceneBuilder b;
    b.ground(5.0f)
        .box(glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0.5f))
        .light(glm::vec3(1.5f, 4.0f, 1.2f), kDown, 1.0f, 1.0f)
        .camera(glm::vec3(-2.2f, 1.6f, 2.2f), glm::vec3(0.0f, 0.3f, 0.0f));
    // R = 1024 for MVR: at 512 (2.6 cm texels on the floor) 2 of the 76 ring
    // pixels, both within 6 cm of the box's near corner where the lit face's
    // foot meets the shadowed one, leak by 0.4-0.5 (silhouette aliasing in the
    // light's map); at 1024 none do.
    const uint32_t resolution = technique == ShadowTechnique::Mvr ? 1024 : 512;
    auto loop = make_loop(b.build(), settings_for(technique, 16, resolution), 320, 180);
    ASSERT_TRUE(loop);
    const std::vector<float> v = render(*loop);
    auto ref = make_reference(*loop);
    // Every receiver, silhouettes included: the ring lies on the silhouette.
    const metrics::VisibilityImage truth =
        technique == ShadowTechnique::Pcss
            ? groundtruth::render_converged(ref->scene, ref->receivers, ref->light, {.strata_per_axis = 16}).image
            : groundtruth::render_matched(ref->scene, ref->receivers, ref->samples).image;
    const std::vector<size_t> ring = contact_ring(ref->receivers, truth, -loop->packet().world.camera_position.y);
    dump(std::string("contact_") + shadow_technique_name(technique).data(), v, 320, 180, &truth);
    size_t leaks = 0;
    float worst = 0.0f;
    for (size_t i : ring) {
      if (v[i] > truth.visibility[i] + 0.1f && leaks < 8) {  // where, for a look at a failure
        const glm::vec3 q = ref->receivers.positions[i] + loop->packet().world.camera_position;
        std::printf("  leak at (%zu, %zu): %.3f, ground point (%.3f, %.3f)\n", i % loop->width(), i / loop->width(),
                    static_cast<double>(v[i]), static_cast<double>(q.x), static_cast<double>(q.z));
      }
      leaks += v[i] > truth.visibility[i] + 0.1f ? 1 : 0;
      worst = std::max(worst, v[i]);
    }
    const double leak_rate = ring.empty() ? 0.0 : static_cast<double>(leaks) / static_cast<double>(ring.size());
    std::printf("contact ring, %s: %zu px, leaks %.4f, brightest %.3f\n", shadow_technique_name(technique).data(),
                ring.size(), leak_rate, worst);
    ASSERT_GT(ring.size(), 50u) << "the camera must see the shadowed foot of the box";
    // MVR: the 1% (measured 0 of 76). PCSS: measured 7 of 76 (0.092)
    // at any R (512 to 2048), all within 12 cm of the near corner: its one
    // mean blocker depth comes from the whole search disk (the box's top face
    // a metre up), so it widens the filter to ~6 texels right at the contact
    // and reaches the lit floor past the corner. PCSS's planar-blocker model,
    // not a bias; bounded here so it cannot spread along the foot.
    EXPECT_LE(leak_rate, technique == ShadowTechnique::Mvr ? 0.01 : 0.12);
  }
}

// 6. A light low over a bare floor: nothing but the floor itself could shadow
// it, and with the whole rectangle above the floor the reference is 1 there.
TEST_F(ShadowStress, GrazingLightOnABareFloorHasNoAcne) {
  for (float degrees : {5.0f, 7.0f, 10.0f}) {
    const float elevation = glm::radians(degrees), distance = 40.0f;
    const glm::vec3 light(0.0f, distance * std::sin(elevation), -distance * std::cos(elevation));
    SceneBuilder b;
    b.ground(20.0f).light(light, facing(-light), 2.0f, 2.0f).camera(glm::vec3(0.0f, 12.0f, 22.0f), glm::vec3(0.0f));
    auto loop = make_loop(b.build(), settings_for(ShadowTechnique::Mvr, 16, 512));
    ASSERT_TRUE(loop);
    for (ShadowTechnique technique : {ShadowTechnique::Mvr, ShadowTechnique::Pcss, ShadowTechnique::Vir}) {
      ASSERT_TRUE(loop->set_shadow_settings(settings_for(technique, 16, 512)).ok());
      const std::vector<float> v = render(*loop);
      auto ref = make_reference(*loop);
      const metrics::VisibilityImage truth = converged(*ref, 4);
      float darkest_truth = 1.0f;
      for (size_t i = 0; i < v.size(); ++i)
        if (truth.receiver_mask[i]) darkest_truth = std::min(darkest_truth, truth.visibility[i]);
      const metrics::RegionStats s = compare(v, truth);
      std::printf("grazing light (%.0f deg), %s: over-shadowed %.5f of %zu receivers, rmse %.5f, reference >= %.3f\n",
                  static_cast<double>(degrees), shadow_technique_name(technique).data(), s.over_shadow_rate,
                  s.pixel_count, s.rmse, static_cast<double>(darkest_truth));
      ASSERT_EQ(darkest_truth, 1.0f) << "the whole light must be above the floor";
      // Measured 0 at 5, 7 and 10 degrees for both: the tangent-plane test
      // and the normal offset keep the floor off its own map. The 0.1%.
      EXPECT_LE(s.over_shadow_rate, 0.001);
    }
  }
}

// 7. A one-sided sheet facing away from the light still casts its shadow
// (the shadow passes cull nothing).

}  // namespace
}  // namespace penumbra::render
