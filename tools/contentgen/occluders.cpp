#include "occluders.h"

#include <algorithm>
#include <cmath>

namespace penumbra::contentgen {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kGroundSize = 40.0f;  // metres, centred on the origin

struct BoxSpec {
  const char* name;
  glm::vec3 centre;  // of the box's part in the object's frame
  glm::vec3 size;
};

struct ObjectSpec {
  const char* name;
  glm::vec3 translation;
  float yaw;
  std::vector<BoxSpec> boxes;           // closed boxes
  float cylinder_radius = 0.0f;         // > 0: a capped cylinder instead
  float cylinder_height = 0.0f;
};

// The occluder layout, in metres (the origin is the ground's centre).
std::vector<ObjectSpec> layout() {
  std::vector<ObjectSpec> specs;
  ObjectSpec fence{"fence", {0.0f, 0.0f, -2.5f}, 0.0f, {}};
  for (int i = 0; i <= 8; ++i)
    fence.boxes.push_back({"post", {-4.0f + static_cast<float>(i), 0.6f, 0.0f}, {0.08f, 1.2f, 0.08f}});
  fence.boxes.push_back({"rail", {0.0f, 0.45f, 0.06f}, {8.1f, 0.08f, 0.03f}});
  fence.boxes.push_back({"rail", {0.0f, 1.0f, 0.06f}, {8.1f, 0.08f, 0.03f}});
  specs.push_back(std::move(fence));
  specs.push_back({"blade", {2.6f, 0.0f, 1.2f}, 0.6f, {{"blade", {0.0f, 1.1f, 0.0f}, {0.02f, 2.2f, 0.5f}}}});
  specs.push_back({"box_large", {-2.4f, 0.0f, -0.6f}, 0.3f, {{"box", {0.0f, 0.6f, 0.0f}, {1.2f, 1.2f, 1.2f}}}});
  specs.push_back({"box_small", {3.4f, 0.0f, -1.0f}, -0.4f, {{"box", {0.0f, 0.35f, 0.0f}, {0.7f, 0.7f, 0.7f}}}});
  ObjectSpec pillar_a{"pillar_a", {-1.2f, 0.0f, 2.2f}, 0.0f, {}, 0.3f, 3.0f};
  ObjectSpec pillar_b{"pillar_b", {4.2f, 0.0f, 2.8f}, 0.0f, {}, 0.25f, 2.4f};
  specs.push_back(std::move(pillar_a));
  specs.push_back(std::move(pillar_b));
  return specs;
}

// Cells along an edge of `length` metres at factor k: at least 1, about 2k per metre.
int cells(float length, int k) {
  return std::max(1, static_cast<int>(std::ceil(length * 2.0f * static_cast<float>(k) - 1e-3f)));
}
int cylinder_sides(const ObjectSpec& s, int k) { return std::max(8, cells(2.0f * kPi * s.cylinder_radius, k)); }
int cylinder_rings(const ObjectSpec& s, int k) { return cells(s.cylinder_height, k); }

size_t box_triangles(const BoxSpec& b, int k) {
  const size_t a = static_cast<size_t>(cells(b.size.x, k)), c = static_cast<size_t>(cells(b.size.y, k)),
               d = static_cast<size_t>(cells(b.size.z, k));
  return 4 * (a * c + c * d + d * a);
}

// A grid of nu x nv cells on the face with origin o and edge vectors u, v (normal u x v).
void add_grid(MeshData& m, glm::vec3 o, glm::vec3 u, glm::vec3 v, int nu, int nv) {
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      m.positions.push_back(o + u * (static_cast<float>(i) / static_cast<float>(nu)) +
                            v * (static_cast<float>(j) / static_cast<float>(nv)));
      m.normals.push_back(n);
    }
  const uint32_t row = static_cast<uint32_t>(nu) + 1;
  for (uint32_t j = 0; j < static_cast<uint32_t>(nv); ++j)
    for (uint32_t i = 0; i < static_cast<uint32_t>(nu); ++i) {
      const uint32_t a = base + j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
}

void add_box(MeshData& m, const BoxSpec& b, int k) {
  const glm::vec3 h = b.size * 0.5f, c = b.centre;
  const int nx = cells(b.size.x, k), ny = cells(b.size.y, k), nz = cells(b.size.z, k);
  const glm::vec3 X{b.size.x, 0, 0}, Y{0, b.size.y, 0}, Z{0, 0, b.size.z};
  add_grid(m, c + glm::vec3(h.x, -h.y, h.z), -Z, Y, nz, ny);    // +X
  add_grid(m, c + glm::vec3(-h.x, -h.y, -h.z), Z, Y, nz, ny);   // -X
  add_grid(m, c + glm::vec3(-h.x, h.y, h.z), X, -Z, nx, nz);    // +Y
  add_grid(m, c + glm::vec3(-h.x, -h.y, -h.z), X, Z, nx, nz);   // -Y
  add_grid(m, c + glm::vec3(-h.x, -h.y, h.z), X, Y, nx, ny);    // +Z
  add_grid(m, c + glm::vec3(h.x, -h.y, -h.z), -X, Y, nx, ny);   // -Z
}

void add_cylinder(MeshData& m, float radius, float height, int sides, int rings) {
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  const uint32_t s = static_cast<uint32_t>(sides);
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < sides; ++i) {
      const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(sides);
      const glm::vec3 n{std::cos(a), 0.0f, -std::sin(a)};
      m.positions.push_back(n * radius + glm::vec3(0.0f, height * static_cast<float>(j) / static_cast<float>(rings), 0.0f));
      m.normals.push_back(n);
    }
  for (uint32_t j = 0; j < static_cast<uint32_t>(rings); ++j)
    for (uint32_t i = 0; i < s; ++i) {
      const uint32_t a = base + j * s + i, b = base + j * s + (i + 1) % s;
      const uint32_t c = b + s, d = a + s;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  // Caps: a fan around a centre vertex each, flat normals.
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap == 0 ? 0.0f : height;
    const glm::vec3 n{0.0f, cap == 0 ? -1.0f : 1.0f, 0.0f};
    const uint32_t centre = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back({0.0f, y, 0.0f});
    m.normals.push_back(n);
    for (int i = 0; i < sides; ++i) {
      const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(sides);
      m.positions.push_back({radius * std::cos(a), y, -radius * std::sin(a)});
      m.normals.push_back(n);
    }
    for (uint32_t i = 0; i < s; ++i) {
      const uint32_t a = centre + 1 + i, b = centre + 1 + (i + 1) % s;
      if (cap == 0) m.indices.insert(m.indices.end(), {centre, b, a});
      else m.indices.insert(m.indices.end(), {centre, a, b});
    }
  }
}

}  // namespace

