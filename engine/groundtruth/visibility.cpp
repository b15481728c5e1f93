#include "groundtruth/visibility.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/assert.h"

namespace penumbra::groundtruth {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// splitmix64 (Steele, Lea, Flood 2014): a full-period stream whose state can
// be seeded from any 64-bit value, so every pixel gets its own stream from
// (seed, pixel index) without any shared generator between threads.
uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class PixelRandom {
 public:
  PixelRandom(uint64_t seed, uint64_t pixel) : state_(mix64(mix64(seed + 0x9E3779B97F4A7C15ull) ^ pixel)) {}
  // Uniform in [0, 1): the top 24 bits, exactly representable as a float.
  float next_unit() {
    state_ += 0x9E3779B97F4A7C15ull;
    return static_cast<float>(mix64(state_) >> 40) * (1.0f / 16777216.0f);
  }

 private:
  uint64_t state_;
};

uint32_t resolve_threads(uint32_t requested, uint32_t rows) {
  const uint32_t wanted = requested ? requested : std::max(1u, std::thread::hardware_concurrency());
  return std::max(1u, std::min(wanted, rows));
}

// Calls row_fn(row) once for every row, spread over `threads` workers. Rows
// are independent, so the scheduling order cannot change any result.
template <class RowFn>
void for_each_row(uint32_t rows, uint32_t threads, RowFn&& row_fn) {
  std::atomic<uint32_t> next{0};
  auto worker = [&] {
    for (uint32_t row = next.fetch_add(1); row < rows; row = next.fetch_add(1)) row_fn(row);
  };
  const uint32_t count = resolve_threads(threads, rows);
  std::vector<std::thread> pool;
  for (uint32_t i = 1; i < count; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

// Shadow rays from one origin, 16 per Embree packet: the rays of one pixel
// share their origin, so packets stay coherent. lit[i] = 1 when nothing
// blocks the segment to targets[i].
void trace_shadow_rays(RTCScene scene, const glm::vec3& origin, float tnear, std::span<const glm::vec3> targets,
                       std::span<uint8_t> lit) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (size_t base = 0; base < targets.size(); base += 16) {
    const size_t n = std::min<size_t>(16, targets.size() - base);
    RTCRay16 rays;
    alignas(64) int valid[16];
    for (size_t k = 0; k < 16; ++k) {
      valid[k] = 0;
      // Lanes left out still hold a well-formed ray: Debian's Embree 3.13.5
      // is built with its assertions on, and its packet traversal asserted on
      // the garbage of an unset lane (ShadowStress.ZeroSizeLightIsAOneRayHardShadow
      // aborted on an AVX2 machine).
      rays.org_x[k] = rays.org_y[k] = rays.org_z[k] = 0.0f;
      rays.dir_x[k] = rays.dir_y[k] = 0.0f;
      rays.dir_z[k] = 1.0f;
      rays.tnear[k] = rays.tfar[k] = rays.time[k] = 0.0f;
      rays.mask[k] = 0xFFFFFFFFu;
      rays.id[k] = static_cast<unsigned>(k);
      rays.flags[k] = 0;
      if (k >= n) continue;
      const glm::vec3 to_light = targets[base + k] - origin;
      const float distance = glm::length(to_light);
      // A sample (almost) on the surface point itself cannot be blocked.
      lit[base + k] = 1;
      if (distance <= 2.0f * tnear) continue;
      const glm::vec3 dir = to_light / distance;
      valid[k] = -1;
      rays.org_x[k] = origin.x;
      rays.org_y[k] = origin.y;
      rays.org_z[k] = origin.z;
      rays.dir_x[k] = dir.x;
      rays.dir_y[k] = dir.y;
      rays.dir_z[k] = dir.z;
      rays.tnear[k] = tnear;
      rays.tfar[k] = distance * (1.0f - 1e-4f);
    }
    rtcOccluded16(valid, scene, &context, &rays);
    for (size_t k = 0; k < n; ++k)  // Embree sets tfar to -inf on a blocked ray
      if (valid[k]) lit[base + k] = rays.tfar[k] >= 0.0f ? 1 : 0;
  }
}

glm::vec3 shadow_origin(const EmbreeScene& scene, const Receivers& receivers, size_t pixel) {
  return receivers.positions[pixel] + receivers.normals[pixel] * scene.ray_offset();
}

void check_light(const RectLight& light) {
  const float tolerance = 1e-4f;
  PENUMBRA_ASSERT(std::abs(glm::length(light.axis_u) - 1.0f) < tolerance &&
                      std::abs(glm::length(light.axis_v) - 1.0f) < tolerance &&
                      std::abs(glm::dot(light.axis_u, light.axis_v)) < tolerance,
                  "RectLight: axis_u and axis_v must be unit length and orthogonal");
  PENUMBRA_ASSERT(light.half_width >= 0.0f && light.half_height >= 0.0f, "RectLight: negative half size");
}

metrics::VisibilityImage empty_image(const Receivers& receivers) {
  metrics::VisibilityImage image;
  image.width = receivers.width;
  image.height = receivers.height;
  image.visibility.assign(image.pixel_count(), 0.0f);
  image.receiver_mask = receivers.mask;
  return image;
}

}  // namespace

Receivers trace_receivers(const EmbreeScene& scene, const Camera& camera, uint32_t threads) {
  PENUMBRA_ASSERT(camera.width > 0 && camera.height > 0, "trace_receivers: empty camera grid");
  RTCScene handle = scene.handle();
  Receivers out;
  out.width = camera.width;
  out.height = camera.height;
  const size_t count = size_t{camera.width} * camera.height;
  out.positions.assign(count, glm::vec3(0.0f));
  out.normals.assign(count, glm::vec3(0.0f));
  out.mask.assign(count, 0);
  // In double: far from the origin a float inverse is off by centimetres,
  // and the directions below would carry that into the receivers.
  const glm::dmat4 clip_to_world = glm::inverse(glm::dmat4(camera.view_projection));
  const glm::dvec3 eye(camera.position);

  for_each_row(camera.height, threads, [&](uint32_t py) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (uint32_t px = 0; px < camera.width; ++px) {
      const double ndc_x = (px + 0.5) / camera.width * 2.0 - 1.0;
      const double ndc_y = (py + 0.5) / camera.height * 2.0 - 1.0;
      const glm::dvec4 world = clip_to_world * glm::dvec4(ndc_x, ndc_y, 0.5, 1.0);
      const glm::vec3 dir(glm::normalize(glm::dvec3(world) / world.w - eye));

      RTCRayHit hit{};
      hit.ray.org_x = camera.position.x;
      hit.ray.org_y = camera.position.y;
      hit.ray.org_z = camera.position.z;
      hit.ray.dir_x = dir.x;
      hit.ray.dir_y = dir.y;
      hit.ray.dir_z = dir.z;
      hit.ray.tnear = 0.0f;
      hit.ray.tfar = std::numeric_limits<float>::infinity();
      hit.ray.mask = 0xFFFFFFFFu;
      hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(handle, &context, &hit);
      if (hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;

      const size_t i = size_t{py} * camera.width + px;
      glm::vec3 normal = glm::normalize(glm::vec3(hit.hit.Ng_x, hit.hit.Ng_y, hit.hit.Ng_z));
      if (glm::dot(normal, dir) > 0.0f) normal = -normal;
      out.positions[i] = camera.position + dir * hit.ray.tfar;
      out.normals[i] = normal;
      out.mask[i] = 1;
    }
  });
  return out;
}

GroundTruth render_converged(const EmbreeScene& scene, const Receivers& receivers, const RectLight& light,
                             const ConvergedOptions& options) {
  check_light(light);
  PENUMBRA_ASSERT(options.strata_per_axis > 0, "render_converged: strata_per_axis must be at least 1");
  if (light.is_point()) {
    const glm::vec3 centre[] = {light.center};
    return render_matched(scene, receivers, centre, options.threads);
  }
  const Clock::time_point start = Clock::now();
  RTCScene handle = scene.handle();
  const uint32_t n = options.strata_per_axis;
  const size_t samples = size_t{n} * n;
  // Checkerboard halves: stratum (i, j) is in half A when i + j is even.
  const size_t count_a = (samples + 1) / 2, count_b = samples / 2;

  GroundTruth result;
  result.image = empty_image(receivers);
  std::vector<double> row_sq_diff(receivers.height, 0.0);
  std::vector<uint64_t> row_receivers(receivers.height, 0);

  for_each_row(receivers.height, options.threads, [&](uint32_t py) {
    std::vector<glm::vec3> targets(samples);
    std::vector<uint8_t> lit(samples);
    for (uint32_t px = 0; px < receivers.width; ++px) {
      const size_t pixel = size_t{py} * receivers.width + px;
      if (!receivers.mask[pixel]) continue;
      PixelRandom random(options.seed, pixel);
      for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
          const float u = (static_cast<float>(i) + random.next_unit()) / static_cast<float>(n);
          const float v = (static_cast<float>(j) + random.next_unit()) / static_cast<float>(n);
          targets[size_t{j} * n + i] = light.point(u, v);
        }
      trace_shadow_rays(handle, shadow_origin(scene, receivers, pixel), scene.ray_offset(), targets, lit);
      uint64_t lit_a = 0, lit_b = 0;
      for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) ((i + j) % 2 == 0 ? lit_a : lit_b) += lit[size_t{j} * n + i];
      result.image.visibility[pixel] = static_cast<float>(static_cast<double>(lit_a + lit_b) / static_cast<double>(samples));
      if (count_b > 0) {  // one stratum (N = 1) has no second half to compare with
        const double diff = static_cast<double>(lit_a) / static_cast<double>(count_a) -
                            static_cast<double>(lit_b) / static_cast<double>(count_b);
        row_sq_diff[py] += diff * diff;
      }
      ++row_receivers[py];
    }
  });

  double sq_diff = 0.0;
  uint64_t receiver_count = 0;
  for (uint32_t row = 0; row < receivers.height; ++row) {  // row order: same sum for any thread count
    sq_diff += row_sq_diff[row];
    receiver_count += row_receivers[row];
  }
  if (receiver_count > 0) {
    result.noise.half_vs_half_rmse = std::sqrt(sq_diff / static_cast<double>(receiver_count));
    result.noise.full_estimate_error = result.noise.half_vs_half_rmse / 2.0;
  }
  result.stats.shadow_rays = receiver_count * samples;
  result.stats.seconds = seconds_since(start);
  return result;
}

