#pragma once
// Backend-neutral descriptions of what a frame-graph resource is (format,
// size) and how a pass uses it (Use + Stage, from which the image layout
// follows). The Vulkan backend maps these to VkFormat, VkPipelineStageFlags2,
// VkAccessFlags2 and VkImageLayout; nothing here knows about Vulkan so the
// graph can be compiled and tested without it.
#include <cstdint>
#include <string>

namespace penumbra::fg {

enum class Format : uint8_t {
  Undefined,
  RGBA8Unorm,
  RGBA8Srgb,
  BGRA8Unorm,
  BGRA8Srgb,
  RGBA16F,
  RGBA32F,
  RG16F,
  R16F,
  R32F,
  R32UI,
  D32F,
};
inline constexpr bool is_depth(Format f) { return f == Format::D32F; }
// Bytes per texel, for estimates of what an image takes (plan, overlay).
inline constexpr uint64_t texel_bytes(Format format) {
  switch (format) {
    case Format::Undefined: return 0;
    case Format::R16F: return 2;
    case Format::RGBA8Unorm:
    case Format::RGBA8Srgb:
    case Format::BGRA8Unorm:
    case Format::BGRA8Srgb:
    case Format::RG16F:
    case Format::R32F:
    case Format::R32UI:
    case Format::D32F: return 4;
    case Format::RGBA16F: return 8;
    case Format::RGBA32F: return 16;
  }
  return 0;
}

struct ImageDesc {
  uint32_t width = 1;
  uint32_t height = 1;
  uint32_t layers = 1;  // array layers, e.g. one per shadow view
  Format format = Format::RGBA8Unorm;
  uint32_t mip_levels = 1;
  uint32_t samples = 1;
  bool array_view = false;  // view it as an array even with one layer (shaders that index layers)
  friend bool operator==(const ImageDesc&, const ImageDesc&) = default;
};

// What an image of `desc` takes, every mip level and layer (an estimate:
// tiling and alignment not counted).
inline uint64_t image_bytes(const ImageDesc& desc) {
  uint64_t texels = 0;
  uint64_t width = desc.width, height = desc.height;
  for (uint32_t mip = 0; mip < desc.mip_levels; ++mip) {
    texels += width * height;
    width = width / 2 > 0 ? width / 2 : 1;
    height = height / 2 > 0 ? height / 2 : 1;
  }
  return texels * desc.layers * desc.samples * texel_bytes(desc.format);
}

struct BufferDesc {
  uint64_t size = 0;  // bytes
  friend bool operator==(const BufferDesc&, const BufferDesc&) = default;
};

// How a pass touches a resource. Write uses (StorageWrite, ColorAttachment,
// DepthAttachmentWrite, TransferDst) go through PassBuilder::write() and make a
// new version; the rest through read(). StorageWrite means read-write access
// (atomics, read-modify-write), so the backend should map it to both storage
// read and write access. Present and HostRead only appear in final states
// (FrameGraph::present(), read_back()).
enum class Use : uint8_t {
  VertexBuffer,
  IndexBuffer,
  IndirectBuffer,
  UniformBuffer,
  StorageRead,
  StorageWrite,
  SampledRead,
  ColorAttachment,
  DepthAttachmentWrite,
  DepthAttachmentRead,
  TransferSrc,
  TransferDst,
  Present,
  HostRead,
};
inline constexpr int kUseCount = 14;

// A set of uses: one pass may use a resource several ways (e.g. a buffer as
// IndirectBuffer and StorageRead), and a pool entry is created for the union
// of all uses in a frame (Vulkan wants the usage flags at creation).
using UseMask = uint32_t;
inline constexpr UseMask use_bit(Use u) { return UseMask{1} << static_cast<unsigned>(u); }
inline constexpr bool has_use(UseMask mask, Use u) { return (mask & use_bit(u)) != 0; }

// Pipeline stages where a use happens. Flags: a resource read in the vertex and
// the fragment shader of one pass is Stage::Vertex | Stage::Fragment.
enum class Stage : uint32_t {
  None = 0,  // no stage: "nothing happened before" in a source state, bottom of pipe for Present
  DrawIndirect = 1u << 0,
  VertexInput = 1u << 1,
  Vertex = 1u << 2,
  Geometry = 1u << 3,
  Fragment = 1u << 4,
  DepthTests = 1u << 5,  // early and late fragment tests
  ColorOutput = 1u << 6,
  Compute = 1u << 7,
  Transfer = 1u << 8,
  Host = 1u << 9,
};
inline constexpr Stage operator|(Stage a, Stage b) {
  return static_cast<Stage>(static_cast<uint32_t>(a) | static_cast<uint32_t>(b));
}
inline constexpr Stage operator&(Stage a, Stage b) {
  return static_cast<Stage>(static_cast<uint32_t>(a) & static_cast<uint32_t>(b));
}
inline constexpr Stage& operator|=(Stage& a, Stage b) { return a = a | b; }
inline constexpr bool has_stage(Stage set, Stage s) { return (set & s) != Stage::None; }

// Image layouts, derived from the Use (layout_for); buffers have none.
enum class Layout : uint8_t {
  Undefined,
  ColorAttachment,
  DepthAttachment,
  DepthReadOnly,
  ShaderReadOnly,
  General,
  TransferSrc,
  TransferDst,
  Present,
};

// Where a resource stands between two uses: what touched it (uses, stages) and,
// for images, its layout. Barriers go from one state to another; imported
// resources declare their initial (and optionally final) state.
struct ResourceState {
  UseMask uses = 0;
  Stage stages = Stage::None;
  Layout layout = Layout::Undefined;

  // Nothing pending and contents may be discarded (a freshly acquired
  // swapchain image passes the stage its acquire semaphore is waited at).
  static constexpr ResourceState undefined(Stage wait_stage = Stage::None) {
    return ResourceState{0, wait_stage, Layout::Undefined};
  }
  // The state one use leaves behind; Stage::None picks default_stage(use).
  static ResourceState of(Use use, Stage stage = Stage::None);

  bool writes() const;
  friend bool operator==(const ResourceState&, const ResourceState&) = default;
};

bool is_write(Use use);
bool valid_for_image(Use use);
bool valid_for_buffer(Use use);
// The layout an image must be in for this use; Undefined for buffer-only uses.
Layout layout_for(Use use);
// The stage implied by a use (VertexBuffer -> VertexInput, ColorAttachment ->
// ColorOutput, ...), or Stage::None where the caller must say which shader
// stage (UniformBuffer, StorageRead/Write, SampledRead).
Stage default_stage(Use use);

const char* to_string(Format f);
const char* to_string(Use u);
const char* to_string(Layout l);
std::string to_string(Stage s);        // "Vertex|Fragment", "None"
std::string describe_uses(UseMask m);  // "SampledRead|StorageRead", "none"
std::string describe(const ImageDesc& d);   // "1024x1024x6 D32F"
std::string describe(const BufferDesc& d);  // "65536 bytes"
// "SampledRead@Fragment/ShaderReadOnly" (images) or "StorageRead@Compute" (buffers).
std::string describe(const ResourceState& s, bool is_image);

}  // namespace penumbra::fg
