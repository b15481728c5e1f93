// Images decoded to RGBA8 with stb_image, after the bytes are known to lie
// where they should. A PNG or JPEG that fails to decode is an error (the file
// is corrupt); bytes of no format we know give a warning and an empty image,
// which the renderer replaces with a fallback texture.
#include <cstring>

#include <stb_image.h>

#include "scene/accessor_decode.h"
#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

enum class Format { Png, Jpeg, Unknown };

std::string reason() {
  const char* r = stbi_failure_reason();
  return r ? r : "unknown reason";
}

Format sniff(std::span<const uint8_t> b) {
  static const uint8_t png[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (b.size() >= 8 && std::memcmp(b.data(), png, 8) == 0) return Format::Png;
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return Format::Jpeg;
  return Format::Unknown;
}

// stb_image grows its buffer to each PNG chunk's declared length before it
// reads the chunk, so a 100-byte file can ask for a gigabyte: every chunk
// must fit in the bytes we actually have.
bool png_chunks_fit(std::span<const uint8_t> b) {
  size_t at = 8;
  while (b.size() - at >= 12) {
    const uint64_t length = (uint64_t(b[at]) << 24) | (uint64_t(b[at + 1]) << 16) | (uint64_t(b[at + 2]) << 8) | b[at + 3];
    if (length > b.size() - at - 12) return false;
    if (std::memcmp(b.data() + at + 4, "IEND", 4) == 0) return true;
    at += 12 + size_t(length);
  }
  return false;
}

void decode(const ImportContext& ctx, std::span<const uint8_t> bytes, Image& out, const std::string& where) {
  if (bytes.empty()) {
    ctx.warn(where, "no image data could be read; using an empty image");
    return;
  }
  if (sniff(bytes) == Format::Unknown) {
    ctx.warn(where, "image data is neither PNG nor JPEG; using an empty image");
    return;
  }
  if (bytes.size() > size_t(INT32_MAX)) ctx.fail(where, "image data is too large");
  if (sniff(bytes) == Format::Png && !png_chunks_fit(bytes)) ctx.fail(where, "corrupt PNG (a chunk runs past the end of the data)");
  const int size = static_cast<int>(bytes.size());
  int w = 0, h = 0, comp = 0;
  if (!stbi_info_from_memory(bytes.data(), size, &w, &h, &comp) || w <= 0 || h <= 0)
    ctx.fail(where, "corrupt image data (" + reason() + ")");
  if (uint64_t(w) * uint64_t(h) > ctx.options.max_image_pixels)
    ctx.fail(where, std::to_string(w) + "x" + std::to_string(h) + " pixels is over the cap of " + std::to_string(ctx.options.max_image_pixels));
  stbi_uc* pixels = stbi_load_from_memory(bytes.data(), size, &w, &h, &comp, 4);
  if (!pixels) ctx.fail(where, "corrupt image data (" + reason() + ")");
  out.width = uint32_t(w);
  out.height = uint32_t(h);
  out.rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
  stbi_image_free(pixels);
}

}  // namespace

void import_images(const ImportContext& ctx, Asset& asset) {
  for (size_t i = 0; i < ctx.model.images.size(); ++i) {
    const auto& src = ctx.model.images[i];
    const std::string where = "images[" + std::to_string(i) + "]";
    Image image;
    image.name = src.name;
    std::span<const uint8_t> bytes;
    if (src.bufferView >= 0) {
      bytes = buffer_view_bytes(ctx, src.bufferView, where + ".bufferView");
    } else if (const auto it = ctx.images.encoded.find(int(i)); it != ctx.images.encoded.end()) {
      bytes = it->second;
    }
    // A declared type the bytes contradict (the validator's IMAGE_MIME_TYPE_INVALID, an error).
    const Format format = sniff(bytes);
    const std::string& declared = ctx.facts.image_mime_types[i];
    if ((declared == "image/png" && format == Format::Jpeg) || (declared == "image/jpeg" && format == Format::Png) ||
        (!declared.empty() && declared != "image/png" && declared != "image/jpeg" && format != Format::Unknown))
      ctx.fail(where + ".mimeType", "'" + declared + "' but the bytes are a " + (format == Format::Png ? "PNG" : "JPEG"));
    decode(ctx, bytes, image, where);
    asset.images.push_back(std::move(image));
  }
}

}  // namespace penumbra::scene::detail
