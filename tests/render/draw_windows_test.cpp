// VIR generation's draws in pieces and windows (points/generation/draw_windows.h): a
// draw past one dispatch or one storage binding is cut into pieces that
// cover every triangle once, each bound through windows that hold it.
#include "points/generation/draw_windows.h"

#include <gtest/gtest.h>

namespace penumbra::points {
namespace {

constexpr uint32_t kStride = 24;  // PENUMBRA_VERTEX_STRIDE
constexpr BindingLimits kLavapipe{128ull << 20, 16, 65535, 64};

TEST(DrawWindows, PiecesCoverEveryTriangleOnceWithinTheLimits) {
  // 4.64 M triangles (the 16 M scene's ground): over 65,535 groups of 64.
  const uint32_t triangles = 4'639'058;
  const std::vector<DrawPiece> pieces = draw_pieces(triangles, kLavapipe);
  ASSERT_EQ(pieces.size(), 2u);
  uint32_t next = 0;
  for (const DrawPiece& p : pieces) {
    EXPECT_EQ(p.first_triangle, next);
    EXPECT_LE((p.triangles + 63) / 64, 65535u);
    EXPECT_LE(uint64_t{p.triangles} * 12 + 16, kLavapipe.max_range);
    next += p.triangles;
  }
  EXPECT_EQ(next, triangles);
  EXPECT_EQ(draw_pieces(100, kLavapipe).size(), 1u);
  EXPECT_TRUE(draw_pieces(0, kLavapipe).empty());
  // A small binding limit cuts by range instead: 1,200 bytes hold 98 triangles after an alignment.
  const std::vector<DrawPiece> small = draw_pieces(1000, {1200, 16, 65535, 64});
  EXPECT_EQ(small.front().triangles, 98u);
}

TEST(DrawWindows, WindowsStartAlignedAndHoldThePiece) {
  const uint64_t index_bytes = 192'000'000, vertex_bytes = 200'000'000;
  const uint32_t first_index = 30'000'001;  // 120 MB in: past one binding from 0
  const int32_t vertex_offset = 5'000'003;
  const DrawPiece piece{10, 1000};
  const auto w = draw_window(first_index, vertex_offset, 2000, piece, vertex_bytes, index_bytes, kStride, kLavapipe);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->index_offset_bytes % 16, 0u);
  EXPECT_EQ(w->index_offset_bytes + uint64_t{w->first_index} * 4, (uint64_t{first_index} + 30) * 4);
  EXPECT_LE(uint64_t{w->first_index} * 4 + 1000 * 12, w->index_range);
  EXPECT_LE(w->index_offset_bytes + w->index_range, index_bytes);
  EXPECT_LE(w->index_range, kLavapipe.max_range);
  EXPECT_EQ(w->vertex_offset_bytes % 16, 0u);
  EXPECT_EQ(w->vertex_offset_bytes % kStride, 0u);
  EXPECT_EQ(w->vertex_offset_bytes + uint64_t(w->vertex_offset) * kStride, uint64_t{5'000'003} * kStride);
  EXPECT_LE(uint64_t(w->vertex_offset + 2000) * kStride, w->vertex_range);
  EXPECT_LE(w->vertex_range, kLavapipe.max_range);
  // A GPU's 256-byte alignment: still whole vertices.
  const auto g = draw_window(first_index, vertex_offset, 2000, piece, vertex_bytes, index_bytes, kStride,
                             {128ull << 20, 256, 65535, 64});
  ASSERT_TRUE(g);
  EXPECT_EQ(g->vertex_offset_bytes % 256, 0u);
  EXPECT_EQ(g->vertex_offset_bytes + uint64_t(g->vertex_offset) * kStride, uint64_t{5'000'003} * kStride);
}

TEST(DrawWindows, AMeshWhoseVerticesFitNoBindingHasNoWindow) {
  const uint64_t vertices = (128ull << 20) / kStride + 1;
  EXPECT_FALSE(draw_window(0, 0, vertices, {0, 10}, vertices * kStride, 1 << 20, kStride, kLavapipe));
  EXPECT_TRUE(draw_window(0, 0, vertices - 2, {0, 10}, vertices * kStride, 1 << 20, kStride, kLavapipe));
}

}  // namespace
}  // namespace penumbra::points
