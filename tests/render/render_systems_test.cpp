// The Render phase as ECS systems (frame/render_systems.h): every pass names
// the system that added it, the schedule's printout lists them, a conflicting
// render system is a schedule error like any other, and the frame graph the
// systems build is the same bit for bit at 1, 2 and 8 threads and in shuffled
// order. GPU tests: lavapipe under validation.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "anim/animation_systems.h"
#include "fg/plan_dump.h"
#include "gpu/testing/gpu_test_fixture.h"
#include "frame/frame_loop.h"
#include "frame/render_systems.h"
#include "render/skinning_system.h"
#include "render/systems.h"
#include "support/frame_captures.h"

namespace penumbra::render {
namespace {

const std::string kScene = std::string(PENUMBRA_CONTENT_DIR) + "/scene_10k.gltf";

class RenderSystemsTest : public GpuTest {
 protected:
  std::unique_ptr<FrameLoop> make_loop(uint32_t threads, ShadowTechnique technique = ShadowTechnique::Vir) {
    FrameLoopOptions options;
    options.width = 240;
    options.height = 135;
    options.scene_path = kScene;
    options.shadow_technique = technique;
    options.shadow_views = 8;
    options.shadow_resolution = 128;
    options.schedule_threads = threads;
    // Stage 2 holds three serial systems (depth_prepass, directional_shadow,
    // shadow_points), so an order of serial systems that depended on timing
    // or shuffle would show in the plan; the capture adds the last pass.
    options.captures.push_back("visibility");
    auto loop = FrameLoop::create(device(), options);
    EXPECT_TRUE(loop.ok()) << loop.error().message;
    return loop.ok() ? std::move(loop).value() : nullptr;
  }

