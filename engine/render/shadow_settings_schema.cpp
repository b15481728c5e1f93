#include "render/shadow_settings_schema.h"

#include <array>
#include <charconv>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

#include "shared/point_types.h"
#include "shared/shadow_types.h"

namespace penumbra::render {
namespace {

// The groups a field's member lives in.
struct Top {
  static ShadowSettings& of(ShadowSettings& s) { return s; }
  static const ShadowSettings& of(const ShadowSettings& s) { return s; }
};
struct Vir {
  static points::VirSettings& of(ShadowSettings& s) { return s.vir; }
  static const points::VirSettings& of(const ShadowSettings& s) { return s.vir; }
};

template <class T>
double as_number(T value) {
  if constexpr (std::is_enum_v<T>) return static_cast<double>(static_cast<std::underlying_type_t<T>>(value));
  else return static_cast<double>(value);
}

template <class T>
T from_number(double value) {
  if constexpr (std::is_enum_v<T>) return static_cast<T>(static_cast<std::underlying_type_t<T>>(value));
  else if constexpr (std::is_same_v<T, bool>) return value != 0.0;
  else if constexpr (std::is_integral_v<T>) return static_cast<T>(std::llround(value));
  else return static_cast<T>(value);
}

template <class Group, auto Member>
double get(const ShadowSettings& s) { return as_number(Group::of(s).*Member); }

template <class Group, auto Member>
void put(ShadowSettings& s, double value) {
  auto& member = Group::of(s).*Member;
  member = from_number<std::remove_cvref_t<decltype(member)>>(value);
}

template <class Group, auto Member>
ShadowSettingField number(std::string_view name, SettingKind kind, double min, double max, std::string_view help,
                          std::string_view alias = {}) {
  return {name, alias, kind, min, max, {}, help, &get<Group, Member>, &put<Group, Member>};
}

template <class Group, auto Member>
ShadowSettingField flag(std::string_view name, std::string_view help, std::string_view alias = {}) {
  return {name, alias, SettingKind::Bool, 0.0, 1.0, {}, help, &get<Group, Member>, &put<Group, Member>};
}

template <class Group, auto Member>
ShadowSettingField choice(std::string_view name, std::span<const std::string_view> names, std::string_view help) {
  return {name, {}, SettingKind::Choice, 0.0, static_cast<double>(names.size() - 1), names, help,
          &get<Group, Member>, &put<Group, Member>};
}

// In the enums' order (render/components.h, points/vir_settings.h).
constexpr std::array<std::string_view, 6> kTechniques = {"off", "mvr", "mvr_layered", "mvr_multiview", "pcss", "vir"};
constexpr std::array<std::string_view, 2> kGenerators = {"compute", "raster"};
constexpr std::array<std::string_view, 4> kSplats = {"parallel", "serial", "partial", "gs"};
constexpr std::array<std::string_view, 3> kSplatReads = {"auto", "read_first", "atomic_only"};

constexpr double kExactIntegers = 9007199254740992.0;  // 2^53: every integer up to it is exact as a double
constexpr double kUnbounded = 1e30;  // any non-negative value means something

std::vector<ShadowSettingField> make_fields() {
  using K = SettingKind;
  using S = ShadowSettings;
  using V = points::VirSettings;
  const double max_views = PENUMBRA_MAX_LIGHT_VIEWS;
  const double max_level = PENUMBRA_MAX_POINT_LEVELS - 1;
  return {
      choice<Top, &S::technique>("technique", kTechniques, "how the area light's shadow is made"),
      number<Top, &S::views>("views", K::Integer, 1, max_views, "light-sample views V (PCSS: one)"),
      number<Top, &S::resolution>("resolution", K::Integer, 16, 16384, "each view's depth map is R x R"),
      number<Top, &S::raster_constant_bias>("raster_constant_bias", K::Real, -1e6, 1e6,
                                            "MVR/PCSS rasterizer depth bias, in depth units"),
      number<Top, &S::slope_bias>("slope_bias", K::Real, -1e6, 1e6, "MVR/PCSS rasterizer slope-scaled depth bias"),
      number<Top, &S::depth_bias>("depth_bias", K::Real, -1.0, 1.0, "MVR/PCSS receiver depth bias (NDC)",
                                  "constant_bias"),
      number<Top, &S::normal_offset_texels>("normal_offset", K::Real, -64, 64,
                                            "MVR/PCSS receiver offset along its normal, in texels"),
      flag<Top, &S::pcf>("pcf", "MVR: bilinear PCF per map"),
      number<Top, &S::pcss_blocker_samples>("pcss_blocker_samples", K::Integer, 1, PENUMBRA_MAX_POISSON_SAMPLES,
                                            "PCSS blocker-search taps"),
      number<Top, &S::pcss_filter_samples>("pcss_filter_samples", K::Integer, 1, PENUMBRA_MAX_POISSON_SAMPLES,
                                           "PCSS filter taps"),
      number<Top, &S::seed>("seed", K::Integer, 0, kExactIntegers, "the light samples' and Poisson disks' seed"),
      flag<Top, &S::rotate_per_frame>("rotate_per_frame", "new light samples every frame"),
      flag<Top, &S::mvr_outlines>("mvr_outlines", "MVR/PCSS rasterize each mesh's outline instead of its triangles"),
      choice<Vir, &V::generator>("vir.generator", kGenerators, "compute: sampled per triangle; raster: the dissertation's"),
      choice<Vir, &V::splat>("vir.splat", kSplats, "parallel: all views per traversal; serial; partial (K); gs"),
      number<Vir, &V::views_per_traversal>("vir.views_per_traversal", K::Integer, 0, max_views,
                                           "K, the views of one traversal for the partial splat (which needs 1 or more)"),
      flag<Vir, &V::accumulate>("vir.accumulate", "serial/partial splat through a K-layer scratch"),
      flag<Vir, &V::splat_buffer>("vir.splat_buffer", "compute splats into a storage buffer, copied to the maps"),
      choice<Vir, &V::splat_read>("vir.splat_read", kSplatReads, "read a texel before its atomic min"),
      number<Vir, &V::levels>("vir.levels", K::Integer, 1, PENUMBRA_MAX_POINT_LEVELS, "LoD levels made per traversal"),
      number<Vir, &V::lod>("vir.lod", K::Integer, 0, max_level, "the level the views splat (0: R, 1: R/2, ...)"),
      number<Vir, &V::density>("vir.density", K::Real, 0.05, 16, "samples per texel along the finest direction"),
      flag<Vir, &V::centre_rate>("vir.centre_rate", "sampling rate from the light's centre only"),
      flag<Vir, &V::footprint>("vir.footprint", "k x k blocks where a point's spacing exceeds a texel"),
      flag<Vir, &V::conservative>("vir.conservative", "also samples whose cell overlaps the triangle"),
      flag<Vir, &V::lattice>("vir.lattice", "light-facing triangles share one lattice in the light's plane"),
      flag<Vir, &V::fast_pass>("vir.fast_pass", "small, wholly visible triangles in a fast first pass"),
      flag<Vir, &V::generation_passes>("vir.generation_passes", "split, tiles and cull as passes of their own"),
      flag<Vir, &V::hybrid>("vir.hybrid", "raster or points per mesh, by the cost model"),
      flag<Vir, &V::raster_depth_maps>("vir.raster_depth_maps", "the hybrid's raster meshes into depth maps of their own",
                                       "vir.raster_depth"),
      number<Vir, &V::raster_depth_coverage>("vir.raster_depth_coverage", K::Real, 0, 1,
                                             "... when they cover at least this fraction of a view"),
      flag<Vir, &V::outline_levels>("vir.outline_levels", "raster outlines at the coarsest level within half a texel"),
      number<Vir, &V::outline_texels>("vir.outline_texels", K::Real, 0, 64,
                                      "how far an outline may lie from its mesh, in texels"),
      flag<Vir, &V::coherence_culling>("vir.coherence_culling", "spatial-coherence culling of hidden points",
                                       "vir.culling"),
      number<Vir, &V::cull_cell>("vir.cull_cell", K::Real, 0.0625, 16, "culling cell size in point spacings"),
      number<Vir, &V::point_capacity>("vir.point_capacity", K::Integer, 1, 4294967295.0, "points per level at first"),
      flag<Vir, &V::grow_capacity>("vir.grow_capacity", "grow a buffer (next frame) when a frame overflows it"),
      number<Vir, &V::max_vertex_binding_bytes>("vir.max_vertex_binding_bytes", K::Integer, 0, kExactIntegers,
                                                "vertex bytes one binding holds (0: the device's limit)"),
      flag<Vir, &V::first_frame_room>("vir.first_frame_room", "a set's first generation has room for R^2 views"),
      flag<Vir, &V::cache_points>("vir.cache_points", "reuse points while geometry and light hold still"),
      flag<Vir, &V::cache_static_maps>("vir.cache_static_maps", "keep the static points' splatted maps"),
      number<Vir, &V::sampling_view>("vir.sampling_view", K::Integer, 0, 2,
                                     "view 0's sampling-rate view: 0 off, 1 basic, 2 oversampling ramp"),
      number<Vir, &V::normal_offset_texels>("vir.normal_offset", K::Real, -64, 64,
                                            "receiver offset along its normal, in texels"),
      number<Vir, &V::depth_bias>("vir.depth_bias", K::Real, -1.0, 1.0, "receiver depth bias (NDC)"),
      number<Vir, &V::slope_bias_texels>("vir.slope_bias", K::Real, -64, 64,
                                         "receiver moves towards each sample by this many texels x tan(angle)"),
      number<Vir, &V::resolve_stride>("vir.resolve_stride", K::Integer, 0, 8,
                                      "resolve traces every n-th pixel (0: height / 180)"),
      number<Vir, &V::resolve_blend_spread>("vir.resolve_blend_spread", K::Real, 0, kUnbounded,
                                            "a pixel blends when its four traced neighbours differ by at most this"),
      number<Vir, &V::resolve_same_surface>("vir.resolve_same_surface", K::Real, 0, kUnbounded,
                                            "... and lie on one plane within this (relative)"),
  };
}

std::string number_text(double value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof(text), value);
  return error == std::errc() ? std::string(text, end) : std::to_string(value);
}

std::string range_text(const ShadowSettingField& field) {
  switch (field.kind) {
    case SettingKind::Bool: return "true or false";
    case SettingKind::Choice: {
      std::string names;
      for (std::string_view name : field.choices) names += (names.empty() ? "" : ", ") + std::string(name);
      return names;
    }
    default: return number_text(field.min) + ".." + number_text(field.max);
  }
}

// The text as the field's number, or an error naming what is wrong with it.
Result<double> parse_value(const ShadowSettingField& field, std::string_view text) {
  const std::string name(field.name);
  if (field.kind == SettingKind::Bool) {
    if (text == "true" || text == "1" || text == "on") return 1.0;
    if (text == "false" || text == "0" || text == "off") return 0.0;
    return Error{name + ": \"" + std::string(text) + "\" is not true or false"};
  }
  if (field.kind == SettingKind::Choice)
    for (size_t i = 0; i < field.choices.size(); ++i)
      // "none": the scene files' older name for off.
      if (text == field.choices[i] || (name == "technique" && i == 0 && text == "none"))
        return static_cast<double>(i);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return Error{name + ": \"" + std::string(text) + "\" is not " +
                 (field.kind == SettingKind::Choice ? "one of " + range_text(field) : std::string("a number"))};
  return value;
}

Status check_value(const ShadowSettingField& field, double value) {
  const std::string name(field.name);
  if (field.kind != SettingKind::Real && value != std::floor(value))
    return Error{name + ": " + number_text(value) + " is not a whole number"};
  if (!(value >= field.min && value <= field.max))
    return Error{name + ": " + number_text(value) + " is outside " + range_text(field)};
  return Ok{};
}

}  // namespace

