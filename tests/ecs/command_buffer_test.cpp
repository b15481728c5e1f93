#include "ecs/command_buffer.h"

#include "ecs/registry.h"
#include "ecs_test_support.h"

namespace penumbra::ecs {
namespace {

using namespace test_support;
using CommandBufferTest = EcsTest;

TEST_F(CommandBufferTest, NothingHappensUntilApply) {
  Registry registry;
  Entity existing = registry.create();
  registry.add(existing, Health{1});
  CommandBuffer commands;
  Entity pending = commands.create();
  commands.add(pending, Position{1, 2, 3});
  commands.remove<Health>(existing);
  commands.add(existing, Velocity{4, 5, 6});
  EXPECT_EQ(commands.size(), 4u);
  EXPECT_EQ(registry.alive_count(), 1u);
  EXPECT_TRUE(registry.has<Health>(existing));
  EXPECT_FALSE(registry.has<Velocity>(existing));

  std::vector<Entity> created = commands.apply(registry);
  ASSERT_EQ(created.size(), 1u);
  EXPECT_EQ(registry.alive_count(), 2u);
  EXPECT_EQ(registry.get<Position>(created[0]).z, 3.0f);
  EXPECT_FALSE(registry.has<Health>(existing));
  EXPECT_EQ(registry.get<Velocity>(existing).y, 5.0f);
  EXPECT_TRUE(commands.empty()) << "apply clears the buffer";
}

TEST_F(CommandBufferTest, DeferredDestroy) {
  Registry registry;
  Entity e = registry.create();
  registry.add(e, Health{1});
  CommandBuffer commands;
  commands.destroy(e);
  EXPECT_TRUE(registry.alive(e));
  commands.apply(registry);
  EXPECT_FALSE(registry.alive(e));
  EXPECT_EQ(registry.storage<Health>().size(), 0u);
}

TEST_F(CommandBufferTest, AppliesInRecordedOrder) {
  Registry registry;
  Entity e = registry.create();
  CommandBuffer commands;
  commands.add(e, Health{1});
  commands.remove<Health>(e);
  commands.add(e, Health{2});
  Entity a = commands.create();
  Entity b = commands.create();
  commands.add(b, Health{20});
  commands.add(a, Health{10});
  std::vector<Entity> created = commands.apply(registry);

  EXPECT_EQ(registry.get<Health>(e).value, 2) << "add, remove, add: the last add wins";
  ASSERT_EQ(created.size(), 2u);
  EXPECT_EQ(created[0].index(), 1u) << "entities are created in record order";
  EXPECT_EQ(created[1].index(), 2u);
  const ComponentStorage<Health>& storage = registry.storage<Health>();
  ASSERT_EQ(storage.size(), 3u);
  EXPECT_EQ(storage.entities()[1], created[1]) << "b's Health was recorded before a's";
  EXPECT_EQ(storage.entities()[2], created[0]);
  (void)a;
}

TEST_F(CommandBufferTest, PendingEntityIsUsableInLaterCommandsOfTheSameBuffer) {
  Registry registry;
  CommandBuffer commands;
  Entity pending = commands.create();
  EXPECT_TRUE(pending.is_pending());
  commands.add(pending, Position{1, 0, 0});
  commands.add(pending, Health{9});
  commands.remove<Position>(pending);
  Entity short_lived = commands.create();
  commands.add(short_lived, Health{1});
  commands.destroy(short_lived);

  EXPECT_FALSE(registry.alive(pending));
  EXPECT_MESSAGE_HAS(assert_message([&] { (void)registry.get<Health>(pending); }),
                     "get<Health>: pending entity #0 was made by CommandBuffer::create");

  std::vector<Entity> created = commands.apply(registry);
  ASSERT_EQ(created.size(), 2u);
  EXPECT_TRUE(registry.alive(created[0]));
  EXPECT_EQ(registry.get<Health>(created[0]).value, 9);
  EXPECT_FALSE(registry.has<Position>(created[0]));
  EXPECT_FALSE(registry.alive(created[1])) << "created and destroyed in the same buffer";
  EXPECT_EQ(registry.alive_count(), 1u);
}

TEST_F(CommandBufferTest, PendingIdFromAnotherBufferAsserts) {
  CommandBuffer maker("maker");
  CommandBuffer other("other");
  Entity pending = maker.create();
  std::string message = assert_message([&] { other.add(pending, Health{}); });
  EXPECT_MESSAGE_HAS(message, "CommandBuffer 'other': add<Health>(pending entity #0)");
  EXPECT_MESSAGE_HAS(message, "not made by this buffer");
}

TEST_F(CommandBufferTest, ApplyAssertsOnADeadTargetNamingBufferCommandAndEntity) {
  Registry registry;
  Entity e = registry.create();
  CommandBuffer commands("spawner");
  commands.create();
  commands.add(e, Health{});
  registry.destroy(e);
  std::string message = assert_message([&] { commands.apply(registry); });
  EXPECT_MESSAGE_HAS(message, "CommandBuffer 'spawner' command 2 of 2, add<Health>(entity #0 gen 0)");
  EXPECT_MESSAGE_HAS(message, "is stale");
}

TEST_F(CommandBufferTest, ApplyAssertsOnDuplicateAddAndMissingRemove) {
  Registry registry;
  Entity e = registry.create();
  registry.add(e, Health{});
  CommandBuffer duplicate("dup");
  duplicate.add(e, Health{});
  EXPECT_MESSAGE_HAS(assert_message([&] { duplicate.apply(registry); }), "the entity already has a Health");
  CommandBuffer missing("missing");
  missing.remove<Velocity>(e);
  EXPECT_MESSAGE_HAS(assert_message([&] { missing.apply(registry); }),
                     "CommandBuffer 'missing' command 1 of 1, remove<Velocity>(entity #0 gen 0): the entity has no Velocity");
}

TEST_F(CommandBufferTest, RecordDuringAViewThenApplyAfterIt) {
  Registry registry;
  for (int i = 0; i < 5; ++i) registry.add(registry.create(), Health{i});
  CommandBuffer commands;
  registry.view<const Health>().each([&](Entity e, const Health& h) {
    if (h.value % 2 == 0) commands.destroy(e);
    Entity child = commands.create();
    commands.add(child, Position{float(h.value), 0, 0});
  });
  commands.apply(registry);
  EXPECT_EQ(registry.storage<Health>().size(), 2u);
  EXPECT_EQ(registry.storage<Position>().size(), 5u);
}

TEST_F(CommandBufferTest, BufferIsReusableAndPendingOrdinalsRestart) {
  Registry registry;
  CommandBuffer commands;
  commands.create();
  commands.apply(registry);
  Entity again = commands.create();
  EXPECT_EQ(again, Entity::pending(0));
  commands.add(again, Health{3});
  std::vector<Entity> created = commands.apply(registry);
  ASSERT_EQ(created.size(), 1u);
  EXPECT_EQ(registry.get<Health>(created[0]).value, 3);
}

}  // namespace
}  // namespace penumbra::ecs
