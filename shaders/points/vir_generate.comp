#version 460
// VIR point generation, compute form: one invocation per triangle of one draw.
// The triangle is turned into its own plane (the view-independent transform:
// an orthographic raster parallel to the triangle), sampled at the rate every
// light-sample view needs (plane_stretch), and each sample becomes a point in
// every LoD level whose grid holds it. Triangles of more than
// PENUMBRA_BIG_TRIANGLE_SAMPLES samples are written as records and sampled by
// vir_tiles.comp in 16 x 16 tiles, so one invocation never loops over a floor;
// steep big ones are split (vir_split.glsl) and their parts queued for
// vir_split.comp.
// The per-triangle setup (vir_triangle.glsl) is shared with vir_raster.geom.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"
#include "vir_triangle.glsl"
#include "vir_lattice.glsl"
#include "vir_split.glsl"

layout(local_size_x = PENUMBRA_VIR_GROUP_SIZE) in;
layout(set = 0, binding = 7, std430) readonly buffer Vertices { float vertices[]; };
layout(set = 0, binding = 8, std430) readonly buffer Indices { uint indices[]; };
layout(push_constant, std430) uniform Push { VirDrawPush draw; };

vec3 vertex(uint n) {
  uint index = indices[floatBitsToUint(draw.range.x) + n];
  uint base = (uint(int(floatBitsToUint(draw.range.z))) + index) * (PENUMBRA_VERTEX_STRIDE / 4u);
  return (draw.model * vec4(vertices[base], vertices[base + 1u], vertices[base + 2u], 1.0)).xyz;
}

void main() {
  uint triangle = gl_GlobalInvocationID.x;
  if (triangle * 3u >= floatBitsToUint(draw.range.y)) return;
  atomicAdd(counters[PENUMBRA_COUNTER_TRIANGLES], 1u);
  vec3 p[3] = vec3[3](vertex(triangle * 3u), vertex(triangle * 3u + 1u), vertex(triangle * 3u + 2u));
  process_piece(p, 0u, 0u);  // parts go to queue 0, for vir_split.comp's first level
}
