// The shadow settings' one table (render/shadow_settings_schema.h): every
// member it names round-trips through text, refusals name the setting and the
// limit, the defaults lie within the ranges, and a scene file's
// "penumbra_shadow_*" keys go through the same table.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "render/asset_scene.h"
#include "render/shadow_settings_schema.h"

namespace penumbra::render {
namespace {

TEST(ShadowSettingsSchema, NamesAreUniqueAndTheDefaultsLieWithinTheRanges) {
  std::set<std::string_view> names;
  for (const ShadowSettingField& field : shadow_setting_fields()) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name;
    if (!field.alias.empty()) {
      EXPECT_TRUE(names.insert(field.alias).second) << field.alias;
    }
    EXPECT_FALSE(field.help.empty()) << field.name;
    EXPECT_LE(field.min, field.max) << field.name;
  }
  EXPECT_TRUE(check_shadow_setting_ranges(ShadowSettings{}).ok()) << check_shadow_setting_ranges({}).error().message;
}

// Each field writes its own member: setting one to a value other than its
// default changes that text and no other field's.
TEST(ShadowSettingsSchema, EveryFieldSetsItsOwnMemberAndReadsItBack) {
  for (const ShadowSettingField& field : shadow_setting_fields()) {
    ShadowSettings settings;
    const ShadowSettings before = settings;
    const double other = field.get(settings) == field.max ? field.min : field.max;
    const std::string text = field.kind == SettingKind::Bool     ? (other != 0.0 ? "true" : "false")
                             : field.kind == SettingKind::Choice ? std::string(field.choices[static_cast<size_t>(other)])
                                                                 : std::to_string(other);
    ASSERT_TRUE(set_shadow_setting(settings, field.name, text).ok()) << field.name << "=" << text;
    EXPECT_EQ(field.get(settings), field.kind == SettingKind::Real ? static_cast<double>(static_cast<float>(other))
                                                                   : other)
        << field.name;
    for (const ShadowSettingField& rest : shadow_setting_fields()) {
      if (&rest == &field) continue;
      EXPECT_EQ(shadow_setting_text(settings, rest), shadow_setting_text(before, rest))
          << "setting " << field.name << " changed " << rest.name;
    }
    // The text it gives back sets the same value again.
    ShadowSettings again;
    ASSERT_TRUE(set_shadow_setting(again, field.name, shadow_setting_text(settings, field)).ok()) << field.name;
    EXPECT_EQ(field.get(again), field.get(settings)) << field.name;
  }
}

TEST(ShadowSettingsSchema, RefusalsNameTheSettingAndTheLimit) {
  ShadowSettings settings;
  const ShadowSettings before = settings;
  auto refused = [&](std::string_view name, std::string_view value) {
    Status status = set_shadow_setting(settings, name, value);
    EXPECT_FALSE(status.ok()) << name << "=" << value;
    return status.ok() ? std::string() : status.error().message;
  };
  EXPECT_EQ(refused("views", "300"), "views: 300 is outside 1..256");
  EXPECT_EQ(refused("views", "2.5"), "views: 2.5 is not a whole number");
  EXPECT_EQ(refused("vir.density", "0"), "vir.density: 0 is outside 0.05..16");
  EXPECT_EQ(refused("vir.density", "lots"), "vir.density: \"lots\" is not a number");
  EXPECT_EQ(refused("pcf", "maybe"), "pcf: \"maybe\" is not true or false");
  EXPECT_EQ(refused("technique", "rtx"),
            "technique: \"rtx\" is not one of off, mvr, mvr_layered, mvr_multiview, pcss, vir");
  EXPECT_EQ(refused("densty", "1").rfind("unknown shadow setting \"densty\" (the settings: technique, views,", 0), 0u);
  EXPECT_EQ(refused("vir.resolve_stride", "9"), "vir.resolve_stride: 9 is outside 0..8");
  // Nothing refused was written.
  for (const ShadowSettingField& field : shadow_setting_fields())
    EXPECT_EQ(shadow_setting_text(settings, field), shadow_setting_text(before, field)) << field.name;
}

TEST(ShadowSettingsSchema, AssignmentsAliasesAndGroups) {
  ShadowSettings settings;
  ASSERT_TRUE(apply_shadow_assignment(settings, "culling=0", "vir.").ok());  // the bench's older name
  EXPECT_FALSE(settings.vir.coherence_culling);
  ASSERT_TRUE(apply_shadow_assignment(settings, "vir.splat=partial").ok());
  EXPECT_EQ(settings.vir.splat, SplatMethod::Partial);
  ASSERT_TRUE(apply_shadow_assignment(settings, "technique=none").ok());
  EXPECT_EQ(settings.technique, ShadowTechnique::Off);
  EXPECT_FALSE(apply_shadow_assignment(settings, "views").ok());
  settings.views = 0;  // a struct filled in by code is checked by the same ranges
  EXPECT_EQ(check_shadow_setting_ranges(settings).error().message, "views: 0 is outside 1..256");
  const std::string table = describe_shadow_settings();
  EXPECT_NE(table.find("vir.coherence_culling"), std::string::npos);
  EXPECT_NE(table.find("(also vir.culling)"), std::string::npos);
}

// A file's area light, its shadow keys as the importer leaves them.
scene::Asset asset_with_light(std::vector<scene::AreaLight::ShadowSetting> keys) {
  scene::Asset asset;
  asset.source_name = "lamp.gltf";
  scene::Node node;
  node.area_light = 0;
  asset.nodes.push_back(node);
  scene::AreaLight light;
  light.name = "lamp";
  light.shadow_settings = std::move(keys);
  asset.area_lights.push_back(light);
  return asset;
}

TEST(ShadowSettingsSchema, TheFilesShadowKeysGoThroughTheTable) {
  const std::vector<glm::mat4> world = {glm::mat4(1.0f)};
  const Bounds bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
  auto light = area_light_for_asset(
      asset_with_light({{"views", "64", "nodes[0].extras.penumbra_shadow_views"},
                        {"vir_density", "2", "nodes[0].extras.penumbra_shadow_vir_density"},
                        {"vir.hybrid", "true", "nodes[0].extras.penumbra_shadow_vir.hybrid"}}),
      world, bounds);
  ASSERT_TRUE(light.ok()) << light.error().message;
  EXPECT_EQ(light.value().settings.technique, ShadowTechnique::Vir);  // a file light's default
  EXPECT_EQ(light.value().settings.views, 64u);
  EXPECT_EQ(light.value().settings.vir.density, 2.0f);
  EXPECT_TRUE(light.value().settings.vir.hybrid);
  auto refused = area_light_for_asset(asset_with_light({{"views", "0", "nodes[0].extras.penumbra_shadow_views"}}),
                                      world, bounds);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "lamp.gltf: nodes[0].extras.penumbra_shadow_views: 0 is outside 1..256");
  auto unknown = area_light_for_asset(asset_with_light({{"sharpness", "1", "nodes[0].extras.penumbra_shadow_sharpness"}}),
                                      world, bounds);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message.rfind("lamp.gltf: nodes[0].extras.penumbra_shadow_sharpness: unknown shadow setting", 0),
            0u);
}

