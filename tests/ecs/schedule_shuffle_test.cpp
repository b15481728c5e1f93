// Shuffle mode permutes systems that nothing orders. A schedule whose declared
// access is complete gives bit-identical results under every permutation; this
// runs a small particle simulation under several seeds to show it, and shows
// that an undeclared dependency is caught the same way.
#include <cmath>
#include <cstring>

#include "ecs/schedule.h"
#include "ecs_test_support.h"
#include "particle_schedule.h"

namespace penumbra::ecs {
namespace {

using namespace test_support;
using namespace particles;
using ShuffleTest = EcsTest;

struct Outcome {
  std::vector<unsigned char> state;
  std::vector<std::vector<std::string>> orders;  // per frame
};

Outcome simulate(Schedule& schedule, int frames) {
  Registry registry;
  populate(registry);
  Outcome outcome;
  for (int f = 0; f < frames; ++f) {
    schedule.run(registry, {.frame_index = static_cast<uint64_t>(f), .time_s = f / 60.0, .dt_s = 1.0f / 60.0f});
    outcome.orders.push_back(schedule.last_run_order());
  }
  outcome.state = snapshot(registry);
  return outcome;
}

TEST_F(ShuffleTest, ShuffledOrdersGiveBitIdenticalResults) {
  Schedule schedule = particle_schedule();
  ASSERT_TRUE(schedule.validate().empty()) << join_lines(schedule.validate());
  Outcome reference = simulate(schedule, 40);
  ASSERT_GT(reference.state.size(), 200u) << "the simulation should have produced particles";

  int frames_reordered = 0;
  for (uint64_t seed : {1u, 2u, 3u, 42u, 1234u, 99999u}) {
    schedule.enable_shuffle(seed);
    Outcome shuffled = simulate(schedule, 40);
    EXPECT_TRUE(shuffled.state == reference.state) << "seed " << seed << " changed the registry state";
    for (size_t f = 0; f < shuffled.orders.size(); ++f) frames_reordered += shuffled.orders[f] != reference.orders[f];
  }
  EXPECT_GT(frames_reordered, 100) << "shuffle mode must actually permute unconstrained systems";
}

TEST_F(ShuffleTest, ShuffleRespectsEveryDependencyAndIsReproducible) {
  Schedule schedule = particle_schedule();
  auto position = [](const std::vector<std::string>& order, const std::string& name) {
    return std::find(order.begin(), order.end(), name) - order.begin();
  };
  schedule.enable_shuffle(7);
  Outcome first = simulate(schedule, 30);
  schedule.enable_shuffle(7);
  Outcome again = simulate(schedule, 30);
  EXPECT_EQ(first.orders, again.orders) << "the same seed gives the same orders";
  for (const std::vector<std::string>& order : first.orders) {
    EXPECT_LT(position(order, "steer"), position(order, "integrate"));
    EXPECT_LT(position(order, "pulse"), position(order, "tint"));
    EXPECT_LT(position(order, "tint"), position(order, "fade"));
    EXPECT_LT(position(order, "age"), position(order, "fade"));
    EXPECT_EQ(order.front(), "gust");
    EXPECT_EQ(order.back(), "pack");
  }
}

// The check has teeth: two systems talking through state the schedule cannot
// see (here a global) give different results once shuffled.
float g_hidden_channel = 0;
TEST_F(ShuffleTest, AnUndeclaredDependencyChangesResultsUnderShuffle) {
  Schedule schedule;
  schedule.add_system({.name = "producer", .writes = components<Pulse>(), .run = [](Registry&, CommandBuffer&,
                                                                                    const FrameContext& frame) {
                         g_hidden_channel = static_cast<float>(frame.frame_index);
                       }});
  schedule.add_system({.name = "consumer", .writes = components<Position>(), .run = [](Registry& r, CommandBuffer&,
                                                                                      const FrameContext&) {
                         r.view<Position>().each([](Position& p) { p.x = p.x * 1.5f + g_hidden_channel; });
                       }});
  ASSERT_TRUE(schedule.validate().empty()) << "the hidden channel is invisible to validate()";
  auto final_x = [&] {
    Registry registry;
    registry.add(registry.create(), Position{});
    g_hidden_channel = 0;
    for (uint64_t f = 0; f < 20; ++f) schedule.run(registry, {.frame_index = f});
    return registry.storage<Position>().components()[0].x;
  };
  const float reference = final_x();
  bool differs = false;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    schedule.enable_shuffle(seed);
    differs = differs || final_x() != reference;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace penumbra::ecs
