#include "render/readback_pass.h"

#include <string>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/debug_label.h"

namespace penumbra::render {

void ensure_readback_buffer(Device& device, Buffer& buffer, VkDeviceSize size, const char* name) {
  if (buffer.buffer && buffer.size == size) return;
  if (buffer.buffer) {
    vkDeviceWaitIdle(device.device);  // only on a size change
    destroy_buffer(device, buffer);
  }
  buffer = create_buffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  name_object(device, buffer.buffer, name);
}

void add_image_readback(fg::FrameGraph& graph, const char* pass, fg::ImageHandle image, const Buffer& host,
                        VkImageAspectFlags aspect) {
  const fg::ImageDesc desc = graph.desc(image);
  fg::BufferHandle target = graph.import_buffer(std::string(pass) + "_host", {host.size},
                                                fg_vulkan::physical_handle(host), fg::ResourceState::undefined());
  struct Copy { fg::ImageHandle image; fg::BufferHandle host; };
  const Copy& copy = graph.add_pass<Copy>(
      pass,
      [&](fg::PassBuilder& b, Copy& d) {
        d.image = b.read(image, fg::Use::TransferSrc);
        d.host = b.write(target, fg::Use::TransferDst);
      },
      [desc, aspect](const Copy& d, fg::PassContext& pass_ctx) {
        const fg_vulkan::VkPass ctx(pass_ctx);
        VkBufferImageCopy region{};
        region.imageSubresource = {aspect, 0, 0, desc.layers};
        region.imageExtent = {desc.width, desc.height, 1};
        vkCmdCopyImageToBuffer(ctx.cmd(),
                               ctx.image(d.image).image,
                               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               ctx.buffer(d.host).buffer, 1, &region);
      });
  graph.read_back(copy.host);
}

}  // namespace penumbra::render
