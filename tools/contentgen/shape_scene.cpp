#include "shape_scene.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "subdivide.h"

namespace penumbra::contentgen {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kTerrainSize = 40.0f;  // metres, centred on the origin, like the synthetic ground
constexpr int kMaxRockLevel = 8;
constexpr int kCardCells = 6;          // a card is a kCardCells x kCardCells grid
constexpr int kBladeSegments = 4;      // a blade is a strip of 2 * kBladeSegments triangles

size_t rock_triangles(int level) { return 12 * (size_t{1} << (2 * level)); }  // a 6-quad cube cage
size_t card_triangles() { return 2 * kCardCells * kCardCells; }
size_t blade_triangles() { return 2 * kBladeSegments; }

// A float in [0, 1) from the engine's raw output (portable, unlike std distributions).
float unit(std::mt19937& rng) { return static_cast<float>(rng() >> 8) / 16777216.0f; }

// Value noise on the integer lattice: a hash per corner, smooth trilinear blend; about [-1, 1].
float lattice(int x, int y, int z) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^
               static_cast<uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xffffffu) / 8388608.0f - 1.0f;
}

float value_noise(glm::vec3 p) {
  const glm::vec3 f = glm::floor(p);
  const glm::vec3 t = p - f;
  const glm::vec3 s = t * t * (3.0f - 2.0f * t);
  const int x = static_cast<int>(f.x), y = static_cast<int>(f.y), z = static_cast<int>(f.z);
  auto mix = [](float a, float b, float w) { return a + (b - a) * w; };
  const float x00 = mix(lattice(x, y, z), lattice(x + 1, y, z), s.x);
  const float x10 = mix(lattice(x, y + 1, z), lattice(x + 1, y + 1, z), s.x);
  const float x01 = mix(lattice(x, y, z + 1), lattice(x + 1, y, z + 1), s.x);
  const float x11 = mix(lattice(x, y + 1, z + 1), lattice(x + 1, y + 1, z + 1), s.x);
  return mix(mix(x00, x10, s.y), mix(x01, x11, s.y), s.z);
}

// Octaves of value noise, each about twice the frequency of the last and `gain` times its
// amplitude. A gain below 1/2 makes slopes shrink at finer scales, as on natural surfaces; at 1/2
// every octave adds the same slope and the surface is sandpaper at its finest octave.
float fractal_noise(glm::vec3 p, int octaves, float gain) {
  float sum = 0.0f, amplitude = 0.5f;
  for (int o = 0; o < octaves; ++o, p *= 2.03f, amplitude *= gain) sum += amplitude * value_noise(p);
  return sum;
}

constexpr float kRockFrequency = 1.6f;  // cycles per metre of a rock's first octave

// Octaves whose finest wavelength stays above four edges of a surface with edge length `edge`
// (finer noise would alias into per-triangle jitter).
int octaves_for_edge(float base_frequency, float edge) {
  int octaves = 1;
  float frequency = base_frequency;
  while (octaves < 8 && frequency * 2.03f * 4.0f * edge <= 1.0f) ++octaves, frequency *= 2.03f;
  return octaves;
}

struct RockSpec {
  const char* name;
  glm::vec3 position;  // on the terrain (x, z); y is the depth it sinks into it
  glm::vec3 size;      // of the cage box before rounding, metres
  float yaw;
  float roughness;     // displacement as a fraction of the smallest size
};

// The cliff first: the greedy level plan gives it the most triangles.
const std::vector<RockSpec>& rock_layout() {
  static const std::vector<RockSpec> rocks = {
      {"cliff", {0.0f, 0.5f, -5.5f}, {10.0f, 4.0f, 2.2f}, 0.05f, 0.22f},
      {"rock_a", {-2.4f, 0.25f, -0.6f}, {1.6f, 1.3f, 1.4f}, 0.3f, 0.18f},
      {"rock_b", {3.8f, 0.2f, 2.6f}, {1.2f, 1.8f, 1.1f}, -0.7f, 0.16f},
      {"rock_c", {3.2f, 0.15f, -1.2f}, {1.0f, 0.8f, 1.1f}, 1.1f, 0.2f},
      {"rock_d", {-1.0f, 0.1f, 2.6f}, {0.8f, 0.7f, 0.9f}, 0.4f, 0.2f},
      {"rock_e", {0.4f, 0.1f, -3.0f}, {0.6f, 0.5f, 0.7f}, -0.2f, 0.25f},
  };
  return rocks;
}

