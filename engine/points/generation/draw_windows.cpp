#include "points/generation/draw_windows.h"

#include <algorithm>
#include <numeric>

namespace penumbra::points {

std::vector<DrawPiece> draw_pieces(uint32_t triangles, const BindingLimits& limits) {
  // A piece's indices, 12 bytes a triangle, fit a window that starts up to
  // one alignment before them.
  const uint64_t by_range = (limits.max_range - std::min(limits.max_range, limits.alignment)) / 12;
  const uint64_t by_groups = uint64_t{limits.max_groups} * limits.group_size;
  const auto most = static_cast<uint32_t>(std::max<uint64_t>(1, std::min(by_range, by_groups)));
  std::vector<DrawPiece> pieces;
  for (uint32_t first = 0; first < triangles; first += std::min(most, triangles - first))
    pieces.push_back({first, std::min(most, triangles - first)});
  return pieces;
}

std::optional<DrawWindow> draw_window(uint32_t first_index, int32_t vertex_offset, uint64_t vertex_count,
                                      const DrawPiece& piece, uint64_t vertex_buffer_bytes, uint64_t index_buffer_bytes,
                                      uint32_t vertex_stride, const BindingLimits& limits) {
  DrawWindow w;
  const uint64_t alignment = std::max<uint64_t>(limits.alignment, 4);
  // Indices: the window starts at the piece's first index, aligned down.
  const uint64_t first_byte = (uint64_t{first_index} + uint64_t{piece.first_triangle} * 3) * 4;
  w.index_offset_bytes = first_byte / alignment * alignment;
  w.index_range = std::min(index_buffer_bytes - w.index_offset_bytes, limits.max_range);
  w.first_index = static_cast<uint32_t>((first_byte - w.index_offset_bytes) / 4);
  if (uint64_t{w.first_index} * 4 + uint64_t{piece.triangles} * 12 > w.index_range) return std::nullopt;
  // Vertices: the window starts at a whole vertex and an aligned byte, so
  // the offset inside it is a whole number of vertices.
  const uint64_t step = std::lcm(uint64_t{vertex_stride}, alignment);
  const uint64_t vertex_byte = uint64_t(std::max(vertex_offset, 0)) * vertex_stride;
  w.vertex_offset_bytes = vertex_byte / step * step;
  w.vertex_range = std::min(vertex_buffer_bytes - w.vertex_offset_bytes, limits.max_range);
  w.vertex_offset = static_cast<int32_t>((vertex_byte - w.vertex_offset_bytes) / vertex_stride);
  if (uint64_t(w.vertex_offset) * vertex_stride + vertex_count * vertex_stride > w.vertex_range) return std::nullopt;
  return w;
}

}  // namespace penumbra::points
