#pragma once
// The overlay's two ImGui windows, between ImGui::NewFrame and ImGui::Render
// (Overlay::build). Each returns where it was drawn, for hit tests and tests.
#include <cstdint>

#include "game/demo_controls.h"
#include "game/overlay.h"

namespace penumbra::game {

struct WindowLayout {
  float display_width = 0.0f, display_height = 0.0f;
  // Put the windows back in their corners (the display changed size); else
  // they stay where they first appeared or where the player dragged them.
  bool snap = false;
};

// Frame statistics: fps and the frame-time graph, per-pass GPU and CPU bars,
// culled and skipped passes, VIR's points, transient memory, errors. Top left.
OverlayRect draw_stats_window(const OverlayModel& model, const WindowLayout& layout);

// The controls: shadow technique, V, R, LoD, the light, animation, debug
// view, screenshot and trace requests. Top right. `trace_frames` is the N of
// "trace next N frames", kept by the caller across frames.
// `settings`: the light's current shadow settings, for the "all shadow
// settings" panel; null: the scene has none.
OverlayRect draw_controls_window(DemoControls& controls, const render::ShadowSettings* settings,
                                 uint32_t& trace_frames, const WindowLayout& layout);

}  // namespace penumbra::game