// Where the crowd stands (x, z), among the rocks.
const glm::vec2 kCrowdSpots[kCrowdSize] = {{0.8f, 0.2f}, {-1.4f, 0.9f}, {1.9f, -0.6f},
                                           {-0.4f, -1.6f}, {1.5f, 2.3f}, {-3.4f, 1.6f}};

// A unit cube cage (8 vertices, 6 quads counter-clockwise from outside), scaled to `size`.
MeshData rock(const RockSpec& spec, int level) {
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(glm::vec3((i & 1) ? 0.5f : -0.5f, (i & 2) ? 0.5f : -0.5f, (i & 4) ? 0.5f : -0.5f) * spec.size);
  const std::vector<std::array<int, 4>> quads = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                 {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  MeshData mesh = subdivide_quads(corners, quads, level);
  // Displace along the smooth normal with detail down to about four of the level's edges.
  const float amplitude = spec.roughness * std::min({spec.size.x, spec.size.y, spec.size.z});
  const float edge = std::max({spec.size.x, spec.size.y, spec.size.z}) / static_cast<float>(1 << level);
  const int octaves = octaves_for_edge(kRockFrequency, edge);
  const glm::vec3 seed_offset = spec.position * 3.7f;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    const float d = amplitude * fractal_noise(p * kRockFrequency + seed_offset, octaves, 0.45f);
    mesh.positions[i] = p + mesh.normals[i] * d;
  }
  compute_smooth_normals(mesh);
  // Sit the rock on the terrain, sunk by position.y.
  float bottom = mesh.positions[0].y;
  for (const glm::vec3& p : mesh.positions) bottom = std::min(bottom, p.y);
  for (glm::vec3& p : mesh.positions) p.y -= bottom + spec.position.y;
  return mesh;
}

MeshData terrain(int cells) {
  MeshData mesh;
  mesh.name = "terrain";
  const float h = kTerrainSize * 0.5f, step = kTerrainSize / static_cast<float>(cells);
  // Rows run from +Z to -Z and columns from -X to +X, as the synthetic ground's grid, so the normal is +Y.
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const float x = -h + step * static_cast<float>(i), z = h - step * static_cast<float>(j);
      mesh.positions.push_back({x, terrain_height(x, z), z});
    }
  const uint32_t row = static_cast<uint32_t>(cells) + 1;
  for (uint32_t j = 0; j < static_cast<uint32_t>(cells); ++j)
    for (uint32_t i = 0; i < static_cast<uint32_t>(cells); ++i) {
      const uint32_t a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  compute_smooth_normals(mesh);
  return mesh;
}

// One blade: a tapering strip bent away from the wind, rooted at `root` (triangles counter-clockwise
// seen from `facing`).
void add_blade(MeshData& m, glm::vec3 root, float height, float width, float facing, float bend) {
  const glm::vec3 across{std::cos(facing), 0.0f, -std::sin(facing)};
  const glm::vec3 lean{std::sin(facing), 0.0f, std::cos(facing)};
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (int s = 0; s <= kBladeSegments; ++s) {
    const float t = static_cast<float>(s) / static_cast<float>(kBladeSegments);
    const glm::vec3 centre = root + glm::vec3(0.0f, height * t, 0.0f) + lean * (bend * height * t * t);
    const float half = 0.5f * width * (1.0f - 0.85f * t);
    m.positions.push_back(centre - across * half);
    m.positions.push_back(centre + across * half);
  }
  for (uint32_t s = 0; s < static_cast<uint32_t>(kBladeSegments); ++s) {
    const uint32_t a = base + 2 * s, b = a + 1, c = a + 3, d = a + 2;
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
  }
}