GroundTruth render_matched(const EmbreeScene& scene, const Receivers& receivers,
                           std::span<const glm::vec3> light_samples, uint32_t threads) {
  PENUMBRA_ASSERT(!light_samples.empty(), "render_matched: no light samples");
  const Clock::time_point start = Clock::now();
  RTCScene handle = scene.handle();
  GroundTruth result;
  result.image = empty_image(receivers);
  std::vector<uint64_t> row_receivers(receivers.height, 0);
  for_each_row(receivers.height, threads, [&](uint32_t py) {
    std::vector<uint8_t> lit(light_samples.size());
    for (uint32_t px = 0; px < receivers.width; ++px) {
      const size_t pixel = size_t{py} * receivers.width + px;
      if (!receivers.mask[pixel]) continue;
      trace_shadow_rays(handle, shadow_origin(scene, receivers, pixel), scene.ray_offset(), light_samples, lit);
      uint64_t lit_count = 0;
      for (uint8_t l : lit) lit_count += l;
      result.image.visibility[pixel] =
          static_cast<float>(static_cast<double>(lit_count) / static_cast<double>(light_samples.size()));
      ++row_receivers[py];
    }
  });
  uint64_t receiver_count = 0;
  for (uint64_t c : row_receivers) receiver_count += c;
  result.stats.shadow_rays = receiver_count * light_samples.size();
  result.stats.seconds = seconds_since(start);
  return result;
}

