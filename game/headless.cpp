#include "core/log.h"
#include "game/demo.h"
#include "game/demo_common.h"
#include "gpu/readback.h"

namespace penumbra::game {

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
    auto loop = render::FrameLoop::create(*device.value(), loop_options(options, 1));
    if (!loop) return finish_run(recorder.stats(), *device.value(), loop.error());
    const uint64_t frames = options.frames.value_or(60);
    for (uint64_t i = 0; i < frames && status; ++i) {
      recorder.frame_started();
      status = loop.value()->render_offscreen();
      loop.value()->backend().wait_all();
      recorder.frame_finished(loop.value()->graph());
    }
    if (status && !options.capture_path.empty()) {
      status = write_png(options.capture_path, loop.value()->width(), loop.value()->height(),
                         loop.value()->read_pixels());
      if (status) PENUMBRA_INFO("wrote %s", options.capture_path.c_str());
    }
    if (status && !options.sampling_view_path.empty()) {
      uint32_t size = 0;
      const std::vector<uint8_t> view = loop.value()->read_sampling_view(&size);
      if (view.empty()) {
        status = Error{"--sampling-view: no sampling-rate view was made (it needs --technique vir)"};
      } else {
        status = write_png(options.sampling_view_path, size, size, view);
        if (status) PENUMBRA_INFO("wrote %s", options.sampling_view_path.c_str());
      }
    }
    if (status) status = recorder.finish(*loop.value());
  }
  return finish_run(recorder.stats(), *device.value(), status);
}

}  // namespace penumbra::game