// One card: a kCardCells grid bent about its vertical axis (a leaf cluster's stand-in).
void add_card(MeshData& m, glm::vec3 root, float width, float height, float facing, float curl) {
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (int j = 0; j <= kCardCells; ++j)
    for (int i = 0; i <= kCardCells; ++i) {
      const float u = static_cast<float>(i) / kCardCells - 0.5f, v = static_cast<float>(j) / kCardCells;
      const glm::vec3 local{width * u, height * v, curl * width * u * u * 4.0f - 0.3f * curl * height * v * v};
      const float c = std::cos(facing), s = std::sin(facing);
      m.positions.push_back(root + glm::vec3(c * local.x + s * local.z, local.y, -s * local.x + c * local.z));
    }
  const uint32_t row = kCardCells + 1;
  for (uint32_t j = 0; j < kCardCells; ++j)
    for (uint32_t i = 0; i < kCardCells; ++i) {
      const uint32_t a = base + j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
}

// Blades in tufts and cards scattered over the middle 14 m, split into four meshes by quadrant.
std::vector<StaticObject> grass(const ShapeBudget& budget, std::mt19937& rng) {
  std::vector<StaticObject> patches(4);
  for (int q = 0; q < 4; ++q) {
    patches[static_cast<size_t>(q)].mesh.name = "grass_" + std::to_string(q);
    patches[static_cast<size_t>(q)].material = 3;
  }
  auto quadrant = [](float x, float z) { return static_cast<size_t>((x < 0.0f ? 0 : 1) + (z < 0.0f ? 0 : 2)); };
  constexpr int kBladesPerTuft = 24;
  glm::vec2 tuft{0.0f};
  for (int b = 0; b < budget.blades; ++b) {
    if (b % kBladesPerTuft == 0) tuft = {14.0f * unit(rng) - 7.0f, 14.0f * unit(rng) - 7.0f};
    const float angle = 2.0f * kPi * unit(rng), radius = 0.22f * std::sqrt(unit(rng));
    const float x = tuft.x + radius * std::cos(angle), z = tuft.y + radius * std::sin(angle);
    add_blade(patches[quadrant(x, z)].mesh, {x, terrain_height(x, z) - 0.01f, z}, 0.2f + 0.25f * unit(rng),
              0.012f + 0.01f * unit(rng), 2.0f * kPi * unit(rng), 0.15f + 0.35f * unit(rng));
  }
  for (int c = 0; c < budget.cards; ++c) {
    const float x = 14.0f * unit(rng) - 7.0f, z = 14.0f * unit(rng) - 7.0f;
    add_card(patches[quadrant(x, z)].mesh, {x, terrain_height(x, z) - 0.02f, z}, 0.4f + 0.3f * unit(rng),
             0.5f + 0.4f * unit(rng), 2.0f * kPi * unit(rng), 0.1f + 0.2f * unit(rng));
  }
  std::vector<StaticObject> kept;
  for (StaticObject& p : patches)
    if (!p.mesh.indices.empty()) {
      compute_smooth_normals(p.mesh);
      kept.push_back(std::move(p));
    }
  return kept;
}

}  // namespace

int crowd_member_level(int finest, int member) { return std::max(1, finest - member / 2); }

