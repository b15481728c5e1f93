#include "fg/resources.h"

namespace penumbra::fg {

ResourceState ResourceState::of(Use use, Stage stage) {
  return ResourceState{use_bit(use), stage == Stage::None ? default_stage(use) : stage, layout_for(use)};
}

bool ResourceState::writes() const {
  for (Use u : {Use::StorageWrite, Use::ColorAttachment, Use::DepthAttachmentWrite, Use::TransferDst}) {
    if (has_use(uses, u)) return true;
  }
  return false;
}

bool is_write(Use use) { return ResourceState{use_bit(use), Stage::None, Layout::Undefined}.writes(); }

bool valid_for_image(Use use) {
  switch (use) {
    case Use::StorageRead:
    case Use::StorageWrite:
    case Use::SampledRead:
    case Use::ColorAttachment:
    case Use::DepthAttachmentWrite:
    case Use::DepthAttachmentRead:
    case Use::TransferSrc:
    case Use::TransferDst:
    case Use::Present: return true;
    default: return false;
  }
}

bool valid_for_buffer(Use use) {
  switch (use) {
    case Use::VertexBuffer:
    case Use::IndexBuffer:
    case Use::IndirectBuffer:
    case Use::UniformBuffer:
    case Use::StorageRead:
    case Use::StorageWrite:
    case Use::TransferSrc:
    case Use::TransferDst:
    case Use::HostRead: return true;
    default: return false;
  }
}

Layout layout_for(Use use) {
  switch (use) {
    case Use::SampledRead: return Layout::ShaderReadOnly;
    case Use::StorageRead:
    case Use::StorageWrite: return Layout::General;
    case Use::ColorAttachment: return Layout::ColorAttachment;
    case Use::DepthAttachmentWrite: return Layout::DepthAttachment;
    case Use::DepthAttachmentRead: return Layout::DepthReadOnly;
    case Use::TransferSrc: return Layout::TransferSrc;
    case Use::TransferDst: return Layout::TransferDst;
    case Use::Present: return Layout::Present;
    default: return Layout::Undefined;
  }
}

Stage default_stage(Use use) {
  switch (use) {
    case Use::VertexBuffer:
    case Use::IndexBuffer: return Stage::VertexInput;
    case Use::IndirectBuffer: return Stage::DrawIndirect;
    case Use::ColorAttachment: return Stage::ColorOutput;
    case Use::DepthAttachmentWrite:
    case Use::DepthAttachmentRead: return Stage::DepthTests;
    case Use::TransferSrc:
    case Use::TransferDst: return Stage::Transfer;
    case Use::HostRead: return Stage::Host;
    default: return Stage::None;  // shader uses (and Present, which waits for nothing after it)
  }
}

const char* to_string(Format f) {
  switch (f) {
    case Format::Undefined: return "Undefined";
    case Format::RGBA8Unorm: return "RGBA8Unorm";
    case Format::RGBA8Srgb: return "RGBA8Srgb";
    case Format::BGRA8Unorm: return "BGRA8Unorm";
    case Format::BGRA8Srgb: return "BGRA8Srgb";
    case Format::RGBA16F: return "RGBA16F";
    case Format::RGBA32F: return "RGBA32F";
    case Format::RG16F: return "RG16F";
    case Format::R16F: return "R16F";
    case Format::R32F: return "R32F";
    case Format::R32UI: return "R32UI";
    case Format::D32F: return "D32F";
  }
  return "?";
}

const char* to_string(Use u) {
  switch (u) {
    case Use::VertexBuffer: return "VertexBuffer";
    case Use::IndexBuffer: return "IndexBuffer";
    case Use::IndirectBuffer: return "IndirectBuffer";
    case Use::UniformBuffer: return "UniformBuffer";
    case Use::StorageRead: return "StorageRead";
    case Use::StorageWrite: return "StorageWrite";
    case Use::SampledRead: return "SampledRead";
    case Use::ColorAttachment: return "ColorAttachment";
    case Use::DepthAttachmentWrite: return "DepthAttachmentWrite";
    case Use::DepthAttachmentRead: return "DepthAttachmentRead";
    case Use::TransferSrc: return "TransferSrc";
    case Use::TransferDst: return "TransferDst";
    case Use::Present: return "Present";
    case Use::HostRead: return "HostRead";
  }
  return "?";
}

const char* to_string(Layout l) {
  switch (l) {
    case Layout::Undefined: return "Undefined";
    case Layout::ColorAttachment: return "ColorAttachment";
    case Layout::DepthAttachment: return "DepthAttachment";
    case Layout::DepthReadOnly: return "DepthReadOnly";
    case Layout::ShaderReadOnly: return "ShaderReadOnly";
    case Layout::General: return "General";
    case Layout::TransferSrc: return "TransferSrc";
    case Layout::TransferDst: return "TransferDst";
    case Layout::Present: return "Present";
  }
  return "?";
}

std::string to_string(Stage s) {
  static constexpr const char* kNames[] = {"DrawIndirect", "VertexInput", "Vertex",  "Geometry", "Fragment",
                                           "DepthTests",   "ColorOutput", "Compute", "Transfer", "Host"};
  std::string out;
  for (unsigned bit = 0; bit < std::size(kNames); ++bit) {
    if ((static_cast<uint32_t>(s) & (1u << bit)) == 0) continue;
    if (!out.empty()) out += '|';
    out += kNames[bit];
  }
  return out.empty() ? "None" : out;
}

std::string describe_uses(UseMask m) {
  std::string out;
  for (int i = 0; i < kUseCount; ++i) {
    if (!has_use(m, static_cast<Use>(i))) continue;
    if (!out.empty()) out += '|';
    out += to_string(static_cast<Use>(i));
  }
  return out.empty() ? "none" : out;
}

std::string describe(const ImageDesc& d) {
  std::string out = std::to_string(d.width) + "x" + std::to_string(d.height);
  if (d.layers != 1) out += "x" + std::to_string(d.layers);
  out += std::string(" ") + to_string(d.format);
  if (d.mip_levels != 1) out += " mips=" + std::to_string(d.mip_levels);
  if (d.samples != 1) out += " samples=" + std::to_string(d.samples);
  return out;
}

std::string describe(const BufferDesc& d) { return std::to_string(d.size) + " bytes"; }

std::string describe(const ResourceState& s, bool is_image) {
  std::string out = describe_uses(s.uses) + "@" + to_string(s.stages);
  if (is_image) out += std::string("/") + to_string(s.layout);
  return out;
}

}  // namespace penumbra::fg
