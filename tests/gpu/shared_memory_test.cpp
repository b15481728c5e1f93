// Memory groups on the device (fg/transient_assignment.cpp, VulkanBackend::
// create_sharing_memory): an image and a buffer of different descriptions
// whose lifetimes follow each other are bound to one VkDeviceMemory, and each
// still holds what its own pass wrote when the next reads it, frame after
// frame with two frames in flight; ones whose lifetimes overlap get memory of
// their own. GPU tests: lavapipe under validation (and synchronization
// validation in gpu_tests_sync_validation, where it runs).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "fg/frame_graph.h"
#include "fg/plan_dump.h"
#include "fg_vulkan/vulkan_backend.h"
#include "gpu/buffer.h"
#include "gpu/testing/gpu_test_fixture.h"

namespace penumbra::fg_vulkan {
namespace {

class SharedMemoryTest : public GpuTest {};

constexpr uint32_t kSide = 32;
constexpr VkDeviceSize kBytes = kSide * kSide * sizeof(float);

// fill_image (a transient image cleared to `image_value`) -> copy into
// `image_out`; then fill_buffer (a transient buffer filled with
// `buffer_value`) -> copy into `buffer_out`. With `overlap` the buffer's pass
// also reads the image, so the two live at once.
void add_passes(fg::FrameGraph& graph, const Buffer& image_out, const Buffer& buffer_out, float image_value,
                float buffer_value, bool overlap) {
  const fg::ResourceState none = fg::ResourceState::undefined();
  const fg::BufferHandle image_host =
      graph.import_buffer("image_out", {kBytes}, physical_handle(image_out), none);
  const fg::BufferHandle buffer_host =
      graph.import_buffer("buffer_out", {kBytes}, physical_handle(buffer_out), none);
  struct Fill { fg::ImageHandle image; };
  const Fill& fill = graph.add_pass<Fill>(
      "fill_image",
      [&](fg::PassBuilder& b, Fill& d) {
        d.image = b.write(b.create_image("shared_image", {kSide, kSide, 1, fg::Format::R32F}), fg::Use::TransferDst);
      },
      [image_value](const Fill& d, fg::PassContext& pass) {
        const VkPass ctx(pass);
        const VkClearColorValue value{{image_value, 0.0f, 0.0f, 0.0f}};
        const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(ctx.cmd(), ctx.image(d.image).image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &all);
      });
  struct Copy { fg::ImageHandle image; fg::BufferHandle out; };
  const Copy& copy = graph.add_pass<Copy>(
      "copy_image",
      [&](fg::PassBuilder& b, Copy& d) {
        d.image = b.read(fill.image, fg::Use::TransferSrc);
        d.out = b.write(image_host, fg::Use::TransferDst);
      },
      [](const Copy& d, fg::PassContext& pass) {
        const VkPass ctx(pass);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {kSide, kSide, 1};
        vkCmdCopyImageToBuffer(ctx.cmd(), ctx.image(d.image).image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               ctx.buffer(d.out).buffer, 1, &region);
      });
  graph.read_back(copy.out);
  struct FillBuffer { fg::ImageHandle image; fg::BufferHandle buffer; };
  const FillBuffer& fill_buffer = graph.add_pass<FillBuffer>(
      "fill_buffer",
      [&](fg::PassBuilder& b, FillBuffer& d) {
        if (overlap) d.image = b.read(fill.image, fg::Use::TransferSrc);
        d.buffer = b.write(b.create_buffer("shared_buffer", {kBytes / 2}), fg::Use::TransferDst);
      },
      [buffer_value](const FillBuffer& d, fg::PassContext& pass) {
        const VkPass ctx(pass);
        uint32_t bits = 0;
        std::memcpy(&bits, &buffer_value, sizeof(bits));
        vkCmdFillBuffer(ctx.cmd(), ctx.buffer(d.buffer).buffer, 0, VK_WHOLE_SIZE, bits);
      });
  struct CopyBuffer { fg::BufferHandle buffer, out; };
  const CopyBuffer& copy_buffer = graph.add_pass<CopyBuffer>(
      "copy_buffer",
      [&](fg::PassBuilder& b, CopyBuffer& d) {
        d.buffer = b.read(fill_buffer.buffer, fg::Use::TransferSrc);
        d.out = b.write(buffer_host, fg::Use::TransferDst);
      },
      [](const CopyBuffer& d, fg::PassContext& pass) {
        const VkPass ctx(pass);
        const VkBufferCopy region{0, 0, kBytes / 2};
        vkCmdCopyBuffer(ctx.cmd(), ctx.buffer(d.buffer).buffer, ctx.buffer(d.out).buffer, 1, &region);
      });
  graph.read_back(copy_buffer.out);
}

std::vector<float> floats(const Buffer& buffer, VkDeviceSize bytes) {
  std::vector<float> out(bytes / sizeof(float));
  std::memcpy(out.data(), buffer.mapped, bytes);
  return out;
}

TEST_F(SharedMemoryTest, AnImageAndABufferWhoseLifetimesFollowShareOneAllocation) {
  for (const bool overlap : {false, true}) {
    SCOPED_TRACE(overlap ? "overlapping" : "one after the other");
    VulkanBackend backend(device(), BackendOptions{.frames_in_flight = 2});
    Buffer image_out = create_buffer(device(), kBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    Buffer buffer_out = create_buffer(device(), kBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    {
      fg::FrameGraph graph;
      for (int frame = 0; frame < 4; ++frame) {
        graph.reset();
        const float image_value = 1.0f + static_cast<float>(frame), buffer_value = -2.0f - static_cast<float>(frame);
        add_passes(graph, image_out, buffer_out, image_value, buffer_value, overlap);
        ASSERT_TRUE(graph.compile().ok());
        graph.execute(backend);
        backend.wait_all();
        const fg::CompiledGraph& plan = graph.compiled();
        const fg::ResourceInfo& image = plan.resources[2];
        const fg::ResourceInfo& buffer = plan.resources[3];
        ASSERT_EQ(image.name, "shared_image");
        ASSERT_EQ(buffer.name, "shared_buffer");
        const VkDeviceMemory image_memory =
            backend.memory_of(graph.pool().slot(static_cast<uint32_t>(image.pool_slot)).physical);
        const VkDeviceMemory buffer_memory =
            backend.memory_of(graph.pool().slot(static_cast<uint32_t>(buffer.pool_slot)).physical);
        ASSERT_NE(image_memory, VK_NULL_HANDLE);
        EXPECT_EQ(image_memory == buffer_memory, !overlap) << fg::plan_text(graph);
        EXPECT_EQ(plan.aliased_bytes, overlap ? 0u : kBytes / 2);
        for (float v : floats(image_out, kBytes)) ASSERT_EQ(v, image_value) << "frame " << frame;
        for (float v : floats(buffer_out, kBytes / 2)) ASSERT_EQ(v, buffer_value) << "frame " << frame;
      }
      graph.release_transients(backend);
    }
    backend.wait_all();
    destroy_buffer(device(), image_out);
    destroy_buffer(device(), buffer_out);
  }
}

}  // namespace
}  // namespace penumbra::fg_vulkan