ShapeBudget plan_shape_scene(size_t target, size_t cage_quads) {
  ShapeBudget b;
  const double t = static_cast<double>(target);
  auto crowd_triangles = [cage_quads](int finest) {
    size_t sum = 0;
    for (int i = 0; i < kCrowdSize; ++i) sum += refined_triangle_count(cage_quads, crowd_member_level(finest, i));
    return sum;
  };
  while (b.crowd_level < 7 && static_cast<double>(crowd_triangles(b.crowd_level + 1)) <= 0.35 * t) ++b.crowd_level;
  b.crowd = crowd_triangles(b.crowd_level);

  // Each rock the finest level that leaves the rest at least level 1.
  double rock_budget = 0.3 * t;
  const size_t rocks = rock_layout().size();
  for (size_t i = 0; i < rocks; ++i) {
    const double reserve = static_cast<double>(rocks - i - 1) * static_cast<double>(rock_triangles(1));
    int level = 1;
    while (level < kMaxRockLevel && static_cast<double>(rock_triangles(level + 1)) <= rock_budget - reserve) ++level;
    b.rock_levels.push_back(level);
    b.rocks += rock_triangles(level);
    rock_budget -= static_cast<double>(rock_triangles(level));
  }

  const double grass_budget = 0.12 * t;
  b.cards = std::clamp(static_cast<int>(grass_budget / 2000.0), 4, 32);
  b.blades = std::max(0, static_cast<int>((grass_budget - static_cast<double>(b.cards * card_triangles())) /
                                          static_cast<double>(blade_triangles())));
  b.grass = static_cast<size_t>(b.cards) * card_triangles() + static_cast<size_t>(b.blades) * blade_triangles();

  const double rest = std::max(8.0, t - static_cast<double>(b.crowd + b.rocks + b.grass));
  b.terrain_cells = std::max(2, static_cast<int>(std::lround(std::sqrt(rest / 2.0))));
  b.terrain = 2 * static_cast<size_t>(b.terrain_cells) * static_cast<size_t>(b.terrain_cells);
  return b;
}

float terrain_height(float x, float z) {
  // Broad hills, then relief at every scale down to a few centimetres (so no grid of the ladder is
  // flat), its slopes shrinking with scale (gain 0.35: about 17 degrees rms in all).
  const float hills = 0.35f * std::sin(0.3f * x + 0.4f) * std::sin(0.26f * z + 1.1f);
  return hills + 0.2f * fractal_noise(glm::vec3(0.35f * x, 0.0f, 0.35f * z), 9, 0.35f);
}

std::vector<StaticObject> make_shape_statics(const ShapeBudget& budget, uint32_t seed) {
  std::vector<StaticObject> objects;
  StaticObject ground;
  ground.mesh = terrain(budget.terrain_cells);
  objects.push_back(std::move(ground));
  for (size_t i = 0; i < rock_layout().size(); ++i) {
    const RockSpec& spec = rock_layout()[i];
    StaticObject o;
    o.mesh = rock(spec, budget.rock_levels[i]);
    o.mesh.name = spec.name;
    o.translation = {spec.position.x, terrain_height(spec.position.x, spec.position.z), spec.position.z};
    o.yaw = spec.yaw;
    o.material = 2;
    objects.push_back(std::move(o));
  }
  std::mt19937 rng(seed * 7919u + 13u);
  for (StaticObject& patch : grass(budget, rng)) objects.push_back(std::move(patch));
  return objects;
}

std::vector<Character> make_crowd(const ShapeBudget& budget, uint32_t seed, std::vector<int>& body_levels) {
  body_levels.clear();
  std::vector<Character> crowd;
  std::mt19937 rng(seed);
  for (int i = 0; i < kCrowdSize; ++i) {
    const int level = crowd_member_level(budget.crowd_level, i);
    if (body_levels.empty() || body_levels.back() != level) body_levels.push_back(level);
    const glm::vec2 spot = kCrowdSpots[i] + glm::vec2(unit(rng) - 0.5f, unit(rng) - 0.5f) * 0.3f;
    Character c;
    c.name = "crowd_" + std::to_string(i);
    c.translation = {spot.x, terrain_height(spot.x, spot.y), spot.y};
    c.yaw = 2.0f * kPi * unit(rng);
    const float hue = unit(rng);
    c.color = {0.25f + 0.6f * hue, 0.3f + 0.4f * unit(rng), 0.85f - 0.6f * hue, 1.0f};
    c.body = static_cast<int>(body_levels.size()) - 1;
    crowd.push_back(c);
  }
  return crowd;
}

}  // namespace penumbra::contentgen
