// Schedule::set_threads: a stage's parallel systems run at the same time on
// oneTBB, serial systems after them on the caller's thread in declaration
// order, and the results are the same bytes at every thread count.
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "ecs/schedule.h"
#include "ecs_test_support.h"
#include "particle_schedule.h"

namespace penumbra::ecs {
namespace {

using namespace test_support;
using ParallelScheduleTest = EcsTest;

std::vector<unsigned char> simulate(Schedule& schedule, int frames) {
  Registry registry;
  particles::populate(registry);
  for (int f = 0; f < frames; ++f)
    schedule.run(registry, {.frame_index = static_cast<uint64_t>(f), .time_s = f / 60.0, .dt_s = 1.0f / 60.0f});
  return particles::snapshot(registry);
}

TEST_F(ParallelScheduleTest, ResultsAreTheSameBytesAtEveryThreadCountAndShuffle) {
  Schedule schedule = particles::particle_schedule();
  ASSERT_TRUE(schedule.validate().empty()) << join_lines(schedule.validate());
  const std::vector<unsigned char> reference = simulate(schedule, 40);
  ASSERT_GT(reference.size(), 200u);
  for (uint32_t threads : {2u, 8u}) {
    schedule.set_threads(threads);
    EXPECT_TRUE(simulate(schedule, 40) == reference) << threads << " threads changed the registry";
    schedule.enable_shuffle(threads);
    EXPECT_TRUE(simulate(schedule, 40) == reference) << threads << " threads, shuffled, changed the registry";
    schedule.disable_shuffle();
  }
}

// Two systems of one stage meet: each waits (up to 20 s) for the other to
// have started. Run one after the other, the first would wait in vain.
std::atomic<int> g_arrived{0};
bool meet_the_other() {
  ++g_arrived;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (g_arrived.load() < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
  return g_arrived.load() >= 2;
}
std::atomic<int> g_met{0};
void meeting_a(Registry& r, CommandBuffer&, const FrameContext&) {
  g_met += meet_the_other();
  r.view<Position>().each([](Position& p) { p.x += 1; });
}
void meeting_b(Registry& r, CommandBuffer&, const FrameContext&) {
  g_met += meet_the_other();
  r.view<Velocity>().each([](Velocity& v) { v.x += 1; });
}

TEST_F(ParallelScheduleTest, SystemsOfOneStageRunAtTheSameTime) {
  Schedule schedule;
  schedule.add_system({.name = "a", .writes = components<Position>(), .run = &meeting_a});
  schedule.add_system({.name = "b", .writes = components<Velocity>(), .run = &meeting_b});
  ASSERT_EQ(schedule.plan().phases.at(0).stages.size(), 1u);
  schedule.set_threads(2);
  Registry registry;
  const Entity e = registry.create();
  registry.add(e, Position{});
  registry.add(e, Velocity{});
  g_arrived = 0;
  g_met = 0;
  schedule.run(registry, {});
  EXPECT_EQ(g_met.load(), 2) << "the two systems did not overlap on two threads";
  EXPECT_EQ(registry.get<Position>(e).x, 1.0f);
  EXPECT_EQ(registry.get<Velocity>(e).x, 1.0f);
}

// What each system saw: its thread, and how many systems ran beside it.
std::mutex g_log_mutex;
std::vector<std::string> g_log;
std::atomic<int> g_running{0};
std::atomic<int> g_most_running{0};
std::thread::id g_caller;
template <int N>
void logged(Registry& r, CommandBuffer&, const FrameContext&) {
  const int now = ++g_running;
  for (int seen = g_most_running.load(); now > seen && !g_most_running.compare_exchange_weak(seen, now);) {}
  std::this_thread::sleep_for(std::chrono::milliseconds(5));  // long enough for a second worker to join
  r.view<const Position>().each([](const Position&) {});
  --g_running;
  const SystemAccess* self = r.running_system();
  std::lock_guard lock(g_log_mutex);
  g_log.push_back(std::string(self ? self->name : "?") + (std::this_thread::get_id() == g_caller ? "@caller" : ""));
}

TEST_F(ParallelScheduleTest, SerialSystemsRunAloneOnTheCallersThreadInDeclarationOrder) {
  Schedule schedule;
  // One stage: three parallel readers and three serial ones declared between them.
  schedule.add_system({.name = "serial_1", .reads = components<Position>(), .serial = true, .run = &logged<0>});
  schedule.add_system({.name = "p1", .reads = components<Position>(), .run = &logged<1>});
  schedule.add_system({.name = "serial_2", .reads = components<Position>(), .serial = true, .run = &logged<2>});
  schedule.add_system({.name = "p2", .reads = components<Position>(), .run = &logged<3>});
  schedule.add_system({.name = "p3", .reads = components<Position>(), .run = &logged<4>});
  schedule.add_system({.name = "serial_3", .reads = components<Position>(), .serial = true, .run = &logged<5>});
  std::vector<std::string> hooked;
  schedule.set_serial_hook([&](const SystemDesc& s, bool entering) { hooked.push_back((entering ? "+" : "-") + s.name); });
  EXPECT_EQ(schedule.execution_order(),
            (std::vector<std::string>{"p1", "p2", "p3", "serial_1", "serial_2", "serial_3"}));
  EXPECT_NE(schedule.describe().find("serial_2 (stage 0, serial)"), std::string::npos) << schedule.describe();
  schedule.set_threads(4);
  Registry registry;
  registry.add(registry.create(), Position{});
  g_caller = std::this_thread::get_id();
  g_log.clear();
  g_most_running = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    schedule.enable_shuffle(seed);
    schedule.run(registry, {});
  }
  ASSERT_EQ(g_log.size(), 24u);
  for (size_t frame = 0; frame < 4; ++frame) {
    const std::vector<std::string> tail(g_log.begin() + frame * 6 + 3, g_log.begin() + frame * 6 + 6);
    EXPECT_EQ(tail, (std::vector<std::string>{"serial_1@caller", "serial_2@caller", "serial_3@caller"}))
        << "frame " << frame;
  }
  EXPECT_GE(g_most_running.load(), 2) << "the parallel systems never overlapped";
  EXPECT_EQ(hooked.size(), 24u);
  EXPECT_EQ(hooked.front(), "+serial_1");
  EXPECT_EQ(hooked[1], "-serial_1");
}

void touches_undeclared(Registry& r, CommandBuffer&, const FrameContext&) {
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  r.view<Velocity>().each([](Velocity& v) { v.x = 1; });
}
void declared_only(Registry& r, CommandBuffer&, const FrameContext&) {
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  r.view<const Position>().each([](const Position&) {});
}

// Each worker thread checks its own system's declaration.
TEST_F(ParallelScheduleTest, AnUndeclaredAccessOnAWorkerThreadNamesItsSystem) {
  Schedule schedule;
  for (int i = 0; i < 6; ++i)
    schedule.add_system({.name = "fine_" + std::to_string(i), .reads = components<Position>(), .run = &declared_only});
  schedule.add_system({.name = "sloppy", .writes = components<Health>(), .run = &touches_undeclared});
  schedule.set_threads(4);
  Registry registry;
  const Entity e = registry.create();
  registry.add(e, Position{});
  registry.add(e, Velocity{});
  try {
    schedule.run(registry, {});
    ADD_FAILURE() << "the undeclared write went unnoticed";
  } catch (const AssertionFailure& failure) {
    EXPECT_MESSAGE_HAS(std::string(failure.what()), "system 'sloppy'");
    EXPECT_MESSAGE_HAS(std::string(failure.what()), "Velocity");
  }
  EXPECT_EQ(registry.running_system(), nullptr);
  registry.add(e, Health{});  // no system is left installed on any thread
}

}  // namespace
}  // namespace penumbra::ecs
