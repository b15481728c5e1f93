#include "game/overlay_windows.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <span>
#include <string>

#include "render/shadow_settings_schema.h"
#include "shared/point_types.h"

namespace penumbra::game {
namespace {

constexpr float kMargin = 10.0f;  // between the windows and the display's edges
// Compact at first (about 11 % of a 960x540 display with the controls
// collapsed to their title bar); a window grows to kOpenHeight while one of
// its sections is open.
const ImVec2 kStatsSize{380.0f, 140.0f};
const ImVec2 kControlsSize{330.0f, 520.0f};
constexpr float kOpenHeight = 520.0f;
const ImVec4 kErrorRed{1.0f, 0.35f, 0.3f, 1.0f};

// Both axes of the size given, so a new window shows on its first frame:
// ImGui hides a window for a frame while it measures an auto-fitted size.
void place_next_window(ImVec2 position, ImVec2 pivot, ImVec2 size, const WindowLayout& layout) {
  size.y = std::max(120.0f, std::min(size.y, layout.display_height - 2.0f * kMargin));
  const ImGuiCond when = layout.snap ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(position, when, pivot);
  ImGui::SetNextWindowSize(size, when);
  ImGui::SetNextWindowBgAlpha(0.85f);
}

// The current window at its compact height, or taller while `open` (a
// section open, or errors shown); from the next frame: ImGui applies a size
// set inside a window then.
void fit_height(bool open, const WindowLayout& layout) {
  const float height = open ? std::min(kOpenHeight, layout.display_height - 2.0f * kMargin) : kStatsSize.y;
  if (ImGui::GetWindowHeight() != height) ImGui::SetWindowSize(ImVec2(ImGui::GetWindowWidth(), height));
}

OverlayRect current_window_rect() {
  const ImVec2 position = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  return {position.x, position.y, size.x, size.y};
}

void frame_time_graph(const OverlayModel& model) {
  const float last_ms = model.frame_ms.empty() ? 0.0f : model.frame_ms.back();
  ImGui::Text("%.1f fps   %.2f ms", model.fps, last_ms);
  if (model.frame_ms.empty()) return;
  const float slowest = *std::max_element(model.frame_ms.begin(), model.frame_ms.end());
  char label[32];
  std::snprintf(label, sizeof(label), "max %.2f ms", slowest);
  ImGui::PlotLines("##frame_ms", model.frame_ms.data(), static_cast<int>(model.frame_ms.size()), 0, label, 0.0f,
                   slowest * 1.1f, ImVec2(ImGui::GetContentRegionAvail().x, 40.0f));
}

// A bar scaled to the largest time of the table, with the figure on it.
void time_bar(double ms, double largest, const char* suffix) {
  char label[32];
  std::snprintf(label, sizeof(label), "%.2f%s", ms, suffix);
  const float fraction = largest > 0.0 ? static_cast<float>(ms / largest) : 0.0f;
  ImGui::ProgressBar(fraction, ImVec2(-1.0f, 0.0f), label);
}

void pass_time_table(const OverlayModel& model) {
  double largest = 0.0;
  bool host_clock = false;
  for (const OverlayPassTime& pass : model.passes) {
    largest = std::max({largest, pass.cpu_ms, pass.gpu_ms});
    host_clock |= pass.gpu_clock == fg::GpuClock::CpuFallback;
  }
  constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("passes", 3, kFlags)) return;
  ImGui::TableSetupColumn("pass", ImGuiTableColumnFlags_WidthFixed, 140.0f);
  // Equal weights from the start: measured from the bars' contents, the
  // first frame would make these columns as narrow as their headers.
  ImGui::TableSetupColumn("GPU ms", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableSetupColumn("CPU ms", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableHeadersRow();
  for (const OverlayPassTime& pass : model.passes) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(pass.name.c_str());
    ImGui::TableSetColumnIndex(1);
    if (pass.gpu_clock == fg::GpuClock::None) {
      ImGui::TextDisabled("-");
    } else {
      time_bar(pass.gpu_ms, largest, pass.gpu_clock == fg::GpuClock::CpuFallback ? " *" : "");
    }
    ImGui::TableSetColumnIndex(2);
    time_bar(pass.cpu_ms, largest, "");
  }
  ImGui::EndTable();
  if (host_clock) ImGui::TextDisabled("* host clock: the pass was submitted alone");
}

void pass_notes(const char* kind, std::span<const OverlayPassNote> notes) {
  for (const OverlayPassNote& note : notes) {
    ImGui::BulletText("%s: %s", kind, note.name.c_str());
    if (ImGui::IsItemHovered() && !note.reason.empty()) ImGui::SetTooltip("%s", note.reason.c_str());
  }
}

void points_and_memory(const OverlayModel& model) {
  if (model.vir) {
    ImGui::Text("VIR points (level %u)", model.point_lod);
    ImGui::Text("  raster meshes %u (%llu triangles) / point meshes %u (%llu)", model.raster_meshes,
                static_cast<unsigned long long>(model.raster_triangles), model.point_meshes,
                static_cast<unsigned long long>(model.point_triangles));
    ImGui::Text("  static %llu  dynamic %llu  culled %llu", static_cast<unsigned long long>(model.static_points),
                static_cast<unsigned long long>(model.dynamic_points),
                static_cast<unsigned long long>(model.culled_points));
    if (model.unbindable_meshes)
      ImGui::TextColored(kErrorRed, "  %u meshes rasterized: vertices past one storage binding", model.unbindable_meshes);
    if (model.spilled_meshes)
      ImGui::TextColored(kErrorRed, "  %u meshes rasterized: their point set past one storage binding", model.spilled_meshes);
    if (model.overflow_at_limit)
      ImGui::TextColored(kErrorRed, "  %llu points dropped: past one storage binding",
                         static_cast<unsigned long long>(model.overflow_points));
  }
  ImGui::Text("transient memory: %.1f MB", model.transient_mb);
  if (model.validation_errors == 0) ImGui::Text("validation errors: 0");
}

// Shown whatever is open: what went wrong must not hide in a closed section.
void errors(const OverlayModel& model) {
  if (model.validation_errors > 0) ImGui::TextColored(kErrorRed, "validation errors: %u", model.validation_errors);
  if (!model.reload_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorRed);
    ImGui::TextWrapped("%s", model.reload_error.c_str());
    ImGui::PopStyleColor();
  }
}

template <class Enum>
struct Choice {
  Enum value;
  const char* label;
};

template <class Enum>
void enum_combo(const char* label, Enum& value, std::span<const Choice<Enum>> choices) {
  const char* current = "?";
  for (const Choice<Enum>& choice : choices)
    if (choice.value == value) current = choice.label;
  if (!ImGui::BeginCombo(label, current)) return;
  for (const Choice<Enum>& choice : choices) {
    const bool selected = choice.value == value;
    if (ImGui::Selectable(choice.label, selected)) value = choice.value;
    if (selected) ImGui::SetItemDefaultFocus();
  }
  ImGui::EndCombo();
}

bool slider_u32(const char* label, uint32_t& value, uint32_t min, uint32_t max, bool logarithmic = false) {
  const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  return ImGui::SliderScalar(label, ImGuiDataType_U32, &value, &min, &max, "%u", flags);
}

constexpr Choice<render::ShadowTechnique> kTechniques[] = {
    {render::ShadowTechnique::Off, "Off"},
    {render::ShadowTechnique::Vir, "VIR"},
    {render::ShadowTechnique::Mvr, "MVR"},
    {render::ShadowTechnique::MvrLayered, "MVR layered"},
    {render::ShadowTechnique::MvrMultiview, "MVR multiview"},
    {render::ShadowTechnique::Pcss, "PCSS"},
};

constexpr Choice<DebugView> kDebugViews[] = {
    {DebugView::Shaded, "shaded"},
    {DebugView::Visibility, "visibility"},
    {DebugView::PointCloud, "VIR point cloud"},
    {DebugView::SamplingRate, "VIR sampling rate"},
    {DebugView::ShadowMap, "shadow map"},
};

// A section of the controls window, open at first.
bool section(const char* label) { return ImGui::CollapsingHeader(label, ImGuiTreeNodeFlags_DefaultOpen); }

void shadow_controls(DemoControls& controls) {
  if (!section("shadow")) return;
  enum_combo<render::ShadowTechnique>("technique", controls.technique, kTechniques);
  slider_u32("views V", controls.views, 1, 256, true);
  slider_u32("resolution R", controls.resolution, 64, 4096, true);
  ImGui::BeginDisabled(controls.technique != render::ShadowTechnique::Vir);
  slider_u32("VIR LoD", controls.lod, 0, PENUMBRA_MAX_POINT_LEVELS - 1);
  ImGui::Checkbox("VIR hybrid (raster or points per mesh)", &controls.hybrid);
  ImGui::EndDisabled();
}

// Every setting of the settings table (render/shadow_settings_schema.h),
// closed at first: an edit goes out as a "name=value" assignment, requested
// and checked like any other (a refusal shows in the stats window). Numbers
// are sent on Enter, so a half-typed one is not refused.
void all_shadow_settings(const render::ShadowSettings& current, DemoControls& controls) {
  if (!ImGui::CollapsingHeader("all shadow settings")) return;
  for (const render::ShadowSettingField& field : render::shadow_setting_fields()) {
    const std::string name(field.name);
    const double value = field.get(current);
    std::string text;
    switch (field.kind) {
      case render::SettingKind::Bool: {
        bool on = value != 0.0;
        if (ImGui::Checkbox(name.c_str(), &on)) text = on ? "true" : "false";
        break;
      }
      case render::SettingKind::Choice: {
        const auto index = static_cast<size_t>(value);
        if (!ImGui::BeginCombo(name.c_str(), std::string(field.choices[index]).c_str())) break;
        for (size_t i = 0; i < field.choices.size(); ++i)
          if (ImGui::Selectable(std::string(field.choices[i]).c_str(), i == index)) text = field.choices[i];
        ImGui::EndCombo();
        break;
      }
      case render::SettingKind::Integer:
      case render::SettingKind::Real: {
        double edited = value;
        if (ImGui::InputDouble(name.c_str(), &edited, 0.0, 0.0,
                               field.kind == render::SettingKind::Integer ? "%.0f" : "%.6g",
                               ImGuiInputTextFlags_EnterReturnsTrue))
          text = std::to_string(edited);
        break;
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(field.help).c_str());
    if (!text.empty()) controls.shadow_assignments.push_back(name + "=" + text);
  }
}

void light_controls(LightControls& light) {
  if (!section("area light")) return;
  ImGui::DragFloat3("position", &light.center.x, 0.05f);
  // Clamped even when a value is typed in (Ctrl+click).
  ImGui::SliderFloat("yaw", &light.yaw_degrees, -180.0f, 180.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp);
  ImGui::SliderFloat("pitch", &light.pitch_degrees, -90.0f, 90.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp);
  ImGui::DragFloat2("size", &light.size.x, 0.02f, 0.05f, 50.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
}

void animation_controls(DemoControls& controls) {
  if (!section("animation")) return;
  ImGui::Checkbox("paused", &controls.animation_paused);
  ImGui::SliderFloat("speed", &controls.animation_speed, 0.0f, 4.0f, "%.2fx", ImGuiSliderFlags_AlwaysClamp);
}

void debug_view_controls(DemoControls& controls) {
  if (!section("debug view")) return;
  enum_combo<DebugView>("show", controls.debug_view, kDebugViews);
  if (controls.debug_view == DebugView::ShadowMap)
    slider_u32("layer", controls.shadow_map_layer, 0, std::max(controls.views, 1u) - 1);
}

void capture_controls(DemoControls& controls, uint32_t& trace_frames) {
  if (!section("capture")) return;
  if (ImGui::Button("screenshot")) controls.screenshot_requested = true;
  slider_u32("frames", trace_frames, 1, 600, true);
  char label[48];
  // "###trace": the button keeps one ID while its label shows N.
  std::snprintf(label, sizeof(label), "trace next %u frames###trace", trace_frames);
  if (ImGui::Button(label)) controls.trace_frames_requested = trace_frames;
}

}  // namespace

OverlayRect draw_stats_window(const OverlayModel& model, const WindowLayout& layout) {
  place_next_window(ImVec2(kMargin, kMargin), ImVec2(0.0f, 0.0f), kStatsSize, layout);
  const bool expanded = ImGui::Begin("frame");
  const OverlayRect rect = current_window_rect();
  if (expanded) {
    frame_time_graph(model);
    errors(model);
    const bool passes = ImGui::CollapsingHeader("passes");
    if (passes) {
      pass_time_table(model);
      pass_notes("culled", model.culled);
      pass_notes("skipped", model.skipped);
    }
    const bool memory = ImGui::CollapsingHeader("points and memory");
    if (memory) points_and_memory(model);
    // Errors take room of their own: the sections' headers stay in view.
    const bool has_errors = model.validation_errors > 0 || !model.reload_error.empty();
    fit_height(passes || memory || has_errors, layout);
  }
  ImGui::End();  // even when collapsed: ImGui pairs every Begin with an End
  return rect;
}

OverlayRect draw_controls_window(DemoControls& controls, const render::ShadowSettings* settings,
                                 uint32_t& trace_frames, const WindowLayout& layout) {
  place_next_window(ImVec2(layout.display_width - kMargin, kMargin), ImVec2(1.0f, 0.0f), kControlsSize, layout);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);  // its title bar until the player opens it
  const bool expanded = ImGui::Begin("controls");
  const OverlayRect rect = current_window_rect();
  if (expanded) {
    shadow_controls(controls);
    if (settings) all_shadow_settings(*settings, controls);
    light_controls(controls.light);
    animation_controls(controls);
    debug_view_controls(controls);
    capture_controls(controls, trace_frames);
  }
  ImGui::End();
  return rect;
}

}  // namespace penumbra::game
