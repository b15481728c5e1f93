// Materials, cameras, KHR_lights_punctual lights, and Penumbra's area lights
// from node extras (schema in asset.h).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "scene/import_passes.h"

namespace penumbra::scene::detail {
namespace {

float finite(const ImportContext& ctx, double v, const std::string& where) {
  const float f = static_cast<float>(v);
  if (!std::isfinite(f)) ctx.fail(where, "is not finite");
  return f;
}

float number_in(const ImportContext& ctx, const tinygltf::Value& v, const std::string& where, double lo, double hi) {
  if (!v.IsNumber()) ctx.fail(where, "is not a number");
  const double d = v.GetNumberAsDouble();
  if (!(d >= lo && d <= hi)) ctx.fail(where, std::to_string(d) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<float>(d);
}

glm::vec3 colour(const ImportContext& ctx, const std::vector<double>& c, const std::string& where) {
  if (c.empty()) return glm::vec3(1.0f);
  if (c.size() != 3) ctx.fail(where, "needs 3 numbers");
  return {finite(ctx, c[0], where), finite(ctx, c[1], where), finite(ctx, c[2], where)};
}

constexpr std::string_view kShadowPrefix = "penumbra_shadow_";

// A shadow setting's value as the settings table reads it: a whole number
// exactly, other numbers in their shortest form, true/false, or the string.
std::string setting_text(const ImportContext& ctx, const tinygltf::Value& v, const std::string& where) {
  if (v.IsBool()) return v.Get<bool>() ? "true" : "false";
  if (v.IsString()) return v.Get<std::string>();
  if (!v.IsNumber()) ctx.fail(where, "must be a number, true/false or a name");
  const double d = v.GetNumberAsDouble();
  if (!std::isfinite(d)) ctx.fail(where, "is not finite");
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof(text), d);
  return std::string(text, error == std::errc() ? end : text);
}

void read_area_light(const ImportContext& ctx, const tinygltf::Value& extras, AreaLight& light, const std::string& where) {
  constexpr double kBig = 1e30;
  for (const std::string& key : extras.Keys()) {
    if (key.rfind("penumbra_", 0) != 0) continue;
    const tinygltf::Value& v = extras.Get(key);
    const std::string w = where + "." + key;
    if (key == "penumbra_area_light") continue;
    else if (key == "penumbra_width") light.width = number_in(ctx, v, w, 0.0, kBig);
    else if (key == "penumbra_height") light.height = number_in(ctx, v, w, 0.0, kBig);
    else if (key == "penumbra_intensity") light.intensity = number_in(ctx, v, w, 0.0, kBig);
    else if (key == "penumbra_color") {
      if (!v.IsArray() || v.ArrayLen() != 3) ctx.fail(w, "needs 3 numbers");
      for (int c = 0; c < 3; ++c) light.color[c] = number_in(ctx, v.Get(c), w, 0.0, kBig);
    } else if (key.starts_with(kShadowPrefix)) {
      light.shadow_settings.push_back({key.substr(kShadowPrefix.size()), setting_text(ctx, v, w), w});
    } else {
      ctx.warn(w, "unknown Penumbra key; ignored");
    }
  }
}

// The spec wants innerConeAngle < outerConeAngle, but Blender writes them
// equal for a spot with Blend 0 (a hard edge), and nothing is unsafe in
// either order: the cone keeps its outer angle and gets the narrowest falloff
// the spot formula's cosine difference still resolves in floats.
void clamp_inner_cone(const ImportContext& ctx, PunctualLight& light, const std::string& where) {
  constexpr float kHardEdge = 1e-3f;  // radians of falloff
  const float clamped = std::max(0.0f, light.outer_cone - kHardEdge);
  char defect[160];
  std::snprintf(defect, sizeof defect,
                "innerConeAngle %.6g is not below outerConeAngle %.6g; clamped to %.6g (a hard edge)",
                static_cast<double>(light.inner_cone), static_cast<double>(light.outer_cone),
                static_cast<double>(clamped));
  ctx.warn(where, defect);
  light.inner_cone = clamped;
}

// A camera or light of a type the importer does not know stays in its array
// (indices keep their meaning) but no node uses it.
void detach(Asset& asset, int Node::*reference, int index) {
  for (Node& node : asset.nodes)
    if (node.*reference == index) node.*reference = kNone;
}

}  // namespace

// Every texture and material texture reference resolves, used or not.
static void check_texture_refs(const ImportContext& ctx) {
  const auto& m = ctx.model;
  for (size_t t = 0; t < m.textures.size(); ++t) {
    const std::string where = "textures[" + std::to_string(t) + "]";
    if (m.textures[t].source < -1 || m.textures[t].source >= int(m.images.size()))
      ctx.fail(where + ".source", "image " + std::to_string(m.textures[t].source) + " does not exist");
    if (m.textures[t].sampler < -1 || m.textures[t].sampler >= int(m.samplers.size()))
      ctx.fail(where + ".sampler", "sampler " + std::to_string(m.textures[t].sampler) + " does not exist");
  }
  for (size_t i = 0; i < m.materials.size(); ++i) {
    const auto& mat = m.materials[i];
    const std::pair<const char*, int> refs[] = {{"pbrMetallicRoughness.metallicRoughnessTexture", mat.pbrMetallicRoughness.metallicRoughnessTexture.index},
                                                {"normalTexture", mat.normalTexture.index},
                                                {"occlusionTexture", mat.occlusionTexture.index},
                                                {"emissiveTexture", mat.emissiveTexture.index}};
    for (const auto& [name, index] : refs)
      if (index < -1 || index >= int(m.textures.size()))
        ctx.fail("materials[" + std::to_string(i) + "]." + name + ".index", "texture " + std::to_string(index) + " does not exist");
  }
}

void import_materials(const ImportContext& ctx, Asset& asset) {
  check_texture_refs(ctx);
  for (size_t i = 0; i < ctx.model.materials.size(); ++i) {
    const auto& src = ctx.model.materials[i];
    const std::string where = "materials[" + std::to_string(i) + "]";
    Material m;
    m.name = src.name;
    const auto& f = src.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4) ctx.fail(where + ".pbrMetallicRoughness.baseColorFactor", "needs 4 numbers");
    for (int c = 0; c < 4; ++c) m.base_color_factor[c] = finite(ctx, f[size_t(c)], where + ".pbrMetallicRoughness.baseColorFactor");
    const int tex = src.pbrMetallicRoughness.baseColorTexture.index;
    const std::string tw = where + ".pbrMetallicRoughness.baseColorTexture";
    if (tex != -1) {
      if (tex < 0 || size_t(tex) >= ctx.model.textures.size()) ctx.fail(tw + ".index", "texture " + std::to_string(tex) + " does not exist");
      const int source = ctx.model.textures[size_t(tex)].source;
      if (source != -1 && (source < 0 || size_t(source) >= ctx.model.images.size()))
        ctx.fail("textures[" + std::to_string(tex) + "].source", "image " + std::to_string(source) + " does not exist");
      m.base_color_texture = source;
      const int texcoord = src.pbrMetallicRoughness.baseColorTexture.texCoord;
      if (texcoord < 0) ctx.fail(tw + ".texCoord", "is negative");
      m.base_color_texcoord = uint32_t(texcoord);
    }
    if (src.alphaMode.empty() || src.alphaMode == "OPAQUE") m.alpha_mode = AlphaMode::Opaque;
    else if (src.alphaMode == "MASK") m.alpha_mode = AlphaMode::Mask;
    else if (src.alphaMode == "BLEND") m.alpha_mode = AlphaMode::Blend;
    else m.alpha_mode = AlphaMode::Opaque;  // the schema check warned: "drawn OPAQUE"
    m.alpha_cutoff = finite(ctx, src.alphaCutoff, where + ".alphaCutoff");
    if (m.alpha_cutoff < 0.0f) ctx.fail(where + ".alphaCutoff", "is negative");
    m.double_sided = src.doubleSided;
    asset.materials.push_back(std::move(m));
  }
}

