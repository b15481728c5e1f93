// Sampler interpolation against glTF 2.0 Appendix C, with expected values
// worked out by hand (in the comments), never by calling the code under test.
#include "anim/sampler.h"

#include <cmath>
#include <vector>

#include "anim_test_support.h"

namespace penumbra::anim {
namespace {

using scene::Interpolation;
using test_support::AnimTest;
using test_support::make_sampler;
using test_support::z_rotation_xyzw;

// Three vec3 keys at 0, 1, 3 s: x = 0, 10, 30 (y = -x, z = 1).
scene::AnimationSampler three_keys(Interpolation mode) {
  return make_sampler(mode, 3, {0.0f, 1.0f, 3.0f}, {0, 0, 1, 10, -10, 1, 30, -30, 1});
}

TEST(FindKeyInterval, BinarySearchGivesLastKeyAtOrBeforeT) {
  const std::vector<float> times{0.0f, 0.5f, 1.0f, 2.0f, 4.0f};
  EXPECT_EQ(find_key_interval(times, -1.0f), 0u);
  EXPECT_EQ(find_key_interval(times, 0.0f), 0u);
  EXPECT_EQ(find_key_interval(times, 0.49f), 0u);
  EXPECT_EQ(find_key_interval(times, 0.5f), 1u);
  EXPECT_EQ(find_key_interval(times, 1.5f), 2u);
  EXPECT_EQ(find_key_interval(times, 3.9f), 3u);
  EXPECT_EQ(find_key_interval(times, 4.0f), 3u);  // last interval, s = 1
  EXPECT_EQ(find_key_interval(times, 9.0f), 3u);
  EXPECT_EQ(find_key_interval(std::vector<float>{2.0f}, 5.0f), 0u);
}

TEST(Step, ValueOfKeyAtOrBeforeT) {
  const auto s = three_keys(Interpolation::Step);
  EXPECT_VEC3_NEAR(sample_vec3(s, 0.0f), 0, 0, 1, 0);       // at a key
  EXPECT_VEC3_NEAR(sample_vec3(s, 0.99f), 0, 0, 1, 0);      // just before the next key
  EXPECT_VEC3_NEAR(sample_vec3(s, 1.0f), 10, -10, 1, 0);    // at key 1
  EXPECT_VEC3_NEAR(sample_vec3(s, 2.5f), 10, -10, 1, 0);    // between 1 and 3
  EXPECT_VEC3_NEAR(sample_vec3(s, 3.0f), 30, -30, 1, 0);    // last key
  EXPECT_VEC3_NEAR(sample_vec3(s, -5.0f), 0, 0, 1, 0);      // before the first: first
  EXPECT_VEC3_NEAR(sample_vec3(s, 100.0f), 30, -30, 1, 0);  // after the last: last
}

TEST(Linear, LerpBetweenKeysAndClampOutside) {
  const auto s = three_keys(Interpolation::Linear);
  EXPECT_VEC3_NEAR(sample_vec3(s, 0.0f), 0, 0, 1, 1e-6);
  EXPECT_VEC3_NEAR(sample_vec3(s, 1.0f), 10, -10, 1, 1e-6);
  EXPECT_VEC3_NEAR(sample_vec3(s, 0.25f), 2.5, -2.5, 1, 1e-5);  // 0 + 0.25 * 10
  EXPECT_VEC3_NEAR(sample_vec3(s, 2.5f), 25, -25, 1, 1e-5);     // s = (2.5-1)/2 = 0.75: 10 + 0.75 * 20
  EXPECT_VEC3_NEAR(sample_vec3(s, -1.0f), 0, 0, 1, 1e-6);
  EXPECT_VEC3_NEAR(sample_vec3(s, 3.0f), 30, -30, 1, 1e-6);
  EXPECT_VEC3_NEAR(sample_vec3(s, 7.0f), 30, -30, 1, 1e-6);
}

// The rotated +X axis tells rotations apart whatever the quaternion's sign.
glm::vec3 rotated_x(glm::quat q) { return q * glm::vec3(1, 0, 0); }

TEST(LinearRotation, SlerpsAtConstantAngularSpeed) {
  // 0 -> 90 degrees about Z over 1 s. Slerp at s = 1/3 is 30 degrees
  // (a normalized lerp would give 2*atan(0.2357/0.9024) ~ 29.3 degrees instead).
  std::vector<float> v = z_rotation_xyzw(0.0f);
  for (float c : z_rotation_xyzw(90.0f)) v.push_back(c);
  const auto s = make_sampler(Interpolation::Linear, 4, {0.0f, 1.0f}, v);
  const float c30 = std::cos(glm::radians(30.0f)), s30 = std::sin(glm::radians(30.0f));
  EXPECT_VEC3_NEAR(rotated_x(sample_rotation(s, 1.0f / 3.0f)), c30, s30, 0, 1e-5);
  EXPECT_VEC3_NEAR(rotated_x(sample_rotation(s, 1.0f)), 0, 1, 0, 1e-6);
  EXPECT_VEC3_NEAR(rotated_x(sample_rotation(s, -1.0f)), 1, 0, 0, 1e-6);
  EXPECT_VEC3_NEAR(rotated_x(sample_rotation(s, 2.0f)), 0, 1, 0, 1e-6);
}

TEST(LinearRotation, ShortestPathForNegatedQuaternion) {
  // Key 1 stored as -q(90 deg): the same rotation. Shortest-path slerp must
  // still give 45 degrees halfway; without the negation it would sweep the
  // long way (q0 to -q1 is a 270 degree arc) and give 135 degrees.
  std::vector<float> v = z_rotation_xyzw(0.0f);
  for (float c : z_rotation_xyzw(90.0f)) v.push_back(-c);
  const auto s = make_sampler(Interpolation::Linear, 4, {0.0f, 1.0f}, v);
  const float r = std::sqrt(0.5f);
  EXPECT_VEC3_NEAR(rotated_x(sample_rotation(s, 0.5f)), r, r, 0, 1e-5);
  // The direct slerp_shortest helper agrees for q and -q.
  const glm::quat q90 = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  EXPECT_VEC3_NEAR(rotated_x(slerp_shortest(glm::quat(1, 0, 0, 0), -q90, 0.5f)), r, r, 0, 1e-5);
}

TEST(LinearRotation, ResultIsNormalizedAndStorageIsXyzw) {
  // Non-unit keys: (0,0,0,2) is identity scaled; (0,0,3,0) is 180 deg about Z
  // scaled. The output is unit length. Also checks x,y,z,w order: reading the
  // first key as w,x,y,z would give a 180 degree rotation about Z.
  const auto s = make_sampler(Interpolation::Linear, 4, {0.0f, 1.0f}, {0, 0, 0, 2, 0, 0, 3, 0});
  const glm::quat q0 = sample_rotation(s, 0.0f);
  EXPECT_NEAR(glm::length(q0), 1.0f, 1e-6);
  EXPECT_NEAR(q0.w, 1.0f, 1e-6);
  const glm::quat q = sample_rotation(s, 0.5f);  // 90 degrees halfway
  EXPECT_NEAR(glm::length(q), 1.0f, 1e-6);
  EXPECT_VEC3_NEAR(rotated_x(q), 0, 1, 0, 1e-5);
}

// CUBICSPLINE layout per key: in-tangent a_k, value v_k, out-tangent b_k.
// Keys at 0 and 2 s (td = 2), one component in x (y, z zero):
//   v0 = 0, b0 = 1; a1 = 3, v1 = 2. a0 and b1 are 999: never used inside
//   [0, 2], so picking the wrong tangent fails loudly.
scene::AnimationSampler cubic_two_keys() {
  return make_sampler(Interpolation::CubicSpline, 3, {0.0f, 2.0f},
                      {999, 0, 0, /*v0*/ 0, 0, 0, /*b0*/ 1, 0, 0,  //
                       /*a1*/ 3, 0, 0, /*v1*/ 2, 0, 0, 999, 0, 0});
}

TEST(CubicSpline, HermiteWithTangentsScaledByKeyInterval) {
  const auto s = cubic_two_keys();
  // t = 1: s = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125.
  //   p = 0.5*0 + 2*0.125*1 + 0.5*2 + 2*(-0.125)*3 = 0.25 + 1 - 0.75 = 0.5
  //   (without the td factor: 0.125 + 1 - 0.375 = 0.75)
  EXPECT_VEC3_NEAR(sample_vec3(s, 1.0f), 0.5, 0, 0, 1e-6);
  // t = 0.5: s = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875.
  //   p = 2*0.140625*1 + 0.15625*2 + 2*(-0.046875)*3 = 0.28125 + 0.3125 - 0.28125 = 0.3125
  EXPECT_VEC3_NEAR(sample_vec3(s, 0.5f), 0.3125, 0, 0, 1e-6);
}

TEST(CubicSpline, ValuesAtKeysAndClampOutside) {
  const auto s = cubic_two_keys();
  EXPECT_VEC3_NEAR(sample_vec3(s, 0.0f), 0, 0, 0, 1e-6);   // v0, not a0
  EXPECT_VEC3_NEAR(sample_vec3(s, 2.0f), 2, 0, 0, 1e-6);   // v1, not b1
  EXPECT_VEC3_NEAR(sample_vec3(s, -3.0f), 0, 0, 0, 1e-6);  // before: v0
  EXPECT_VEC3_NEAR(sample_vec3(s, 9.0f), 2, 0, 0, 1e-6);   // after: v1
}

TEST(CubicSpline, PicksTangentsOfTheRightInterval) {
  // Three scalar-in-x keys at 0, 1, 3. Interval [1, 3] (td = 2) uses b1 = 4
  // and a2 = -2, with v1 = 1, v2 = 1. At t = 2 (s = 0.5):
  //   p = 0.5*1 + 2*0.125*4 + 0.5*1 + 2*(-0.125)*(-2) = 0.5 + 1 + 0.5 + 0.5 = 2.5
  const auto s = make_sampler(Interpolation::CubicSpline, 3, {0.0f, 1.0f, 3.0f},
                              {999, 0, 0, 0, 0, 0, 0, 0, 0,    // a0 v0 b0
                               7, 0, 0, 1, 0, 0, 4, 0, 0,      // a1 v1 b1
                               -2, 0, 0, 1, 0, 0, 999, 0, 0});  // a2 v2 b2
  EXPECT_VEC3_NEAR(sample_vec3(s, 2.0f), 2.5, 0, 0, 1e-6);
  // [0, 1] (td = 1) with v0 = 0, b0 = 0, a1 = 7, v1 = 1 at s = 0.5:
  //   p = 0.5*1 + 1*(-0.125)*7 = 0.5 - 0.875 = -0.375
  EXPECT_VEC3_NEAR(sample_vec3(s, 0.5f), -0.375, 0, 0, 1e-6);
}

TEST(CubicSpline, RotationIsNormalized) {
  // 0 -> 90 degrees about Z, all tangents zero, td = 2. At s = 0.5 the Hermite
  // sum is 0.5*q0 + 0.5*q1 = (0, 0, 0.35355, 0.85355), length 0.92388; the
  // result must be that divided by its length, i.e. 45 degrees about Z.
  std::vector<float> v(4, 0.0f);
  for (float c : z_rotation_xyzw(0.0f)) v.push_back(c);
  v.insert(v.end(), 8, 0.0f);
  for (float c : z_rotation_xyzw(90.0f)) v.push_back(c);
  v.insert(v.end(), 4, 0.0f);
  const auto s = make_sampler(Interpolation::CubicSpline, 4, {0.0f, 2.0f}, v);
  const glm::quat q = sample_rotation(s, 1.0f);
  EXPECT_NEAR(glm::length(q), 1.0f, 1e-6);
  EXPECT_NEAR(q.z, 0.35355339f / 0.92387953f, 1e-5);
  EXPECT_NEAR(q.w, 0.85355339f / 0.92387953f, 1e-5);
}

TEST(Weights, TwoTargetsAllModes) {
  // Two morph weights: (0, 1) at t = 0, (1, 0.5) at t = 2.
  std::vector<float> w;
  const auto lin = make_sampler(Interpolation::Linear, 2, {0.0f, 2.0f}, {0, 1, 1, 0.5f});
  sample_weights(lin, 0.5f, w);  // s = 0.25
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0], 0.25f, 1e-6);
  EXPECT_NEAR(w[1], 0.875f, 1e-6);
  sample_weights(lin, 5.0f, w);
  EXPECT_NEAR(w[0], 1.0f, 1e-6);
  EXPECT_NEAR(w[1], 0.5f, 1e-6);

