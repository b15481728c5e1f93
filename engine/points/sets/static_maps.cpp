#include "points/sets/static_maps.h"

#include <bit>
#include <cstring>

#include "fg_vulkan/vulkan_backend.h"
#include "gpu/debug_label.h"
#include "lights/hash.h"

namespace penumbra::points {

uint64_t static_maps_key(uint64_t set_key, uint64_t set_generations, std::span<const shader::ShadowView> views,
                         const shader::SplatPush& push) {
  uint64_t h = lights::hash_combine(0x5354415449434d50ull, set_key);
  h = lights::hash_combine(h, set_generations);
  h = lights::hash_combine(h, views.size());
  // Bits, not values: the cached maps must be what a fresh splat would write.
  auto add_floats = [&h](const void* data, size_t bytes) {
    for (size_t i = 0; i + sizeof(uint32_t) <= bytes; i += sizeof(uint32_t)) {
      uint32_t bits;
      std::memcpy(&bits, static_cast<const char*>(data) + i, sizeof(bits));
      h = lights::hash_combine(h, bits);
    }
  };
  add_floats(views.data(), views.size_bytes());
  add_floats(&push.offset, sizeof(push.offset));  // set origin minus camera, and the density
  add_floats(&push.views.z, 2 * sizeof(uint32_t));  // resolution, footprints
  add_floats(&push.source.x, sizeof(uint32_t));     // level
  return h;
}

StaticMaps::~StaticMaps() {
  if (image_.image) destroy_image(device_, image_);
}

void StaticMaps::ensure(uint32_t views, uint32_t resolution) {
  if (image_.image && views_ == views && resolution_ == resolution) return;
  if (image_.image) {
    vkDeviceWaitIdle(device_.device);  // rare (new V or R); earlier frames may still read it
    destroy_image(device_, image_);
  }
  ImageCreateInfo info;
  info.format = VK_FORMAT_R32_UINT;
  info.extent = {resolution, resolution};
  info.layers = views;
  info.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
               VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.view_type = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  image_ = create_image(device_, info);
  name_object(device_, image_.image, "vir_static_maps");
  views_ = views;
  resolution_ = resolution;
  valid_ = false;
}

void StaticMaps::splatting(uint64_t key) {
  key_ = key;
  valid_ = true;
  ++splats_;
}

fg::ImageHandle StaticMaps::import(fg::FrameGraph& graph) {
  fg::ImageDesc desc{resolution_, resolution_, views_, fg::Format::R32UI};
  desc.array_view = true;
  // A persistent resource: the graph carries its state from frame to frame,
  // and starts it undefined once ensure() has made a new image of another size.
  return graph.import_persistent_image("vir_static_maps", desc, fg_vulkan::physical_handle(image_));
}

}  // namespace penumbra::points
