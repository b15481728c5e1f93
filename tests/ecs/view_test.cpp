#include "ecs/view.h"

#include <type_traits>

#include "ecs/registry.h"
#include "ecs_test_support.h"

namespace penumbra::ecs {
namespace {

using namespace test_support;
using ViewTest = EcsTest;

// Ten entities: all have Position, even ones Velocity, multiples of three Health.
std::vector<Entity> populate(Registry& registry) {
  std::vector<Entity> entities;
  for (int i = 0; i < 10; ++i) {
    Entity e = registry.create();
    entities.push_back(e);
    registry.add(e, Position{float(i), 0, 0});
    if (i % 2 == 0) registry.add(e, Velocity{1, 0, 0});
    if (i % 3 == 0) registry.add(e, Health{i});
  }
  return entities;
}

TEST_F(ViewTest, VisitsExactlyTheEntitiesWithEveryComponent) {
  Registry registry;
  std::vector<Entity> entities = populate(registry);
  std::vector<Entity> visited;
  registry.view<Position, Velocity, Health>().each([&](Entity e, Position&, Velocity&, Health&) { visited.push_back(e); });
  EXPECT_EQ(visited, (std::vector<Entity>{entities[0], entities[6]}));

  int count = 0;
  registry.view<Position, Velocity>().each([&](Entity, Position&, Velocity&) { ++count; });
  EXPECT_EQ(count, 5);
  count = 0;
  registry.view<Position>().each([&](Position&) { ++count; });
  EXPECT_EQ(count, 10);
}

TEST_F(ViewTest, WalksTheSmallestStorage) {
  Registry registry;
  populate(registry);
  EXPECT_EQ((registry.view<Position, Health>().size_hint()), 4u);
  EXPECT_EQ((registry.view<Velocity, Position>().size_hint()), 5u);
  EXPECT_EQ((registry.view<Tag, Position>().size_hint()), 0u);
  int count = 0;
  registry.view<Tag, Position>().each([&](Tag&, Position&) { ++count; });
  EXPECT_EQ(count, 0) << "a type nobody has yields an empty view";
}

TEST_F(ViewTest, ConstTypesAreHandedOutReadOnlyAndWritesAreVisible) {
  Registry registry;
  std::vector<Entity> entities = populate(registry);
  registry.view<const Velocity, Position>().each([](Entity, auto& velocity, auto& position) {
    static_assert(std::is_const_v<std::remove_reference_t<decltype(velocity)>>, "const in the view means read-only");
    static_assert(!std::is_const_v<std::remove_reference_t<decltype(position)>>);
    position.x += velocity.x;
  });
  EXPECT_EQ(registry.get<Position>(entities[2]).x, 3.0f);
  EXPECT_EQ(registry.get<Position>(entities[3]).x, 3.0f) << "no Velocity, not visited";
}

TEST_F(ViewTest, RangeForVisitsTheSameRowsAsEach) {
  Registry registry;
  populate(registry);
  std::vector<std::pair<Entity, int>> from_each, from_loop;
  registry.view<const Health, Position>().each(
      [&](Entity e, const Health& h, Position&) { from_each.push_back({e, h.value}); });
  for (auto [e, health, position] : registry.view<const Health, Position>()) {
    static_assert(std::is_same_v<decltype(health), const Health&>);
    static_assert(std::is_same_v<decltype(position), Position&>);
    from_loop.push_back({e, health.value});
  }
  EXPECT_EQ(from_loop, from_each);
  EXPECT_EQ(from_loop.size(), 4u);
}

TEST_F(ViewTest, StructuralChangeWhileIteratingAsserts) {
  Registry registry;
  std::vector<Entity> entities = populate(registry);
  auto inside_each = [&](auto change) {
    return assert_message([&] { registry.view<Position>().each([&](Entity e, Position&) { change(e); }); });
  };
  std::string create = inside_each([&](Entity) { registry.create(); });
  EXPECT_MESSAGE_HAS(create, "create() while a view is iterating");
  EXPECT_MESSAGE_HAS(create, "CommandBuffer");
  EXPECT_MESSAGE_HAS(inside_each([&](Entity e) { registry.add(e, Tag{}); }), "add<Tag>(entity #0 gen 0) while a view");
  EXPECT_MESSAGE_HAS(inside_each([&](Entity e) { registry.remove<Position>(e); }), "remove<Position>");
  EXPECT_MESSAGE_HAS(inside_each([&](Entity e) { registry.destroy(e); }), "destroy(entity #0 gen 0) while a view");

  std::string in_loop = assert_message([&] {
    for (auto [e, position] : registry.view<Position>()) registry.add(e, Tag{});
  });
  EXPECT_MESSAGE_HAS(in_loop, "while a view is iterating");

  EXPECT_FALSE(registry.iterating()) << "the guard is released when the loop unwinds";
  registry.add(entities[1], Tag{});
  EXPECT_TRUE(registry.has<Tag>(entities[1]));
}

TEST_F(ViewTest, ValuesMayChangeWhileIterating) {
  Registry registry;
  std::vector<Entity> entities = populate(registry);
  registry.view<Position>().each([&](Entity e, Position&) {
    if (Health* h = registry.try_get<Health>(e)) h->value += 100;  // not structural: allowed
  });
  EXPECT_EQ(registry.get<Health>(entities[3]).value, 103);
}

}  // namespace
}  // namespace penumbra::ecs
