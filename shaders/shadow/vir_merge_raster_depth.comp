#version 460
// VIR's hybrid with the raster meshes in a depth map of their own
// (VirSettings::raster_depth_maps): that map folded into the points' maps, one
// r32ui array in the splat's encoding, for what reads the maps whole (the
// readback behind the bench's holes and the tests, the debug views). The
// resolve reads the two side by side and never waits for this; the frame
// graph culls it when nothing reads its output.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, r32ui) uniform readonly uimage2DArray points_maps;
layout(set = 0, binding = 1) uniform sampler2DArray raster_depth;
layout(set = 0, binding = 2, r32ui) uniform writeonly uimage2DArray merged;

void main() {
  ivec3 texel = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(texel, imageSize(merged)))) return;
  uint nearest = imageLoad(points_maps, texel).r;
  float raster = texelFetch(raster_depth, texel, 0).r;
  // The depth map is cleared to the far plane (1.0): where no raster mesh
  // drew, the points' texel stays as it is (+inf where empty). Depths are
  // non-negative, so their float bits order as the floats do.
  if (raster < 1.0) nearest = min(nearest, floatBitsToUint(raster));
  imageStore(merged, texel, uvec4(nearest));
}
