#version 460
// One rasterized texel of one view into VIR's maps: the splat's encoding
// (splat_common.glsl: the NDC depth's float bits, smaller is nearer, +inf
// empty), so one resolve reads points and rasterized meshes alike. The depth
// is the plane's at the texel centre, without MVR's raster bias: the VIR
// resolve adds its own normal offset and slope bias.
layout(set = 0, binding = 4, r32ui) uniform uimage2DArray maps;
layout(location = 0) flat in uint in_view;

void main() {
  imageAtomicMin(maps, ivec3(ivec2(gl_FragCoord.xy), int(in_view)), floatBitsToUint(gl_FragCoord.z));
}
