#include "ecs/component_storage.h"

#include "ecs/registry.h"
#include "ecs_test_support.h"

namespace penumbra::ecs {
namespace {

using namespace test_support;
using StorageTest = EcsTest;

std::vector<Entity> make_entities_with_health(Registry& registry, int count) {
  std::vector<Entity> entities;
  for (int i = 0; i < count; ++i) {
    entities.push_back(registry.create());
    registry.add(entities.back(), Health{i});
  }
  return entities;
}

TEST_F(StorageTest, ComponentsAreDenseAndParallelToTheirEntities) {
  Registry registry;
  std::vector<Entity> entities = make_entities_with_health(registry, 100);
  const ComponentStorage<Health>& storage = registry.storage<Health>();
  ASSERT_EQ(storage.size(), 100u);
  ASSERT_EQ(storage.components().size(), 100u);
  for (uint32_t i = 0; i < storage.size(); ++i) {
    EXPECT_EQ(storage.entities()[i], entities[i]);
    EXPECT_EQ(&storage.components()[i], &registry.get<Health>(entities[i])) << "component " << i << " lives in the dense array";
    EXPECT_EQ(storage.components()[i].value, static_cast<int>(i));
  }
}

// After churn the Position array is in another order than Health's; align
// puts it back in Health's order without changing a value, and keeps
// entities Health lacks after the rest.
TEST_F(StorageTest, AlignPutsAStorageInAnothersOrderKeepingEveryValue) {
  Registry registry;
  std::vector<Entity> entities = make_entities_with_health(registry, 50);
  for (int k = 0; k < 50; ++k) {
    const int i = (k * 17) % 50;  // 17 is coprime with 50: every entity once, scrambled
    registry.add(entities[i], Position{static_cast<float>(i), 0, 0});
  }
  const Entity no_health = registry.create();
  registry.add(no_health, Position{-1, 0, 0});
  registry.remove<Health>(entities[7]);
  registry.align<Position, Health>();
  const ComponentStorage<Position>& positions = registry.storage<Position>();
  const ComponentStorage<Health>& health = registry.storage<Health>();
  ASSERT_EQ(positions.size(), 51u);
  for (uint32_t i = 0; i < health.size(); ++i) EXPECT_EQ(positions.entities()[i], health.entities()[i]) << i;
  EXPECT_EQ(positions.entities()[49], entities[7]) << "the entities Health lacks come after, in their old order";
  EXPECT_EQ(positions.entities()[50], no_health);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(registry.get<Position>(entities[i]).x, static_cast<float>(i)) << i;
  EXPECT_EQ(registry.get<Position>(no_health).x, -1.0f);
  for (uint32_t i = 0; i < positions.size(); ++i) EXPECT_EQ(positions.index_of(positions.entities()[i]), i);
}

TEST_F(StorageTest, AligningWhileAViewIteratesAsserts) {
  Registry registry;
  std::vector<Entity> entities = make_entities_with_health(registry, 3);
  for (Entity e : entities) registry.add(e, Position{});
  const std::string message = assert_message([&] {
    registry.view<const Health>().each([&](const Health&) { registry.align<Position, Health>(); });
  });
  EXPECT_MESSAGE_HAS(message, "align<");
}

TEST_F(StorageTest, SwapRemoveKeepsEveryOtherEntitysComponent) {
  Registry registry;
  std::vector<Entity> entities = make_entities_with_health(registry, 10);
  registry.remove<Health>(entities[3]);  // middle: the last one moves into the hole
  const ComponentStorage<Health>& storage = registry.storage<Health>();
  EXPECT_EQ(storage.entities()[3], entities[9]);
  registry.remove<Health>(entities[0]);  // first
  registry.remove<Health>(entities[8]);  // currently last
  ASSERT_EQ(storage.size(), 7u);
  for (int i = 0; i < 10; ++i) {
    bool removed = i == 3 || i == 0 || i == 8;
    ASSERT_EQ(registry.has<Health>(entities[i]), !removed) << "entity " << i;
    if (!removed) {
      EXPECT_EQ(registry.get<Health>(entities[i]).value, i) << "entity " << i;
    }
  }
  for (uint32_t pos = 0; pos < storage.size(); ++pos)
    EXPECT_EQ(storage.index_of(storage.entities()[pos]), pos) << "sparse index and dense arrays agree";
}

// The documented reference semantics: a component reference survives changes
// to other types, but a removal of the same type may move it.
TEST_F(StorageTest, ReferencesMoveOnlyWithChangesToTheirOwnType) {
  Registry registry;
  std::vector<Entity> entities = make_entities_with_health(registry, 4);
  const Health* last = &registry.get<Health>(entities[3]);
  for (Entity e : entities) registry.add(e, Position{1, 2, 3});
  registry.remove<Position>(entities[0]);
  EXPECT_EQ(last, &registry.get<Health>(entities[3])) << "other component types never move a Health";

  registry.remove<Health>(entities[0]);
  const Health* moved = &registry.get<Health>(entities[3]);
  EXPECT_NE(moved, last) << "swap-remove moved the last Health into the hole";
  EXPECT_EQ(moved, &registry.storage<Health>().components()[0]);
  EXPECT_EQ(moved->value, 3);
}

TEST_F(StorageTest, StaleIdDoesNotFindTheSlotsNewOccupant) {
  Registry registry;
  Entity old_id = registry.create();
  registry.destroy(old_id);
  Entity new_id = registry.create();
  registry.add(new_id, Health{7});
  const ComponentStorage<Health>& storage = registry.storage<Health>();
  EXPECT_TRUE(storage.contains(new_id));
  EXPECT_FALSE(storage.contains(old_id)) << "lookup compares the full id, generation included";
  EXPECT_EQ(storage.find(old_id), nullptr);
}

TEST_F(StorageTest, SparseIndexCoversFarApartEntities) {
  Registry registry;
  std::vector<Entity> entities;
  for (int i = 0; i < 20000; ++i) entities.push_back(registry.create());
  registry.add(entities[19999], Health{1});
  registry.add(entities[5], Health{2});
  EXPECT_EQ(registry.get<Health>(entities[19999]).value, 1);
  EXPECT_EQ(registry.get<Health>(entities[5]).value, 2);
  EXPECT_FALSE(registry.has<Health>(entities[10000]));
  EXPECT_EQ(registry.storage<Health>().size(), 2u);
}

TEST_F(StorageTest, DuplicateAddAndMissingComponentAssert) {
  Registry registry;
  Entity e = registry.create();
  registry.add(e, Health{1});
  EXPECT_MESSAGE_HAS(assert_message([&] { registry.add(e, Health{2}); }),
                     "add<Health>: entity #0 gen 0 already has a Health");
  EXPECT_MESSAGE_HAS(assert_message([&] { registry.remove<Velocity>(e); }),
                     "remove<Velocity>: entity #0 gen 0 has no Velocity");
  EXPECT_MESSAGE_HAS(assert_message([&] { (void)registry.get<Velocity>(e); }),
                     "get<Velocity>: entity #0 gen 0 has no Velocity");
  EXPECT_EQ(registry.try_get<Velocity>(e), nullptr);
  registry.add_or_replace(e, Health{3});
  EXPECT_EQ(registry.get<Health>(e).value, 3);
}

TEST_F(StorageTest, ComponentNamesComeFromTheType) {
  EXPECT_EQ(component_info<Health>().name, "Health");
  EXPECT_EQ(component_info<const Velocity>().name, "Velocity");
  EXPECT_EQ(component_info<const Velocity>().id, component_info<Velocity>().id);
  EXPECT_NE(component_info<Health>().id, component_info<Velocity>().id);
  EXPECT_EQ((components<Health, Velocity>().names()), "Health, Velocity");
  EXPECT_EQ(ComponentSet{}.names(), "-");
}

}  // namespace
}  // namespace penumbra::ecs
