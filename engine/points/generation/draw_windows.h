#pragma once
// A draw's triangles as the point generation reads them: its vertices and
// indices bound as storage-buffer windows of at most maxStorageBufferRange
// bytes each, and its triangles split into pieces that fit one dispatch
// (PENUMBRA_MAX_DISPATCH_GROUPS workgroups) and one index window. So a scene
// past those limits (a 16 M-triangle scene's index buffer is 192 MB; a draw of
// 4.2 M triangles would need 65,536 workgroups) still makes its points.
#include <cstdint>
#include <optional>
#include <vector>

namespace penumbra::points {

struct DrawPiece {
  uint32_t first_triangle = 0;  // within the draw
  uint32_t triangles = 0;
};

// A piece's bindings: byte offsets and ranges into the vertex and index
// buffers, and the push constants' first index and vertex offset relative to them.
struct DrawWindow {
  uint64_t vertex_offset_bytes = 0, vertex_range = 0;
  uint64_t index_offset_bytes = 0, index_range = 0;
  uint32_t first_index = 0;    // in the index window
  int32_t vertex_offset = 0;   // in the vertex window
};

struct BindingLimits {
  uint64_t max_range = 0;      // maxStorageBufferRange
  uint64_t alignment = 0;      // minStorageBufferOffsetAlignment
  uint32_t max_groups = 0;     // workgroups of one dispatch
  uint32_t group_size = 0;     // triangles a workgroup
};

// The pieces of a draw of `triangles` triangles.
std::vector<DrawPiece> draw_pieces(uint32_t triangles, const BindingLimits& limits);

// The windows of one piece of a draw (its first index, vertex offset and
// vertex count into buffers of the given sizes; vertex_stride bytes a vertex).
// nullopt when the draw's vertices do not fit one window.
std::optional<DrawWindow> draw_window(uint32_t first_index, int32_t vertex_offset, uint64_t vertex_count,
                                      const DrawPiece& piece, uint64_t vertex_buffer_bytes, uint64_t index_buffer_bytes,
                                      uint32_t vertex_stride, const BindingLimits& limits);

}  // namespace penumbra::points