std::span<const ShadowSettingField> shadow_setting_fields() {
  static const std::vector<ShadowSettingField> fields = make_fields();
  return fields;
}

const ShadowSettingField* find_shadow_setting(std::string_view name) {
  for (const ShadowSettingField& field : shadow_setting_fields())
    if (field.name == name || (!field.alias.empty() && field.alias == name)) return &field;
  return nullptr;
}

Status set_shadow_setting(ShadowSettings& settings, std::string_view name, std::string_view value) {
  const ShadowSettingField* field = find_shadow_setting(name);
  if (field == nullptr) {
    std::string names;
    for (const ShadowSettingField& f : shadow_setting_fields()) names += (names.empty() ? "" : ", ") + std::string(f.name);
    return Error{"unknown shadow setting \"" + std::string(name) + "\" (the settings: " + names + ")"};
  }
  auto number = parse_value(*field, value);
  if (!number) return number.error();
  if (Status in_range = check_value(*field, number.value()); !in_range) return in_range;
  field->put(settings, number.value());
  return Ok{};
}

Status apply_shadow_assignment(ShadowSettings& settings, std::string_view assignment, std::string_view group) {
  const size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    return Error{"\"" + std::string(assignment) + "\": expected name=value"};
  const std::string name = std::string(group) + std::string(assignment.substr(0, eq));
  return set_shadow_setting(settings, name, assignment.substr(eq + 1));
}

