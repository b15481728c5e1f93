#include "ecs/entity.h"

#include "ecs/registry.h"
#include "ecs_test_support.h"

namespace penumbra::ecs {
namespace {

using namespace test_support;
using EntityTest = EcsTest;

TEST_F(EntityTest, PacksIndexAndGenerationIntoThirtyTwoBits) {
  static_assert(sizeof(Entity) == 4);
  Entity e = Entity::from_parts(5, 3);
  EXPECT_EQ(e.index(), 5u);
  EXPECT_EQ(e.generation(), 3u);
  EXPECT_FALSE(e.is_null());
  EXPECT_FALSE(e.is_pending());
  EXPECT_TRUE(Entity{}.is_null());
  EXPECT_FALSE(Entity{}.is_pending());
  EXPECT_TRUE(Entity::pending(0).is_pending());
  EXPECT_EQ(to_string(e), "entity #5 gen 3");
  EXPECT_EQ(to_string(Entity::pending(2)), "pending entity #2");
  EXPECT_EQ(to_string(kNullEntity), "null entity");
}

TEST_F(EntityTest, CreateGivesDistinctAliveIds) {
  Registry registry;
  Entity a = registry.create();
  Entity b = registry.create();
  EXPECT_NE(a, b);
  EXPECT_TRUE(registry.alive(a));
  EXPECT_TRUE(registry.alive(b));
  EXPECT_EQ(registry.alive_count(), 2u);
  EXPECT_FALSE(registry.alive(kNullEntity));
}

TEST_F(EntityTest, SlotReuseIncrementsGenerationAndLeavesOldIdStale) {
  Registry registry;
  Entity first = registry.create();
  registry.destroy(first);
  EXPECT_FALSE(registry.alive(first));
  Entity second = registry.create();
  EXPECT_EQ(second.index(), first.index()) << "the freed slot is reused";
  EXPECT_EQ(second.generation(), first.generation() + 1);
  EXPECT_TRUE(registry.alive(second));
  EXPECT_FALSE(registry.alive(first)) << "the stale id must not alias the slot's new occupant";
}

TEST_F(EntityTest, StaleIdAssertsOnUseNamingEntityAndComponent) {
  Registry registry;
  Entity stale = registry.create();
  registry.add(stale, Velocity{});
  registry.destroy(stale);
  Entity reused = registry.create();
  registry.add(reused, Velocity{1, 2, 3});

  std::string get = assert_message([&] { (void)registry.get<Velocity>(stale); });
  EXPECT_MESSAGE_HAS(get, "get<Velocity>");
  EXPECT_MESSAGE_HAS(get, "entity #0 gen 0 is stale");
  EXPECT_MESSAGE_HAS(get, "now holds entity #0 gen 1");
  EXPECT_MESSAGE_HAS(assert_message([&] { registry.add(stale, Health{}); }), "add<Health>: entity #0 gen 0 is stale");
  EXPECT_MESSAGE_HAS(assert_message([&] { registry.remove<Velocity>(stale); }),
                     "remove<Velocity>: entity #0 gen 0 is stale");
  EXPECT_MESSAGE_HAS(assert_message([&] { registry.destroy(stale); }), "destroy: entity #0 gen 0 is stale");
  EXPECT_EQ(registry.get<Velocity>(reused).y, 2.0f) << "the new occupant is untouched";
}

TEST_F(EntityTest, NullNeverCreatedAndPendingIdsAreRejected) {
  Registry registry;
  EXPECT_MESSAGE_HAS(assert_message([&] { (void)registry.get<Health>(kNullEntity); }), "null entity");
  EXPECT_MESSAGE_HAS(assert_message([&] { (void)registry.get<Health>(Entity::from_parts(7, 0)); }),
                     "entity #7 gen 0 was never created by this registry");
  EXPECT_MESSAGE_HAS(assert_message([&] { registry.add(Entity::pending(0), Health{}); }),
                     "exists only once that buffer is applied");
}

TEST_F(EntityTest, DestroyedEntitysComponentsDoNotPassToTheSlotsNextOccupant) {
  Registry registry;
  Entity e = registry.create();
  registry.add(e, Health{5});
  registry.destroy(e);
  Entity next = registry.create();
  ASSERT_EQ(next.index(), e.index());
  EXPECT_FALSE(registry.has<Health>(next));
  EXPECT_EQ(registry.storage<Health>().size(), 0u);
}

TEST_F(EntityTest, SlotIsRetiredRatherThanWrappingItsGeneration) {
  Registry registry;
  Entity first_life = registry.create();
  Entity e = first_life;
  for (uint32_t generation = 0; generation < Entity::kMaxGeneration; ++generation) {
    ASSERT_EQ(e.index(), 0u);
    ASSERT_EQ(e.generation(), generation);
    registry.destroy(e);
    e = registry.create();
  }
  ASSERT_EQ(e.generation(), Entity::kMaxGeneration);
  registry.destroy(e);
  Entity after = registry.create();
  EXPECT_EQ(after.index(), 1u) << "slot 0 used every generation and must not come back at generation 0";
  EXPECT_FALSE(registry.alive(first_life));
  EXPECT_MESSAGE_HAS(registry.explain(e), "slot 0 is retired");
}

}  // namespace
}  // namespace penumbra::ecs
