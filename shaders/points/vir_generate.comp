#version 460
// VIR point generation, compute form: one invocation per triangle of one draw.
// The triangle is turned into its own plane (the view-independent transform:
// an orthographic raster parallel to the triangle), sampled at the rate every
// light-sample view needs (plane_stretch), and each sample becomes a point in
// every LoD level whose grid holds it. Triangles of more than
// PENUMBRA_BIG_TRIANGLE_SAMPLES samples are written as records and sampled by
// vir_tiles.comp in 16 x 16 tiles, so one invocation never loops over a floor.
// The per-triangle setup (vir_triangle.glsl) is shared with vir_raster.geom.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"
#include "vir_triangle.glsl"

layout(local_size_x = PENUMBRA_VIR_GROUP_SIZE) in;
layout(set = 0, binding = 7, std430) readonly buffer Vertices { float vertices[]; };
layout(set = 0, binding = 8, std430) readonly buffer Indices { uint indices[]; };
layout(push_constant, std430) uniform Push { VirDrawPush draw; };

vec3 vertex(uint n) {
  uint index = indices[floatBitsToUint(draw.range.x) + n];
  uint base = (uint(int(floatBitsToUint(draw.range.z))) + index) * (PENUMBRA_VERTEX_STRIDE / 4u);
  return (draw.model * vec4(vertices[base], vertices[base + 1u], vertices[base + 2u], 1.0)).xyz;
}

// A big triangle whose depth from the light varies a lot (a wall running up
// to the light) needs the near end's rate only near that end: it is split in
// four at its edge midpoints, each part with its own rate, up to kSplitDepth
// times. Floors (one depth) are never split, so both generators agree there.
const uint kSplitDepth = 8u;
const float kSplitSamples = 65536.0;

void sample_triangle(vec3 p[3], VirTriangle plane);

float light_depth(vec3 q) { return dot(q - params.light_center.xyz, params.light_normal.xyz); }

void main() {
  uint triangle = gl_GlobalInvocationID.x;
  if (triangle * 3u >= floatBitsToUint(draw.range.y)) return;
  atomicAdd(counters[PENUMBRA_COUNTER_TRIANGLES], 1u);
  vec3 stack[3 * (3 * kSplitDepth + 1)];
  uint depths[3 * kSplitDepth + 1];
  stack[0] = vertex(triangle * 3u);
  stack[1] = vertex(triangle * 3u + 1u);
  stack[2] = vertex(triangle * 3u + 2u);
  depths[0] = 0u;
  uint top = 1u;
  while (top > 0u) {
    --top;
    vec3 p[3] = vec3[3](stack[3u * top], stack[3u * top + 1u], stack[3u * top + 2u]);
    uint depth = depths[top];
    VirTriangle plane;
    if (!triangle_plane(p, plane, depth == 0u)) continue;
    float near = params.light_center.w;
    float zmin = max(min(min(light_depth(p[0]), light_depth(p[1])), light_depth(p[2])), near);
    float zmax = max(max(light_depth(p[0]), light_depth(p[1])), light_depth(p[2]));
    if (depth < kSplitDepth && 0.5 * plane.twice_area * plane.rate * plane.rate > kSplitSamples && zmax > 1.5 * zmin) {
      vec3 m01 = 0.5 * (p[0] + p[1]), m12 = 0.5 * (p[1] + p[2]), m20 = 0.5 * (p[2] + p[0]);
      vec3 parts[12] = vec3[12](p[0], m01, m20, m01, p[1], m12, m20, m12, p[2], m01, m12, m20);
      for (uint k = 0u; k < 4u; ++k) {
        stack[3u * top] = parts[3u * k];
        stack[3u * top + 1u] = parts[3u * k + 1u];
        stack[3u * top + 2u] = parts[3u * k + 2u];
        depths[top] = depth + 1u;
        ++top;
      }
      continue;
    }
    sample_triangle(p, plane);
  }
}

void sample_triangle(vec3 p[3], VirTriangle plane) {
  bool clamped;
  VirTriangle tri = triangle_grid(plane, 16384.0, clamped);
  if (clamped) atomicAdd(counters[PENUMBRA_COUNTER_CLAMPED], 1u);
  triangle_centroids(p, tri);
  if (tri.grid_levels == 0u) return;

  vec3 t = tri.t, b = tri.b;
  float p1x = tri.p1x, h0 = tri.h0;
  vec2 p2 = tri.p2;
  uint nu = tri.nu, nv = tri.nv, normal_bits = tri.normal_bits, grid_levels = tri.grid_levels;
  uint samples = (nu + 1u) * (nv + 1u);
  if (samples <= PENUMBRA_BIG_TRIANGLE_SAMPLES) {
    for (uint j = 0u; j <= nv; ++j)
      for (uint i = 0u; i <= nu; ++i) process_sample(p[0], t, b, p1x, p2, h0, i, j, normal_bits, grid_levels);
    return;
  }
  uint record = atomicAdd(counters[PENUMBRA_COUNTER_RECORDS], 1u);
  uint tiles_u = (nu + PENUMBRA_TILE_SIZE) / PENUMBRA_TILE_SIZE, tiles_v = (nv + PENUMBRA_TILE_SIZE) / PENUMBRA_TILE_SIZE;
  uint tile_count = tiles_u * tiles_v;
  uint first_tile = atomicAdd(counters[PENUMBRA_COUNTER_TILES], tile_count);
  if (record >= uint(params.capacity.z)) return;  // counted: records past capacity are reported as overflow
  records[record * 4u + 0u] = vec4(p[0], h0);
  records[record * 4u + 1u] = vec4(t, uintBitsToFloat(nu));
  records[record * 4u + 2u] = vec4(b, uintBitsToFloat(nv));
  records[record * 4u + 3u] = vec4(p1x, p2, uintBitsToFloat(normal_bits | (grid_levels << 16)));
  uint tile_capacity = uint(params.culling.z);
  for (uint k = 0u; k < tile_count && first_tile + k < tile_capacity; ++k) tiles[first_tile + k] = uvec2(record, k);
}