size_t occluder_triangle_count(int k) {
  size_t total = 0;
  for (const ObjectSpec& s : layout()) {
    for (const BoxSpec& b : s.boxes) total += box_triangles(b, k);
    if (s.cylinder_radius > 0.0f) {
      const size_t sides = static_cast<size_t>(cylinder_sides(s, k));
      total += 2 * sides * static_cast<size_t>(cylinder_rings(s, k)) + 2 * sides;
    }
  }
  return total;
}

std::vector<StaticObject> make_static_objects(int k, int ground_cells) {
  std::vector<StaticObject> objects;
  StaticObject ground;
  ground.mesh.name = "ground";
  const float h = kGroundSize * 0.5f;
  add_grid(ground.mesh, {-h, 0.0f, h}, {kGroundSize, 0.0f, 0.0f}, {0.0f, 0.0f, -kGroundSize}, ground_cells,
           ground_cells);
  ground.translation = glm::vec3(0.0f);
  objects.push_back(std::move(ground));
  for (const ObjectSpec& s : layout()) {
    StaticObject o;
    o.mesh.name = s.name;
    o.translation = s.translation;
    o.yaw = s.yaw;
    o.material = 1;
    for (const BoxSpec& b : s.boxes) add_box(o.mesh, b, k);
    if (s.cylinder_radius > 0.0f)
      add_cylinder(o.mesh, s.cylinder_radius, s.cylinder_height, cylinder_sides(s, k), cylinder_rings(s, k));
    objects.push_back(std::move(o));
  }
  return objects;
}

}  // namespace penumbra::contentgen
