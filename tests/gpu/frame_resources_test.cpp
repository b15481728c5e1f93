// The backend's per-slot frame resources (fg_vulkan/frame_resources.h): the
// upload ring hands out aligned, disjoint spans that keep their bytes for the
// whole frame, even past the ring's size; the slot's next frame gets them
// back and one buffer of the size the last frame needed; the descriptor
// arena grows past one pool. VulkanBackend recycles a slot once per frame,
// however often the frame acquires it. GPU tests: lavapipe under validation.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "fg_vulkan/frame_resources.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/descriptors.h"
#include "gpu/shader_reflection.h"
#include "gpu/testing/gpu_test_fixture.h"

namespace penumbra::fg_vulkan {
namespace {

class FrameResourcesTest : public GpuTest {};

TEST_F(FrameResourcesTest, SpansAreAlignedDisjointAndKeepTheirBytesPastTheRingsSize) {
  FrameResources frame(device(), 1024);
  const VkDeviceSize alignment = std::max<VkDeviceSize>(device().limits.minUniformBufferOffsetAlignment,
                                                        device().limits.minStorageBufferOffsetAlignment);
  std::vector<UploadSpan> spans;
  std::vector<std::vector<uint8_t>> written;
  for (uint32_t i = 0; i < 40; ++i) {  // 40 x 100 bytes: past the first 1 KiB
    std::vector<uint8_t> bytes(100, static_cast<uint8_t>(i + 1));
    spans.push_back(frame.upload(bytes.data(), bytes.size()));
    written.push_back(bytes);
  }
  for (size_t i = 0; i < spans.size(); ++i) {
    EXPECT_EQ(spans[i].offset % alignment, 0u) << i;
    EXPECT_LE(spans[i].offset + spans[i].size, spans[i].buffer->size) << i;
    EXPECT_EQ(std::memcmp(spans[i].mapped, written[i].data(), written[i].size()), 0) << "span " << i << " moved";
    for (size_t j = 0; j < i; ++j) {
      if (spans[i].buffer != spans[j].buffer) continue;
      EXPECT_TRUE(spans[i].offset >= spans[j].offset + spans[j].size ||
                  spans[j].offset >= spans[i].offset + spans[i].size)
          << i << " overlaps " << j;
    }
  }
  EXPECT_NE(spans.front().buffer, spans.back().buffer) << "the overflow went into another buffer";
  const VkDeviceSize needed = frame.bytes_used();
  frame.recycle();
  EXPECT_EQ(frame.bytes_used(), 0u);
  EXPECT_GE(frame.bytes_reserved(), needed) << "the next frame fits in one buffer";
  const UploadSpan first = frame.allocate(100);
  for (uint32_t i = 0; i < 39; ++i) EXPECT_EQ(frame.allocate(100).buffer, first.buffer) << "one buffer holds the frame";
}

TEST_F(FrameResourcesTest, TheBackendRecyclesASlotOncePerFrame) {
  VulkanBackend backend(device(), BackendOptions{.frames_in_flight = 2});
  const uint32_t slot = backend.acquire_frame_slot(0);
  FrameResources& resources = backend.frame_resources(slot);
  const uint32_t value = 0xC0FFEEu;
  const UploadSpan span = resources.upload(&value, sizeof(value));
  EXPECT_EQ(backend.acquire_frame_slot(0), slot) << "the same frame acquires again";
  EXPECT_EQ(std::memcmp(span.mapped, &value, sizeof(value)), 0) << "and keeps what it wrote";
  EXPECT_GT(resources.bytes_used(), 0u);
  EXPECT_NE(backend.acquire_frame_slot(1), slot);
  EXPECT_GT(resources.bytes_used(), 0u) << "frame 1 has the other slot";
  EXPECT_EQ(backend.acquire_frame_slot(2), slot);
  EXPECT_EQ(resources.bytes_used(), 0u) << "frame 2 gets the slot back, recycled";
}

TEST_F(FrameResourcesTest, WithPushDescriptorsThereIsNoArena) {
  ASSERT_TRUE(device().extensions.push_descriptor);
  FrameResources frame(device());
  EXPECT_EQ(frame.descriptors(), nullptr);
}

class FrameResourcesWithoutPushTest : public GpuTest {
  DeviceOptions device_options() const override {
    DeviceOptions options = GpuTest::device_options();
    options.use_push_descriptors = false;
    return options;
  }
};

// More sets in one frame than one pool is made for (64): on a driver that
// enforces maxSets the arena takes another pool (lavapipe does not enforce it,
// so here they come from the first); every allocation succeeds, in frame
// after frame, and a recycle starts again at the first pool.
TEST_F(FrameResourcesWithoutPushTest, ManySetsAFrameAllocateAndARecycleFreesThem) {
  FrameResources frame(device());
  ASSERT_NE(frame.descriptors(), nullptr);
  const std::string shaders[] = {"fill.comp"};
  auto layout = create_reflected_layout(device(), shaders);
  ASSERT_TRUE(layout) << layout.error().message;
  size_t pools = 0;
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 200; ++i)
      EXPECT_NE(allocate_descriptor_set(device(), *frame.descriptors(), layout.value()), VK_NULL_HANDLE);
    if (round == 0) pools = frame.descriptors()->pools.size();
    EXPECT_EQ(frame.descriptors()->pools.size(), pools) << "later frames reuse the first frame's pools";
    frame.recycle();
    EXPECT_EQ(frame.descriptors()->current, 0u);
  }
  std::printf("200 sets a frame took %zu pool(s) of 64 on this driver\n", pools);
  destroy_descriptor_layout(device(), layout.value());
}

}  // namespace
}  // namespace penumbra::fg_vulkan
