// The box the area light's views are fitted to: exactly the still bounds
// without moving geometry; with it, padded to a grid and kept from frame to
// frame while it still holds everything, so walking characters do not refit
// the views (and VIR's kept static maps stay valid).
#include <gtest/gtest.h>

#include "render/view_math.h"

namespace penumbra::render {
namespace {

const Bounds kStill{{-20.0f, 0.0f, -20.0f}, {20.0f, 3.0f, 20.0f}};  // 40 m: the grid step is 2 m

TEST(ShadowReceiverBounds, WithoutMovingGeometryItIsTheStillBounds) {
  const Bounds r = shadow_receiver_bounds(&kStill, nullptr, nullptr);
  EXPECT_EQ(r.min, kStill.min);
  EXPECT_EQ(r.max, kStill.max);
}

TEST(ShadowReceiverBounds, ItHoldsEverythingAndStaysPutWhileCharactersWalk) {
  // A foot a centimetre below the ground, a head inside the box.
  Bounds walker{{1.0f, -0.01f, 1.0f}, {1.5f, 1.8f, 1.4f}};
  const Bounds first = shadow_receiver_bounds(&kStill, &walker, nullptr);
  EXPECT_LE(first.min.y, walker.min.y);
  EXPECT_EQ(first.max, kStill.max);
  int refits = 0;
  Bounds previous = first;
  for (int frame = 0; frame < 200; ++frame) {
    const float t = 0.05f * static_cast<float>(frame);
    walker = {{1.0f + t, -0.01f * static_cast<float>(frame % 3), 1.0f}, {1.5f + t, 1.8f, 1.4f}};
    const Bounds next = shadow_receiver_bounds(&kStill, &walker, &previous);
    EXPECT_TRUE(glm::all(glm::lessThanEqual(next.min, walker.min)) &&
                glm::all(glm::greaterThanEqual(next.max, walker.max)))
        << "frame " << frame;
    if (next.min != previous.min || next.max != previous.max) ++refits;
    previous = next;
  }
  EXPECT_EQ(refits, 0);  // 10 m of walking inside the still scene, feet dipping below the ground
}

TEST(ShadowReceiverBounds, LeavingTheSceneRefitsByGridStepsOnly) {
  Bounds previous = kStill;
  int refits = 0;
  for (int frame = 0; frame < 100; ++frame) {  // 15 m out past the +x edge
    const float x = 19.0f + 0.15f * static_cast<float>(frame);
    const Bounds runner{{x, 0.0f, 0.0f}, {x + 0.5f, 1.8f, 0.5f}};
    const Bounds next = shadow_receiver_bounds(&kStill, &runner, &previous);
    EXPECT_GE(next.max.x, runner.max.x);
    EXPECT_LE(next.max.x, runner.max.x + 3.0f * 2.0f);  // never more than the padding and one step over
    if (next.max != previous.max) ++refits;
    previous = next;
  }
  EXPECT_GT(refits, 0);
  EXPECT_LT(refits, 10);  // one refit per grid step or so, not one per frame
  // Coming back inside: the box shrinks back to the still bounds.
  const Bounds home{{1.0f, 0.0f, 1.0f}, {1.5f, 1.8f, 1.4f}};
  EXPECT_EQ(shadow_receiver_bounds(&kStill, &home, &previous).max.x, kStill.max.x);
}

}  // namespace
}  // namespace penumbra::render