  struct Frames {
    std::vector<std::string> plans;
    std::vector<uint8_t> last_pixels;
  };
  static Frames render(FrameLoop& loop, int frames) {
    Frames out;
    for (int i = 0; i < frames; ++i) {
      const Status status = loop.render_offscreen();
      EXPECT_TRUE(status.ok()) << status.error().message;
      out.plans.push_back(loop.plan_text());
    }
    out.last_pixels = test_support::captured_pixels(loop);
    return out;
  }
};

TEST_F(RenderSystemsTest, EveryPassNamesTheSystemThatAddedIt) {
  auto loop = make_loop(1);
  ASSERT_TRUE(loop);
  render(*loop, 2);
  const fg::CompiledGraph& compiled = loop->graph().compiled();
  ASSERT_FALSE(compiled.passes.empty());
  for (const fg::CompiledPass& pass : compiled.passes) EXPECT_FALSE(pass.owner.empty()) << pass.name;
  for (const fg::CulledPass& pass : compiled.culled) EXPECT_FALSE(pass.owner.empty()) << pass.name;
  for (const fg::CulledPass& pass : loop->graph().skipped()) EXPECT_FALSE(pass.owner.empty()) << pass.name;
  const std::string plan = loop->plan_text();
  EXPECT_NE(plan.find("depth_prepass (declared 2, system depth_prepass)"), std::string::npos) << plan;
  EXPECT_NE(plan.find("system shadow_maps)"), std::string::npos) << plan;
  const std::string schedule = loop->schedule_text();
  EXPECT_NE(schedule.find("shadow_points (stage 2, serial)"), std::string::npos) << schedule;
  EXPECT_NE(schedule.find("shadow_maps (stage 3, serial)"), std::string::npos) << schedule;
  EXPECT_NE(schedule.find("         shadow_resolve\n"), std::string::npos) << schedule;
  EXPECT_NE(schedule.find("         vir_points_static (skipped: "), std::string::npos)
      << "frame 2 keeps the static points, and the system that skipped them says so:\n" << schedule;
}

TEST_F(RenderSystemsTest, ThePlanAndImageAreTheSameAtEveryThreadCountAndShuffle) {
  auto reference_loop = make_loop(1);
  ASSERT_TRUE(reference_loop);
  const Frames reference = render(*reference_loop, 3);
  reference_loop.reset();
  struct Run { uint32_t threads; uint64_t shuffle_seed; };
  for (const Run run : {Run{2, 0}, Run{8, 0}, Run{1, 11}, Run{8, 12}}) {
    auto loop = make_loop(run.threads);
    ASSERT_TRUE(loop);
    if (run.shuffle_seed) loop->schedule().enable_shuffle(run.shuffle_seed);
    const Frames frames = render(*loop, 3);
    for (size_t f = 0; f < frames.plans.size(); ++f)
      EXPECT_EQ(frames.plans[f], reference.plans[f])
          << run.threads << " threads, shuffle seed " << run.shuffle_seed << ", frame " << f;
    EXPECT_TRUE(frames.last_pixels == reference.last_pixels)
        << run.threads << " threads, shuffle seed " << run.shuffle_seed << ": the image differs";
  }
}

// Skinning is per character: the demo scene's two characters each get a
// pass; with the bystander's clips stopped it stands still and costs nothing
// while the walker walks on; paused, the walker costs nothing either; turned
// away from, neither it nor its shadow in view, it leaves the frame. The plan
// says why each time.
TEST_F(RenderSystemsTest, CharactersArePausedStillOrOffScreenAndTheySkipWithTheReason) {
  auto loop = make_loop(1, ShadowTechnique::Mvr);
  ASSERT_TRUE(loop);
  render(*loop, 1);
  std::string plan = loop->plan_text();
  EXPECT_NE(plan.find("] skin_walker (declared 0, system skin_meshes)"), std::string::npos) << plan;
  EXPECT_NE(plan.find("] skin_bystander (declared 1, system skin_meshes)"), std::string::npos) << plan;
  auto& playback = loop->registry().get<anim::AnimationPlayback>(loop->scene().asset);
  const scene::Asset& asset = *loop->registry().get<anim::AssetInstance>(loop->scene().asset).asset;
  std::erase_if(playback.layers, [&](const anim::ClipPlayer& layer) {
    return asset.animations[static_cast<size_t>(layer.animation)].name.starts_with("bystander/");
  });
  render(*loop, 3);
  plan = loop->plan_text();
  EXPECT_NE(plan.find("] skin_walker (declared 0, system skin_meshes)"), std::string::npos) << plan;
  EXPECT_NE(plan.find("  skin_bystander (system skin_meshes): pose unchanged"), std::string::npos) << plan;
  loop->registry().get<anim::AnimationPlayback>(loop->scene().asset).playing = false;
  render(*loop, 2);
  plan = loop->plan_text();
  EXPECT_EQ(plan.find("] skin_walker ("), std::string::npos) << plan;
  EXPECT_NE(plan.find("  skin_walker (system skin_meshes): pose unchanged"), std::string::npos) << plan;

  loop->registry().get<anim::AnimationPlayback>(loop->scene().asset).playing = true;
  const size_t draws_in_view = loop->packet().draws.size();
  Camera& camera = loop->registry().get<Camera>(loop->scene().camera);
  camera.target = camera.position + (camera.position - camera.target);  // look the other way
  render(*loop, 1);
  plan = loop->plan_text();
  EXPECT_NE(plan.find("  skin_walker (system skin_meshes): off-screen"), std::string::npos) << plan;
  EXPECT_LT(loop->packet().draws.size(), draws_in_view) << "the hidden characters' draws left the packet";
}

// VIR's points per character (points/sets/point_character.h): the walking
// characters share one set made each frame; once the bystander stops, it
// gets a set of its own, made once and then kept (its generation skipped
// with the reason, its count of generations unchanged) while the walker's
// points are made again each frame; turned away from, neither is read and
// the still one's set is skipped as off-screen.
TEST_F(RenderSystemsTest, AStillCharactersPointsAreKeptWhileAnotherWalks) {
  auto loop = make_loop(1, ShadowTechnique::Vir);
  ASSERT_TRUE(loop);
  render(*loop, 1);
  std::string plan = loop->plan_text();
  EXPECT_NE(plan.find("] vir_points_dynamic (declared"), std::string::npos) << "both walk: one set\n" << plan;
  auto& playback = loop->registry().get<anim::AnimationPlayback>(loop->scene().asset);
  const scene::Asset& asset = *loop->registry().get<anim::AssetInstance>(loop->scene().asset).asset;
  std::erase_if(playback.layers, [&](const anim::ClipPlayer& layer) {
    return asset.animations[static_cast<size_t>(layer.animation)].name.starts_with("bystander/");
  });
  render(*loop, 3);  // the bystander's last moving pose is skinned, then its own set is made
  auto generations = [&](const std::string& name) {
    for (const points::NamedPointSetStats& set : loop->point_stats().dynamic_sets)
      if (set.name == name) return set.stats.generations;
    ADD_FAILURE() << "no point set " << name;
    return uint64_t{0};
  };
  const uint64_t walking = generations("dynamic"), still = generations("dynamic_bystander");
  EXPECT_GE(still, 1u);
  render(*loop, 2);
  plan = loop->plan_text();
  EXPECT_NE(plan.find("] vir_points_dynamic (declared"), std::string::npos) << plan;
  EXPECT_EQ(plan.find("] vir_points_dynamic_bystander ("), std::string::npos) << plan;
  EXPECT_NE(plan.find("  vir_points_dynamic_bystander (system shadow_points): no pose"), std::string::npos) << plan;
  EXPECT_EQ(generations("dynamic"), walking + 2);
  EXPECT_EQ(generations("dynamic_bystander"), still) << "a still character's points are kept";
  EXPECT_EQ(loop->point_stats().dynamic_sets.size(), 2u);

  Camera& camera = loop->registry().get<Camera>(loop->scene().camera);
  camera.target = camera.position + (camera.position - camera.target);  // look the other way
  render(*loop, 1);
  plan = loop->plan_text();
  EXPECT_NE(plan.find("  vir_points_dynamic_bystander (system shadow_points): off-screen"), std::string::npos) << plan;
  EXPECT_EQ(plan.find("] vir_points_dynamic"), std::string::npos) << plan;
  EXPECT_TRUE(loop->point_stats().dynamic_sets.empty()) << "no character's points are read";
}

// A still character's own set goes when the character leaves the scene (its
// GpuSkinnedInstance removed): its draws fall to the shared set and VIR's
// memory drops by what that set held.
TEST_F(RenderSystemsTest, TheSetOfACharacterThatLeftTheSceneIsDestroyed) {
  auto loop = make_loop(1, ShadowTechnique::Vir);
  ASSERT_TRUE(loop);
  render(*loop, 1);
  auto& playback = loop->registry().get<anim::AnimationPlayback>(loop->scene().asset);
  const scene::Asset& asset = *loop->registry().get<anim::AssetInstance>(loop->scene().asset).asset;
  std::erase_if(playback.layers, [&](const anim::ClipPlayer& layer) {
    return asset.animations[static_cast<size_t>(layer.animation)].name.starts_with("bystander/");
  });
  render(*loop, 3);
  auto names = [&] {
    std::vector<std::string> out;
    for (const points::NamedPointSetStats& set : loop->point_stats().dynamic_sets) out.push_back(set.name);
    return out;
  };
  ASSERT_EQ(names(), (std::vector<std::string>{"dynamic", "dynamic_bystander"}));
  const uint64_t with_own_set = loop->point_stats().memory_bytes;
  loop->registry().remove<GpuSkinnedInstance>(loop->scene().asset);
  render(*loop, 1);
  EXPECT_EQ(names(), (std::vector<std::string>{"dynamic"})) << "no character: every skinned draw in the shared set";
  EXPECT_LT(loop->point_stats().memory_bytes, with_own_set) << "the bystander's set was destroyed";
}

// The Render systems are ordered by their declared access as CPU systems
// are: one more that writes the camera depth beside depth_prepass, with no
// order between them, is reported.
TEST(RenderScheduleTest, AConflictingRenderSystemIsAScheduleError) {
  ecs::Schedule schedule;
  anim::register_animation_systems(schedule);
  register_render_systems(schedule);
  register_render_phase(schedule);
  ASSERT_TRUE(schedule.validate().empty()) << schedule.validate().front();
  schedule.add_system({.name = "my_depth_pass", .phase = ecs::Phase::Render, .reads = ecs::components<RenderContext>(),
                       .writes = ecs::components<CameraDepth>(), .serial = true,
                       .run = [](ecs::Registry&, ecs::CommandBuffer&, const ecs::FrameContext&) {}});
  const std::vector<std::string> problems = schedule.validate();
  ASSERT_FALSE(problems.empty());
  bool named = false;
  for (const std::string& p : problems)
    named = named || (p.find("'my_depth_pass'") != std::string::npos && p.find("CameraDepth") != std::string::npos);
  EXPECT_TRUE(named) << problems.front();
}

}  // namespace
}  // namespace penumbra::render