  const auto step = make_sampler(Interpolation::Step, 2, {0.0f, 2.0f}, {0, 1, 1, 0.5f});
  sample_weights(step, 1.9f, w);
  EXPECT_EQ(w[0], 0.0f);
  EXPECT_EQ(w[1], 1.0f);

  // Cubic, zero tangents, at s = 0.5: midpoint of the values (smoothstep).
  const auto cubic = make_sampler(Interpolation::CubicSpline, 2, {0.0f, 2.0f},
                                  {0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5f, 0, 0});
  sample_weights(cubic, 1.0f, w);
  EXPECT_NEAR(w[0], 0.5f, 1e-6);
  EXPECT_NEAR(w[1], 0.75f, 1e-6);
}

class SamplerMisuse : public AnimTest {};

TEST_F(SamplerMisuse, WrongValueCountAsserts) {
  const auto bad = make_sampler(Interpolation::CubicSpline, 3, {0.0f, 1.0f}, std::vector<float>(6, 0.0f));
  EXPECT_NE(assert_message([&] { (void)sample_vec3(bad, 0.5f); }).find("6 values for 2 keys"), std::string::npos);
  const auto quat_as_vec = make_sampler(Interpolation::Linear, 4, {0.0f}, {0, 0, 0, 1});
  EXPECT_NE(assert_message([&] { (void)sample_vec3(quat_as_vec, 0.0f); }).find("need 3"), std::string::npos);
}

}  // namespace
}  // namespace penumbra::anim