std::string shadow_setting_text(const ShadowSettings& settings, const ShadowSettingField& field) {
  const double value = field.get(settings);
  switch (field.kind) {
    case SettingKind::Bool: return value != 0.0 ? "true" : "false";
    case SettingKind::Choice: {
      const auto index = static_cast<size_t>(value);
      return index < field.choices.size() ? std::string(field.choices[index]) : number_text(value);
    }
    case SettingKind::Integer: return std::to_string(static_cast<uint64_t>(value));
    case SettingKind::Real: break;
  }
  // The members are floats: their shortest text, not the double's.
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof(text), static_cast<float>(value));
  return error == std::errc() ? std::string(text, end) : std::to_string(value);
}

Status check_shadow_setting_ranges(const ShadowSettings& settings) {
  for (const ShadowSettingField& field : shadow_setting_fields())
    if (Status in_range = check_value(field, field.get(settings)); !in_range) return in_range;
  return Ok{};
}

std::string describe_shadow_settings() {
  static constexpr std::string_view kKinds[] = {"bool", "integer", "real", "choice"};
  const ShadowSettings defaults;
  std::string text;
  for (const ShadowSettingField& field : shadow_setting_fields()) {
    std::string line = "  " + std::string(field.name);
    line.resize(std::max<size_t>(line.size() + 1, 30), ' ');
    const std::string range = field.kind == SettingKind::Bool ? "" : " " + range_text(field);
    line += std::string(kKinds[static_cast<size_t>(field.kind)]) + range + ", default " +
            shadow_setting_text(defaults, field) + ": " + std::string(field.help);
    if (!field.alias.empty()) line += " (also " + std::string(field.alias) + ")";
    text += line + "\n";
  }
  return text;
}

}  // namespace penumbra::render
