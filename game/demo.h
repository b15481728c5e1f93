#pragma once
// The demo's two ways to run: headless (offscreen frames, readback) and
// windowed (GLFW window and swapchain). Both end with the summary line.
#include "game/options.h"

namespace penumbra::game {

int run_headless(const DemoOptions& options);
// Returns -1 when no window can be opened (no display), so main falls back to headless.
int run_windowed(const DemoOptions& options);

}  // namespace penumbra::game
