#version 460
// Geometry-shader splat: one fragment per point and view writes the block
// exactly as vir_splat.comp does (bounds, a read first, then the atomic
// min), so both splats leave the same maps. No attachments.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"

layout(set = 0, binding = 3, r32ui) uniform coherent uimage2DArray maps;
layout(push_constant, std430) uniform Push { SplatPush push; };

layout(location = 0) flat in ivec4 in_block;  // xy: corner, z: size, w: layer
layout(location = 1) flat in uint in_depth_bits;

void main() {
  ivec2 resolution = ivec2(int(push.views.z));
  for (int y = 0; y < in_block.z; ++y)
    for (int x = 0; x < in_block.z; ++x) {
      ivec3 texel = ivec3(in_block.xy + ivec2(x, y), in_block.w);
      if (any(greaterThanEqual(texel.xy, resolution)) || any(lessThan(texel.xy, ivec2(0)))) continue;
      if (imageLoad(maps, texel).r <= in_depth_bits) continue;
      imageAtomicMin(maps, texel, in_depth_bits);
    }
}