// A file with two area lights: the first is used and the second named in a
// warning; a file with none gets a light that plays the engine's technique.
TEST(ShadowSettingsSchema, ExtraAreaLightsAreNamedAndAFileWithoutOnePlaysVir) {
  scene::Asset two = asset_with_light({});
  two.nodes.push_back(two.nodes[0]);
  two.nodes[1].area_light = 1;
  two.area_lights.push_back(two.area_lights[0]);
  two.area_lights[1].name = "fill";
  const std::vector<glm::mat4> world = {glm::mat4(1.0f), glm::mat4(1.0f)};
  const Bounds bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
  auto both = area_light_for_asset(two, world, bounds);
  ASSERT_TRUE(both.ok()) << both.error().message;
  ASSERT_EQ(both.value().warnings.size(), 1u);
  EXPECT_EQ(both.value().warnings[0],
            "lamp.gltf: 2 area lights; the first, 'lamp', lights the scene and casts the shadows, and 'fill' is not "
            "used (one area light a scene for now)");
  auto one = area_light_for_asset(asset_with_light({}), {glm::mat4(1.0f)}, bounds);
  ASSERT_TRUE(one.ok());
  EXPECT_TRUE(one.value().warnings.empty());

  scene::Asset none;
  none.source_name = "bare.gltf";
  auto fallback = area_light_for_asset(none, {}, bounds);
  ASSERT_TRUE(fallback.ok()) << fallback.error().message;
  EXPECT_FALSE(fallback.value().from_file);
  EXPECT_EQ(fallback.value().settings.technique, ShadowTechnique::Vir) << "not PCSS";
  EXPECT_EQ(fallback.value().settings.slope_bias, one.value().settings.slope_bias) << "a file light's defaults";
  ASSERT_EQ(fallback.value().notes.size(), 1u);
  EXPECT_NE(fallback.value().notes[0].find("bare.gltf: no area light"), std::string::npos);
}

}  // namespace
}  // namespace penumbra::render