GroundTruth render_converged(const EmbreeScene& scene, const Camera& camera, const RectLight& light,
                             const ConvergedOptions& options) {
  const Clock::time_point start = Clock::now();
  GroundTruth result = render_converged(scene, trace_receivers(scene, camera, options.threads), light, options);
  result.stats.primary_rays = size_t{camera.width} * camera.height;
  result.stats.seconds = seconds_since(start);
  return result;
}

GroundTruth render_matched(const EmbreeScene& scene, const Camera& camera, std::span<const glm::vec3> light_samples,
                           uint32_t threads) {
  const Clock::time_point start = Clock::now();
  GroundTruth result = render_matched(scene, trace_receivers(scene, camera, threads), light_samples, threads);
  result.stats.primary_rays = size_t{camera.width} * camera.height;
  result.stats.seconds = seconds_since(start);
  return result;
}

float point_visibility(const EmbreeScene& scene, const glm::vec3& position, const glm::vec3& normal,
                       std::span<const glm::vec3> light_samples) {
  PENUMBRA_ASSERT(!light_samples.empty(), "point_visibility: no light samples");
  std::vector<uint8_t> lit(light_samples.size());
  trace_shadow_rays(scene.handle(), position + normal * scene.ray_offset(), scene.ray_offset(), light_samples, lit);
  uint64_t lit_count = 0;
  for (uint8_t l : lit) lit_count += l;
  return static_cast<float>(static_cast<double>(lit_count) / static_cast<double>(light_samples.size()));
}

size_t exclude_silhouettes(Receivers& receivers, const glm::vec3& camera_position, float relative_jump) {
  const uint32_t w = receivers.width, h = receivers.height;
  std::vector<uint8_t> keep = receivers.mask;
  size_t excluded = 0;
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const size_t i = size_t{y} * w + x;
      if (!receivers.mask[i]) continue;
      const glm::vec3& p = receivers.positions[i];
      const glm::vec3& n = receivers.normals[i];
      const float limit = relative_jump * glm::length(p - camera_position);
      bool edge = false;
      const int offsets[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& o : offsets) {
        const int nx = static_cast<int>(x) + o[0], ny = static_cast<int>(y) + o[1];
        if (nx < 0 || ny < 0 || nx >= static_cast<int>(w) || ny >= static_cast<int>(h)) continue;
        const size_t j = static_cast<size_t>(ny) * w + static_cast<size_t>(nx);
        // Off this receiver's tangent plane: a plane seen at a grazing angle
        // has far-apart neighbours but none off its plane.
        edge = edge || !receivers.mask[j] || std::abs(glm::dot(n, receivers.positions[j] - p)) > limit;
      }
      if (edge) {
        keep[i] = 0;
        ++excluded;
      }
    }
  }
  receivers.mask = std::move(keep);
  return excluded;
}

}  // namespace penumbra::groundtruth
