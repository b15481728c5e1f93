#include "fg_test_util.h"

#include "support/golden.h"

namespace penumbra::fg::testing {

void expect_golden(const std::string& name, const std::string& actual) {
  test_support::expect_matches_golden(std::string(PENUMBRA_FG_GOLDEN_DIR) + "/" + name, actual);
}

void build_first_frame(FrameGraph& graph, bool shadows) {
  const ImageDesc screen{.width = 1280, .height = 720, .format = Format::BGRA8Srgb};
  const ImageHandle swapchain =
      graph.import_image("swapchain", screen, 0xAA00, ResourceState::undefined(Stage::ColorOutput));
  // Persistent geometry: stays a vertex buffer from frame to frame.
  const BufferHandle vertices = graph.import_buffer("scene_vertices", BufferDesc{1 << 20}, 0xBB00,
                                                    ResourceState::of(Use::VertexBuffer),
                                                    ResourceState::of(Use::VertexBuffer));

  struct Upload { BufferHandle constants; };
  const Upload& upload = graph.add_pass<Upload>(
      "upload_constants",
      [&](PassBuilder& b, Upload& d) {
        d.constants = b.write(b.create_buffer("frame_constants", BufferDesc{256}), Use::TransferDst);
      },
      kNoExecute);
  const BufferHandle constants = upload.constants;

  struct Depth { BufferHandle constants, vertices; ImageHandle depth; };
  const Depth& prepass = graph.add_pass<Depth>(
      "depth_prepass",
      [&](PassBuilder& b, Depth& d) {
        d.constants = b.read(constants, Use::UniformBuffer, Stage::Vertex);
        d.vertices = b.read(vertices, Use::VertexBuffer);
        const ImageDesc desc{.width = 1280, .height = 720, .format = Format::D32F};
        d.depth = b.write(b.create_image("depth", desc), Use::DepthAttachmentWrite);
      },
      kNoExecute);

  const Depth& shadow = graph.add_pass<Depth>(
      "shadow_map",
      [&](PassBuilder& b, Depth& d) {
        d.constants = b.read(constants, Use::UniformBuffer, Stage::Vertex);
        d.vertices = b.read(vertices, Use::VertexBuffer);
        const ImageDesc desc{.width = 2048, .height = 2048, .format = Format::D32F};
        d.depth = b.write(b.create_image("shadow_map", desc), Use::DepthAttachmentWrite);
      },
      kNoExecute);

  struct Shade { BufferHandle constants, vertices; ImageHandle depth, shadow, color; };
  const Shade& shade = graph.add_pass<Shade>(
      "shading",
      [&](PassBuilder& b, Shade& d) {
        d.constants = b.read(constants, Use::UniformBuffer, Stage::Vertex | Stage::Fragment);
        d.vertices = b.read(vertices, Use::VertexBuffer);
        d.depth = b.read(prepass.depth, Use::DepthAttachmentRead);
        if (shadows) d.shadow = b.read(shadow.depth, Use::SampledRead, Stage::Fragment);
        d.color = b.write(swapchain, Use::ColorAttachment);
      },
      kNoExecute);

  struct Debug { ImageHandle depth, view; };
  graph.add_pass<Debug>(
      "debug_overlay",
      [&](PassBuilder& b, Debug& d) {
        d.depth = b.read(prepass.depth, Use::SampledRead, Stage::Fragment);
        const ImageDesc desc{.width = 640, .height = 360, .format = Format::RGBA8Unorm};
        d.view = b.write(b.create_image("debug_view", desc), Use::ColorAttachment);
      },
      kNoExecute);

  graph.present(shade.color);
}

}  // namespace penumbra::fg::testing
