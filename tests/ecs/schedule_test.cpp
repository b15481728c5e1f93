#include "ecs/schedule.h"

#include "ecs_test_support.h"

namespace penumbra::ecs {
namespace {

using namespace test_support;
using ScheduleTest = EcsTest;

struct InputState {
  float steer = 0;
};
struct Transform {
  float x = 0;
};
struct Spin {
  float angle = 0;
};
struct WorldMatrix {
  float m = 0;
};
struct DrawList {
  int count = 0;
};

std::vector<std::string>& trace() {
  static std::vector<std::string> names;
  return names;
}

// One function serves every traced system: the registry knows which one runs.
void record_name(Registry& registry, CommandBuffer&, const FrameContext&) {
  trace().emplace_back(registry.running_system()->name);
}

SystemDesc traced(std::string name, Phase phase, ComponentSet reads = {}, ComponentSet writes = {},
                  std::vector<std::string> after = {}) {
  return {.name = std::move(name), .phase = phase, .reads = std::move(reads), .writes = std::move(writes),
          .after = std::move(after), .run = &record_name};
}

std::vector<std::string> run_once(Schedule& schedule) {
  Registry registry;
  trace().clear();
  schedule.run(registry, {});
  return trace();
}

using Names = std::vector<std::string>;

TEST_F(ScheduleTest, PhasesRunInPhaseOrderWhateverTheDeclarationOrder) {
  Schedule schedule;
  schedule.add_system(traced("draw", Phase::Render));
  schedule.add_system(traced("pack", Phase::Extract));
  schedule.add_system(traced("sample_lights", Phase::LightSampling));
  schedule.add_system(traced("poll", Phase::Input));
  schedule.add_system(traced("world", Phase::Hierarchy));
  schedule.add_system(traced("clips", Phase::Animate));
  schedule.add_system(traced("move", Phase::Simulate));
  Names expected{"poll", "move", "clips", "world", "sample_lights", "pack", "draw"};
  EXPECT_EQ(schedule.execution_order(), expected);
  EXPECT_EQ(run_once(schedule), expected);
}

TEST_F(ScheduleTest, DeclarationOrderBreaksTiesBetweenIndependentSystems) {
  Schedule schedule;
  for (const char* name : {"c", "a", "b"}) schedule.add_system(traced(name, Phase::Simulate));
  EXPECT_EQ(run_once(schedule), (Names{"c", "a", "b"}));
  ASSERT_EQ(schedule.plan().phases.size(), 1u);
  EXPECT_EQ(schedule.plan().phases[0].stages.size(), 1u) << "independent systems share one stage";
}

TEST_F(ScheduleTest, AfterAndBeforeConstraintsOverrideDeclarationOrder) {
  Schedule schedule;
  schedule.add_system(traced("late", Phase::Simulate, {}, {}, {"middle"}));
  schedule.add_system(traced("middle", Phase::Simulate));
  SystemDesc early = traced("early", Phase::Simulate);
  early.before = {"middle"};
  schedule.add_system(early);
  schedule.add_system(traced("input_side", Phase::Simulate, {}, {}, {"poll"}));  // earlier phase: already true
  schedule.add_system(traced("poll", Phase::Input));
  EXPECT_TRUE(schedule.validate().empty()) << join_lines(schedule.validate());
  // Stage by stage, each in declaration order: early and input_side wait for
  // nothing (stage 0), middle waits for early (1), late for middle (2).
  EXPECT_EQ(run_once(schedule), (Names{"poll", "early", "input_side", "middle", "late"}));
}

TEST_F(ScheduleTest, AccessOrdersDependenciesAlongDeclaredOrder) {
  Schedule schedule;
  schedule.add_system(traced("write_velocity", Phase::Simulate, {}, components<Velocity>()));
  schedule.add_system(traced("unrelated_step", Phase::Simulate, {}, components<Spin>(), {"write_velocity"}));
  schedule.add_system(traced("read_velocity", Phase::Simulate, components<Velocity>(), components<Transform>(),
                             {"unrelated_step"}));
  ASSERT_TRUE(schedule.validate().empty()) << join_lines(schedule.validate());
  const SchedulePlan& plan = schedule.plan();
  // read_velocity declared only "after unrelated_step"; its data dependency
  // on write_velocity comes from access, through the transitive order.
  const std::vector<Dependency>& deps = plan.dependencies[2];
  ASSERT_EQ(deps.size(), 2u);
  EXPECT_EQ(deps[0].on, 0u);
  EXPECT_FALSE(deps[0].declared);
  ASSERT_EQ(deps[0].data.size(), 1u);
  EXPECT_EQ(deps[0].data[0].name, "Velocity");
  EXPECT_EQ(deps[1].on, 1u);
  EXPECT_TRUE(deps[1].declared);
  EXPECT_TRUE(deps[1].data.empty());
  EXPECT_EQ(plan.stage[2], 2u);

  // Write after read is a dependency too.
  Schedule war;
  war.add_system(traced("reader", Phase::Simulate, components<Velocity>()));
  war.add_system(traced("writer", Phase::Simulate, {}, components<Velocity>(), {"reader"}));
  ASSERT_EQ(war.plan().dependencies[1].size(), 1u);
  EXPECT_EQ(war.plan().dependencies[1][0].data[0].name, "Velocity");
}

TEST_F(ScheduleTest, UnorderedConflictIsReportedNamingBothSystemsAndTheComponent) {
  Schedule schedule;
  schedule.add_system(traced("move", Phase::Simulate, components<Velocity>(), components<Transform>()));
  schedule.add_system(traced("follow", Phase::Simulate, components<Transform>(), components<Velocity>()));
  std::vector<std::string> problems = schedule.validate();
  ASSERT_EQ(problems.size(), 1u) << join_lines(problems);
  EXPECT_EQ(problems[0],
            "phase Simulate: 'move' and 'follow' conflict on Transform (written by 'move', read by 'follow'), "
            "Velocity (read by 'move', written by 'follow') with no order between them; "
            "add .after = {\"move\"} to 'follow' or .after = {\"follow\"} to 'move'");
  EXPECT_NE(schedule.describe().find("depends on: move (UNORDERED CONFLICT on Transform, Velocity)"), std::string::npos)
      << schedule.describe();
  EXPECT_EQ(run_once(schedule), (Names{"move", "follow"})) << "a conflict still runs, in declaration order";
}

TEST_F(ScheduleTest, OnlyUnorderedWritesInTheSamePhaseConflict) {
  Schedule schedule;
  schedule.add_system(traced("read_a", Phase::Simulate, components<Transform>()));
  schedule.add_system(traced("read_b", Phase::Simulate, components<Transform>()));  // read/read: fine
  schedule.add_system(traced("write_a", Phase::Hierarchy, {}, components<Transform>()));  // other phase: fine
  schedule.add_system(traced("write_b", Phase::Animate, {}, components<Spin>()));
  schedule.add_system(traced("write_c", Phase::Animate, {}, components<Spin>(), {"write_b"}));  // ordered: fine
  EXPECT_TRUE(schedule.validate().empty()) << join_lines(schedule.validate());

  schedule.add_system(traced("write_d", Phase::Animate, {}, components<Spin>()));
  std::vector<std::string> problems = schedule.validate();
  ASSERT_EQ(problems.size(), 2u) << join_lines(problems);
  EXPECT_EQ(problems[0].rfind("phase Animate: 'write_b' and 'write_d' conflict on Spin (written by both)", 0), 0u)
      << problems[0];
  EXPECT_EQ(problems[1].rfind("phase Animate: 'write_c' and 'write_d' conflict on Spin (written by both)", 0), 0u)
      << problems[1];
}

TEST_F(ScheduleTest, CycleInConstraintsIsReportedAndRunRefuses) {
  Schedule schedule;
  schedule.add_system(traced("a", Phase::Simulate, {}, {}, {"c"}));
  schedule.add_system(traced("b", Phase::Simulate, {}, {}, {"a"}));
  schedule.add_system(traced("c", Phase::Simulate, {}, {}, {"b"}));
  schedule.add_system(traced("free", Phase::Simulate));
  std::vector<std::string> problems = schedule.validate();
  ASSERT_EQ(problems.size(), 1u) << join_lines(problems);
  EXPECT_EQ(problems[0], "phase Simulate: after/before constraints form a cycle: 'a' -> 'b' -> 'c' -> 'a'");
  Registry registry;
  EXPECT_MESSAGE_HAS(assert_message([&] { schedule.run(registry, {}); }), "the schedule cannot be ordered");
}

TEST_F(ScheduleTest, UnknownNamesAndConstraintsAgainstPhaseOrderAreReported) {
  Schedule schedule;
  schedule.add_system(traced("move", Phase::Simulate, {}, {}, {"mispelled", "draw"}));
  schedule.add_system(traced("draw", Phase::Render));
  SystemDesc self = traced("self", Phase::Render, {}, {}, {"self"});
  schedule.add_system(self);
  std::vector<std::string> problems = schedule.validate();
  ASSERT_EQ(problems.size(), 3u) << join_lines(problems);
  EXPECT_EQ(problems[0], "phase Simulate: 'move' is declared after 'mispelled', which is not a system in this schedule");
  EXPECT_EQ(problems[1], "phase Simulate: 'move' is declared after 'draw', which runs in the later phase Render");
  EXPECT_EQ(problems[2], "phase Render: 'self' is declared after itself");
}

TEST_F(ScheduleTest, StagesAreBatchesOfMutuallyIndependentSystems) {
  Schedule schedule;
  schedule.add_system(traced("steer", Phase::Simulate, components<InputState>(), components<Velocity>()));
  schedule.add_system(traced("spin", Phase::Simulate, {}, components<Spin>()));
  schedule.add_system(traced("integrate", Phase::Simulate, components<Velocity>(), components<Transform>(), {"steer"}));
  schedule.add_system(traced("count", Phase::Simulate, components<Spin, Transform>(), components<DrawList>(),
                             {"spin", "integrate"}));
  ASSERT_TRUE(schedule.validate().empty()) << join_lines(schedule.validate());
  const PhasePlan& phase = schedule.plan().phases.at(0);
  ASSERT_EQ(phase.stages.size(), 3u);
  EXPECT_EQ(phase.stages[0], (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(phase.stages[1], (std::vector<uint32_t>{2}));
  EXPECT_EQ(phase.stages[2], (std::vector<uint32_t>{3}));
}

TEST_F(ScheduleTest, DescribePrintsTheResolvedScheduleAsStableText) {
  Schedule schedule;
  schedule.add_system(traced("read_input", Phase::Input, {}, components<InputState>()));
  schedule.add_system(traced("integrate", Phase::Simulate, components<Velocity>(), components<Transform>(), {"steer"}));
  schedule.add_system(traced("steer", Phase::Simulate, components<InputState>(), components<Velocity>()));
  schedule.add_system(traced("spin", Phase::Simulate, {}, components<Spin>()));
  schedule.add_system(traced("world_matrices", Phase::Hierarchy, components<Transform, Spin>(), components<WorldMatrix>()));
  schedule.add_system(traced("extract_draws", Phase::Extract, components<WorldMatrix>(), components<DrawList>()));
  const char* expected = R"(schedule: 6 systems in 4 phases
phase Input
  stages: [read_input]
  1. read_input (stage 0)
       reads:      -
       writes:     InputState
       depends on: -
phase Simulate
  stages: [steer, spin] [integrate]
  2. steer (stage 0)
       reads:      InputState
       writes:     Velocity
       depends on: -
  3. spin (stage 0)
       reads:      -
       writes:     Spin
       depends on: -
  4. integrate (stage 1)
       reads:      Velocity
       writes:     Transform
       depends on: steer (declared; Velocity)
phase Hierarchy
  stages: [world_matrices]
  5. world_matrices (stage 0)
       reads:      Transform, Spin
       writes:     WorldMatrix
       depends on: -
phase Extract
  stages: [extract_draws]
  6. extract_draws (stage 0)
       reads:      WorldMatrix
       writes:     DrawList
       depends on: -
)";
  EXPECT_EQ(schedule.describe(), expected);
  EXPECT_EQ(run_once(schedule), (Names{"read_input", "steer", "spin", "integrate", "world_matrices", "extract_draws"}));
}

// --- running ---------------------------------------------------------------------

void spawn_one(Registry&, CommandBuffer& commands, const FrameContext&) {
  Entity e = commands.create();
  commands.add(e, Transform{1});
}
int g_seen_in_simulate = -1;
int g_seen_in_hierarchy = -1;
void count_in_simulate(Registry& registry, CommandBuffer&, const FrameContext&) {
  g_seen_in_simulate = static_cast<int>(registry.view<const Transform>().size_hint());
}
void count_in_hierarchy(Registry& registry, CommandBuffer&, const FrameContext&) {
  g_seen_in_hierarchy = static_cast<int>(registry.view<const Transform>().size_hint());
}

TEST_F(ScheduleTest, CommandBuffersApplyAtThePhaseBoundary) {
  Schedule schedule;
  schedule.add_system({.name = "spawn", .phase = Phase::Simulate, .writes = components<Transform>(), .run = &spawn_one});
  schedule.add_system({.name = "count_same_phase", .phase = Phase::Simulate, .reads = components<Transform>(),
                       .after = {"spawn"}, .run = &count_in_simulate});
  schedule.add_system({.name = "count_next_phase", .phase = Phase::Hierarchy, .reads = components<Transform>(),
                       .run = &count_in_hierarchy});
  ASSERT_TRUE(schedule.validate().empty()) << join_lines(schedule.validate());
  Registry registry;
  schedule.run(registry, {});
  EXPECT_EQ(g_seen_in_simulate, 0) << "the spawn is deferred to the end of its phase";
  EXPECT_EQ(g_seen_in_hierarchy, 1);
  schedule.run(registry, {});
  EXPECT_EQ(g_seen_in_simulate, 1);
  EXPECT_EQ(registry.alive_count(), 2u);
}

float g_dt_seen = 0;
TEST_F(ScheduleTest, SystemsReceiveTheFrameContext) {
  Schedule schedule;
  schedule.add_system({.name = "dt", .run = [](Registry&, CommandBuffer&, const FrameContext& frame) {
                         g_dt_seen = frame.dt_s * static_cast<float>(frame.frame_index);
                       }});
  Registry registry;
  schedule.run(registry, {.frame_index = 3, .time_s = 1.0, .dt_s = 0.5f});
  EXPECT_EQ(g_dt_seen, 1.5f);
}

TEST_F(ScheduleTest, SystemsMayOnlyTouchWhatTheyDeclare) {
  Registry registry;
  registry.add(registry.create(), Velocity{});
  auto run_single = [&](SystemFn fn) {
    Schedule schedule;
    schedule.add_system({.name = "sneaky", .reads = components<Velocity>(), .run = fn});
    return assert_message([&] { schedule.run(registry, {}); });
  };
  std::string write_to_read = run_single([](Registry& r, CommandBuffer&, const FrameContext&) {
    r.view<Velocity>().each([](Velocity& v) { v.x = 1; });
  });
  EXPECT_MESSAGE_HAS(write_to_read, "system 'sneaky': view<Velocity> writes Velocity, which the system declares "
                                    "read-only; use view<const Velocity> or add it to .writes");
  std::string undeclared = run_single([](Registry& r, CommandBuffer&, const FrameContext&) {
    r.view<const Velocity, const Transform>().each([](const Velocity&, const Transform&) {});
  });
  EXPECT_MESSAGE_HAS(undeclared, "system 'sneaky': view<Transform> touches Transform, which the system does not declare");
  std::string get_mutable = run_single([](Registry& r, CommandBuffer&, const FrameContext&) {
    Entity e = r.storage<Velocity>().entities()[0];
    (void)r.get<Velocity>(e);
  });
  EXPECT_MESSAGE_HAS(get_mutable, "use get<const Velocity>");
  std::string direct = run_single([](Registry& r, CommandBuffer&, const FrameContext&) { r.create(); });
  EXPECT_MESSAGE_HAS(direct, "create() during system 'sneaky': structural changes in a phase go through the "
                             "system's CommandBuffer");
  EXPECT_EQ(registry.running_system(), nullptr) << "uninstalled even when the system unwinds";
  EXPECT_TRUE(run_single([](Registry& r, CommandBuffer&, const FrameContext&) {
                Entity e = r.storage<Velocity>().entities()[0];
                (void)r.get<const Velocity>(e);
              }).empty());
}

TEST_F(ScheduleTest, RegistrationMistakesAssert) {
  Schedule schedule;
  schedule.add_system(traced("one", Phase::Simulate));
  EXPECT_MESSAGE_HAS(assert_message([&] { schedule.add_system(traced("one", Phase::Render)); }),
                     "a system named 'one' already exists");
  EXPECT_MESSAGE_HAS(assert_message([&] { schedule.add_system({.name = "no_fn"}); }), "'no_fn'): no .run function");
}

}  // namespace
}  // namespace penumbra::ecs
