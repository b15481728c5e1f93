#pragma once
// ShadowSettings described once: every setting's name, kind, range and help,
// in one table (shadow_settings_schema.cpp). Everything that reads settings
// from outside the code goes through it, so a setting added there is at once
// authorable and checked the same way everywhere:
//
//   the scene file's area light   "penumbra_shadow_<name>" node extras (render/asset_scene.cpp)
//   the demo                      --shadow-set name=value, the `set` script command, the overlay's
//                                 "all shadow settings" panel, --list-shadow-settings
//   the bench                     --vir-set name=value (the "vir." group)
//   the settings request          ShadowSettingsRequest, checked by a system (render/systems.h)
//
// VIR's settings are the "vir." group ("vir.density"). A field may keep an
// older name as its alias (the bench's "vir.culling" for vir.coherence_culling).
// Values are text: numbers, true/false (or 1/0), or a choice's name.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/result.h"
#include "render/components.h"

namespace penumbra::render {

enum class SettingKind : uint8_t { Bool, Integer, Real, Choice };

struct ShadowSettingField {
  std::string_view name;   // "views", "vir.density"
  std::string_view alias;  // an older name for the same setting; empty: none
  SettingKind kind = SettingKind::Real;
  double min = 0.0, max = 0.0;                // inclusive; a choice's indices, a bool's 0..1
  std::span<const std::string_view> choices;  // SettingKind::Choice: the names, in the enum's order
  std::string_view help;
  double (*get)(const ShadowSettings&) = nullptr;  // the value as a number (a choice: its index)
  void (*put)(ShadowSettings&, double) = nullptr;
};

// Every setting, in the order the help and the overlay list them.
std::span<const ShadowSettingField> shadow_setting_fields();
// The field of a name or alias; null when there is none.
const ShadowSettingField* find_shadow_setting(std::string_view name);

// Sets one setting from text. An error names the setting, the value and the
// limit it breaks ("views: 300 is outside 1..256"), or lists the names when
// there is no such setting; `settings` is then unchanged.
Status set_shadow_setting(ShadowSettings& settings, std::string_view name, std::string_view value);
// "name=value" as the CLIs take it; `group` ("vir.") is put before the name.
Status apply_shadow_assignment(ShadowSettings& settings, std::string_view assignment, std::string_view group = "");
// The value as text the setters take back.
std::string shadow_setting_text(const ShadowSettings& settings, const ShadowSettingField& field);
// Every setting within its range; the first outside names itself and its limit.
Status check_shadow_setting_ranges(const ShadowSettings& settings);
// The table for --list-shadow-settings: name, kind and range, default, help.
std::string describe_shadow_settings();

}  // namespace penumbra::render
