#version 460
// The raster generator's samples: fragment (i, j) of the quad vir_raster.geom
// drew is level-0 grid sample (i, j), treated exactly as vir_generate.comp
// and vir_tiles.comp treat it. No attachments: the output is the appends.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"

layout(location = 0) flat in vec3 in_p0;
layout(location = 1) flat in vec3 in_t;
layout(location = 2) flat in vec3 in_b;
layout(location = 3) flat in vec4 in_shape;  // xy: P1, zw: P2
layout(location = 4) flat in vec2 in_h0;     // level-0 spacing along t and b
layout(location = 5) flat in uvec2 in_bits;  // x: normal bits, y: grid levels

void main() {
  uvec2 sample_index = uvec2(gl_FragCoord.xy);
  process_sample(in_p0, in_t, in_b, in_shape.xy, in_shape.zw, in_h0, sample_index.x, sample_index.y, in_bits.x,
                 in_bits.y);
}
