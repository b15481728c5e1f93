#version 450
// Test pattern for gpu_tests: values[i] = i * 3 + seed, then `iterations`
// LCG steps (iterations > 0 makes the dispatch take measurable time).
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) buffer Values { uint values[]; };

layout(push_constant) uniform Push {
  uint count;
  uint seed;
  uint iterations;
};

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  uint v = i * 3u + seed;
  for (uint k = 0u; k < iterations; ++k) v = v * 1664525u + 1013904223u;
  values[i] = v;
}
