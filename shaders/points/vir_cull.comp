#version 460
// Spatial Coherence Point Sample Culling. Candidates (sub-pixel centroids and
// clamped edge samples, which adjacent small triangles put close together)
// are binned in cells a little finer than their spacing (a power of two, so
// neighbours with similar rates share a grid). Phase 0 records the smallest
// candidate key per cell; phase 1 keeps the candidate holding it. The key is
// a hash of the position, so which candidate survives does not depend on the
// order threads run in: the point set, and the depth buffers, are the same
// every run. Candidates of the light-plane lattice (vir_lattice.glsl) are
// binned by their lattice sample instead, and a sample's owner culls the rest.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"

layout(local_size_x = PENUMBRA_VIR_GROUP_SIZE) in;
layout(push_constant, std430) uniform Push { uint phase; };

uint mix_bits(uint x) {  // lowbias32 (Wellons)
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return x;
}

void main() {
  uint count = min(counters[PENUMBRA_COUNTER_CANDIDATES], candidate_capacity());
  uint table_size = uint(params.capacity.w);
  uint probes = uint(params.culling.w);
  bool cull = params.culling.x > 0.5;
  uint stride = gl_NumWorkGroups.x * PENUMBRA_VIR_GROUP_SIZE;
  for (uint index = gl_GlobalInvocationID.x; index < count; index += stride) {
    uvec4 candidate = candidates[index];
    uint level = candidate.w >> 30;
    uint packed = candidate.w & 0x3FFFFFFFu;
    vec3 p = uintBitsToFloat(candidate.xyz);
    if (!cull) {
      if ((packed & 0x8000u) != 0u) {
        level = 0u;
        packed &= 0x3FFF7FFEu;  // a lattice candidate's flags (vir_lattice.glsl)
      }
      if (phase == 1u) append_point(level, p, packed);
      continue;
    }
    bool lattice = (packed & 0x8000u) != 0u;
    bool owner = lattice && (packed & 1u) != 0u;
    uint cell_key, point_key = mix_bits(candidate.x ^ mix_bits(candidate.y ^ mix_bits(candidate.z)));
    if (lattice) {
      // The lattice sample (vir_lattice.glsl) the candidate belongs to, in a
      // depth slab 4 spacings thick, per facing; owners (key 0) win.
      level = 0u;
      packed &= ~0x8001u;
      int step = int(round(PENUMBRA_LATTICE_STEPS * log2(unpackHalf2x16(packed & 0xFFFFu).x / lattice_base())));
      float h = lattice_spacing(step);
      vec3 q = light_frame(p);
      ivec3 cell = ivec3(ivec2(round(q.xy / h)), int(floor(q.z / (4.0 * h))));
      uint tag = uint(step + 2048) | ((candidate.w >> 30) << 12) | (1u << 13);
      cell_key = mix_bits(uint(cell.x) ^ mix_bits(uint(cell.y) ^ mix_bits(uint(cell.z) ^ mix_bits(tag))));
      packed &= 0x3FFFFFFFu;
      point_key = owner ? 0u : max(point_key, 1u);
    } else {
      float spacing = unpackHalf2x16(packed & 0xFFFFu).x;
      int exponent = int(floor(log2(spacing * params.culling.y)));
      ivec3 cell = ivec3(floor(p * exp2(float(-exponent))));
      cell_key = mix_bits(uint(cell.x) ^ mix_bits(uint(cell.y) ^ mix_bits(uint(cell.z) ^ mix_bits(uint(exponent + 128) | (level << 8)))));
    }
    cell_key = max(cell_key, 1u);  // 0 marks an empty slot
    uint slot = mix_bits(cell_key ^ 0x9e3779b9u) & (table_size - 1u);
    bool found = false;
    for (uint probe = 0u; probe < probes; ++probe) {
      uint current = phase == 0u ? atomicCompSwap(hash_table[2u * slot], 0u, cell_key) : hash_table[2u * slot];
      if (current == 0u && phase == 0u) current = cell_key;  // this thread claimed the slot
      if (current == cell_key) {
        found = true;
        break;
      }
      if (current == 0u) break;  // phase 1: the cell was never inserted
      slot = (slot + 1u) & (table_size - 1u);
    }
    if (phase == 0u) {
      if (found) atomicMax(hash_table[2u * slot + 1u], ~point_key);  // the smallest key, stored inverted
      continue;
    }
    if (owner) {  // a lattice sample's owner: always kept, it only culls the others
      append_point(level, p, packed);
    } else if (!found) {  // no slot within the probes: kept, and counted
      atomicAdd(counters[PENUMBRA_COUNTER_PROBE_FULL], 1u);
      append_point(level, p, packed);
    } else if (hash_table[2u * slot + 1u] == ~point_key) {
      append_point(level, p, packed);
    } else {
      atomicAdd(counters[PENUMBRA_COUNTER_CULLED + level], 1u);
    }
  }
}
