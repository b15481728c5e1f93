#pragma once
// Declares, during a pass's setup, what the pass reads, writes and creates.
// Every access names a Use (and a shader Stage where the use does not imply
// one), which is all the compiler needs to order passes, cull them and derive
// barriers. read() returns the same handle; write() returns the next version,
// which later passes must use. Writing keeps the previous contents (like a
// load op), so the writer of the previous version stays alive and runs first.
#include <string_view>

#include "fg/handles.h"
#include "fg/resources.h"

namespace penumbra::fg {

class FrameGraph;

class PassBuilder {
 public:
  ImageHandle create_image(std::string_view name, const ImageDesc& desc);
  BufferHandle create_buffer(std::string_view name, const BufferDesc& desc);

  ImageHandle read(ImageHandle image, Use use, Stage stage = Stage::None);
  BufferHandle read(BufferHandle buffer, Use use, Stage stage = Stage::None);
  [[nodiscard]] ImageHandle write(ImageHandle image, Use use, Stage stage = Stage::None);
  [[nodiscard]] BufferHandle write(BufferHandle buffer, Use use, Stage stage = Stage::None);

  // The pass does something outside the graph (writes a file, a query, a host
  // buffer): never cull it.
  void side_effect();

  const ImageDesc& desc(ImageHandle image) const;
  const BufferDesc& desc(BufferHandle buffer) const;

 private:
  friend class FrameGraph;
  PassBuilder(FrameGraph& graph, uint32_t pass) : graph_(graph), pass_(pass) {}
  uint32_t access(ResourceId id, uint32_t version, bool is_image, Use use, Stage stage, bool write);

  FrameGraph& graph_;
  uint32_t pass_;
};

}  // namespace penumbra::fg