void import_cameras_and_lights(const ImportContext& ctx, Asset& asset) {
  for (size_t i = 0; i < ctx.model.cameras.size(); ++i) {
    const auto& src = ctx.model.cameras[i];
    const std::string where = "cameras[" + std::to_string(i) + "]";
    Camera c;
    c.name = src.name;
    const auto& ignored = ctx.facts.ignored_cameras;
    if (std::find(ignored.begin(), ignored.end(), int(i)) != ignored.end()) {
      detach(asset, &Node::camera, int(i));  // the schema check warned: "the camera is ignored"
    } else if (src.type == "perspective") {
      const auto& p = src.perspective;
      c.yfov = finite(ctx, p.yfov, where + ".perspective.yfov");
      c.aspect = finite(ctx, p.aspectRatio, where + ".perspective.aspectRatio");
      c.znear = finite(ctx, p.znear, where + ".perspective.znear");
      c.zfar = finite(ctx, p.zfar, where + ".perspective.zfar");
      if (c.yfov <= 0.0f || c.znear <= 0.0f || c.aspect < 0.0f || (c.zfar != 0.0f && c.zfar <= c.znear))
        ctx.fail(where + ".perspective", "needs yfov > 0, znear > 0, aspectRatio >= 0 and zfar > znear");
    } else if (src.type == "orthographic") {
      const auto& o = src.orthographic;
      c.perspective = false;
      c.xmag = finite(ctx, o.xmag, where + ".orthographic.xmag");
      c.ymag = finite(ctx, o.ymag, where + ".orthographic.ymag");
      c.znear = finite(ctx, o.znear, where + ".orthographic.znear");
      c.zfar = finite(ctx, o.zfar, where + ".orthographic.zfar");
      if (c.xmag == 0.0f || c.ymag == 0.0f || c.znear < 0.0f || c.zfar <= c.znear)
        ctx.fail(where + ".orthographic", "needs non-zero xmag/ymag, znear >= 0 and zfar > znear");
    }
    asset.cameras.push_back(std::move(c));
  }
  for (size_t i = 0; i < ctx.model.lights.size(); ++i) {
    const auto& src = ctx.model.lights[i];
    const std::string where = "extensions.KHR_lights_punctual.lights[" + std::to_string(i) + "]";
    PunctualLight l;
    l.name = src.name;
    if (src.type == "directional") l.type = PunctualLight::Type::Directional;
    else if (src.type == "point") l.type = PunctualLight::Type::Point;
    else if (src.type == "spot") l.type = PunctualLight::Type::Spot;
    else detach(asset, &Node::light, int(i));  // the schema check warned: "the light is ignored"
    l.color = colour(ctx, src.color, where + ".color");
    l.intensity = finite(ctx, src.intensity, where + ".intensity");
    l.range = finite(ctx, src.range, where + ".range");
    if (l.intensity < 0.0f || l.range < 0.0f) ctx.fail(where, "intensity and range must be >= 0");
    if (l.type == PunctualLight::Type::Spot) {
      l.inner_cone = finite(ctx, src.spot.innerConeAngle, where + ".spot.innerConeAngle");
      l.outer_cone = finite(ctx, src.spot.outerConeAngle, where + ".spot.outerConeAngle");
      if (l.inner_cone < 0.0f || !(l.outer_cone > 0.0f) || l.outer_cone > 1.5707964f)
        ctx.fail(where + ".spot", "needs innerConeAngle >= 0 and 0 < outerConeAngle <= pi/2");
      else if (l.inner_cone >= l.outer_cone)
        clamp_inner_cone(ctx, l, where + ".spot");
    }
    asset.lights.push_back(std::move(l));
  }
  for (size_t n = 0; n < ctx.model.nodes.size(); ++n) {
    const tinygltf::Value& extras = ctx.model.nodes[n].extras;
    if (!extras.IsObject() || !extras.Has("penumbra_area_light")) continue;
    const tinygltf::Value& marker = extras.Get("penumbra_area_light");
    const bool on = (marker.IsBool() && marker.Get<bool>()) || (marker.IsNumber() && marker.GetNumberAsDouble() != 0.0);
    if (!on) continue;
    AreaLight light;
    light.name = ctx.model.nodes[n].name;
    read_area_light(ctx, extras, light, "nodes[" + std::to_string(n) + "].extras");
    asset.nodes[n].area_light = int(asset.area_lights.size());
    asset.area_lights.push_back(std::move(light));
  }
}

}  // namespace penumbra::scene::detail
