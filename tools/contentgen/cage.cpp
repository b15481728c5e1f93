#include "cage.h"

#include <utility>

namespace penumbra::contentgen {
namespace {

// One ring's weights: up to two joints.
struct RingWeights {
  int a;
  float wa;
  int b = kHips;
  float wb = 0.0f;
};

// A vertical box from y0 (bottom) to y1 (top) around (x, z), half extents
// hx, hz, cut into rings.size() - 1 segments; rings[i] weights ring i (from the bottom).
// Rings lie at equal spacing. The caps are the end rings' quads.
void add_segment(Cage& cage, float x, float z, float y0, float y1, float hx, float hz,
                 const std::vector<RingWeights>& rings) {
  const int base = static_cast<int>(cage.positions.size());
  const glm::vec2 corners[4] = {{hx, hz}, {hx, -hz}, {-hx, -hz}, {-hx, hz}};
  const int n = static_cast<int>(rings.size());
  for (int i = 0; i < n; ++i) {
    const float y = y0 + (y1 - y0) * static_cast<float>(i) / static_cast<float>(n - 1);
    JointWeights w{};
    w[static_cast<size_t>(rings[static_cast<size_t>(i)].a)] += rings[static_cast<size_t>(i)].wa;
    w[static_cast<size_t>(rings[static_cast<size_t>(i)].b)] += rings[static_cast<size_t>(i)].wb;
    for (const glm::vec2& c : corners) {
      cage.positions.push_back({x + c.x, y, z + c.y});
      cage.weights.push_back(w);
    }
  }
  auto v = [base](int ring, int corner) { return base + ring * 4 + (corner % 4); };
  for (int i = 0; i + 1 < n; ++i)
    for (int k = 0; k < 4; ++k) cage.quads.push_back({v(i, k), v(i, k + 1), v(i + 1, k + 1), v(i + 1, k)});
  cage.quads.push_back({v(0, 3), v(0, 2), v(0, 1), v(0, 0)});
  cage.quads.push_back({v(n - 1, 0), v(n - 1, 1), v(n - 1, 2), v(n - 1, 3)});
}

void add_limb(Cage& cage, float x, float y_top, float y_mid, float y_bottom, float half, int upper,
              int lower, int parent) {
  // Upper part: top ring blends with the parent, bottom ring with the lower part.
  add_segment(cage, x, 0.0f, y_mid - 0.03f, y_top, half, half,
              {{upper, 0.5f, lower, 0.5f}, {upper, 1.0f}, {upper, 0.6f, parent, 0.4f}});
  add_segment(cage, x, 0.0f, y_bottom, y_mid + 0.03f, half * 0.85f, half * 0.85f,
              {{lower, 1.0f}, {lower, 1.0f}, {lower, 0.5f, upper, 0.5f}});
}

}  // namespace

Cage make_humanoid_cage() {
  Cage cage;
  // Torso from the hips to the shoulders; the lower rings follow the hips.
  add_segment(cage, 0.0f, 0.0f, 0.86f, 1.58f, 0.2f, 0.13f,
              {{kHips, 1.0f}, {kHips, 0.5f, kSpine, 0.5f}, {kSpine, 1.0f}, {kSpine, 1.0f}});
  add_segment(cage, 0.0f, 0.02f, 1.56f, 1.9f, 0.12f, 0.13f,
              {{kHead, 0.6f, kSpine, 0.4f}, {kHead, 1.0f}, {kHead, 1.0f}});
  for (float side : {1.0f, -1.0f}) {
    const bool left = side > 0.0f;
    const glm::vec3 shoulder = bind_position(left ? kUpperArmL : kUpperArmR);
    const glm::vec3 elbow = bind_position(left ? kLowerArmL : kLowerArmR);
    add_limb(cage, shoulder.x, shoulder.y + 0.05f, elbow.y, elbow.y - 0.32f, 0.075f,
             left ? kUpperArmL : kUpperArmR, left ? kLowerArmL : kLowerArmR, kSpine);
    const glm::vec3 hip = bind_position(left ? kUpperLegL : kUpperLegR);
    const glm::vec3 knee = bind_position(left ? kLowerLegL : kLowerLegR);
    add_limb(cage, hip.x, hip.y + 0.04f, knee.y, -0.03f, 0.09f, left ? kUpperLegL : kUpperLegR,
             left ? kLowerLegL : kLowerLegR, kHips);
  }
  return cage;
}

}  // namespace penumbra::contentgen
