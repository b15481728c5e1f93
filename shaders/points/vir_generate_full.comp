#version 460
// VIR point generation, the full path: one invocation per triangle that the
// fast pass (vir_generate.comp) deferred, read from the Deferred queue. The
// triangle is clipped to what some view can see, turned into its own plane
// (the view-independent transform: an orthographic raster parallel to the
// triangle), sampled at the rate every light-sample view needs
// (plane_stretch), and each sample becomes a point in every LoD level whose
// grid holds it. Triangles of more than PENUMBRA_BIG_TRIANGLE_SAMPLES samples
// are written as records and sampled by vir_tiles.comp in 16 x 16 tiles, so
// one invocation never loops over a floor; steep big ones are split
// (vir_split.glsl) and their parts queued for vir_split.comp.
// The per-triangle setup (vir_triangle.glsl) is shared with vir_raster.geom.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"
#include "vir_triangle.glsl"
#include "vir_lattice.glsl"
#include "vir_split.glsl"

layout(local_size_x = PENUMBRA_VIR_GROUP_SIZE) in;

void main() {
  uint count = min(counters[PENUMBRA_COUNTER_DEFERRED], deferred_capacity());
  uint stride = gl_NumWorkGroups.x * PENUMBRA_VIR_GROUP_SIZE;
  for (uint index = gl_GlobalInvocationID.x; index < count; index += stride) {
    vec3 p[3] = vec3[3](deferred[3u * index].xyz, deferred[3u * index + 1u].xyz, deferred[3u * index + 2u].xyz);
    process_piece(p, 0u, 0u);  // parts go to queue 0, for vir_split.comp's first level
  }
}
