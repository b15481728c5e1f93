#include <cstdio>
#include <limits>

#include "core/log.h"
#include "game/demo.h"
#include "game/demo_common.h"
#include "game/resident_memory.h"
#include "game/session.h"
#include "gpu/readback.h"

namespace penumbra::game {
namespace {

// The last frame's capture `name` (render::FrameLoop::capture) as a PNG.
Status write_capture_png(render::FrameLoop& loop, std::string_view name, const std::string& path) {
  const Result<render::Capture> image = loop.capture(name);
  if (!image) return image.error();
  const render::Capture& c = image.value();
  if (Status written = write_png(path, c.desc.width, c.desc.height, c.bytes); !written) return written;
  PENUMBRA_INFO("wrote %s", path.c_str());
  return Ok{};
}

}  // namespace

int run_headless(const DemoOptions& options) {
  auto device = create_device(device_options(options));
  if (!device) {
    PENUMBRA_ERROR("%s", device.error().message.c_str());
    return 1;
  }
  RunRecorder recorder(options);
  Status status = Ok{};
  {
    // One frame in flight: each frame's GPU times are its own.
    auto created = DemoSession::create(*device.value(), options, 1, /*offscreen=*/true);
    if (!created) return finish_run(recorder.stats(), *device.value(), created.error());
    DemoSession& session = *created.value();
    if (options.overlay) status = session.attach_overlay(nullptr, VK_FORMAT_R8G8B8A8_UNORM);
    if (status && !options.sampling_view_path.empty()) status = session.loop().set_capture("sampling_view");
    // A script runs to its end (or its quit) unless --frames says otherwise.
    const uint64_t frames = options.frames.value_or(
        options.script_path.empty() ? 60 : std::numeric_limits<uint64_t>::max());
    // Growth is measured over the second half of a run of known length.
    MemoryWatch memory(options.frames ? frames / 2 : 200);
    for (uint64_t i = 0; i < frames && status && !session.quit_requested(); ++i) {
      recorder.frame_started();
      session.begin_frame(nullptr, 0.0f);
      render::FrameLoop& loop = session.loop();
      if (const auto size = session.take_resize_request()) loop.set_size(size->x, size->y);
      status = loop.render_offscreen();
      loop.backend().wait_all();
      recorder.frame_finished(loop.graph(), loop.schedule());
      if (status) status = session.end_frame(loop.graph().last_timings());
      memory.frame_finished(i + 1, device_local_heap_report(*device.value()).used);
    }
    render::FrameLoop& loop = session.loop();
    if (status && !options.capture_path.empty()) {
      status = write_capture_png(loop, "color", options.capture_path);
    }
    if (status && !options.sampling_view_path.empty()) {
      status = write_capture_png(loop, "sampling_view", options.sampling_view_path);
      if (!status) status = Error{"--sampling-view: " + status.error().message + "; it needs --technique vir"};
    }
    if (status) status = recorder.finish(loop);
    std::printf("%s\n", memory.line().c_str());
  }
  return finish_run(recorder.stats(), *device.value(), status);
}

}  // namespace penumbra::game
