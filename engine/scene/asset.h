#pragma once
// A glTF 2.0 file after import and validation: plain, decoded, bounds-checked
// data that the rest of the engine reads without ever touching tinygltf or
// the file's bytes again. Every index in here is valid (checked at load);
// every float is finite; accessors are decoded to float/uint arrays with
// normalization and sparse substitution applied.
//
// The contract between scene/ (which fills it), anim/ (which samples its
// animations and skins) and the ECS instantiation (which turns it into
// entities). Indices follow the glTF arrays of the source file, so error
// messages and tools can name "nodes[3]" and mean the file's node 3.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace penumbra::scene {

inline constexpr int kNone = -1;
inline constexpr uint32_t kMaxInfluences = 8;  // JOINTS_0/1 + WEIGHTS_0/1

struct Node {
  std::string name;
  int parent = kNone;
  std::vector<int> children;
  // Local transform: TRS, or a matrix (decomposed into TRS when it is a
  // TRS matrix, which animation needs; `matrix` keeps the original).
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
  std::optional<glm::mat4> matrix;
  int mesh = kNone;
  int skin = kNone;
  int camera = kNone;
  int light = kNone;       // KHR_lights_punctual light index
  int area_light = kNone;  // index into Asset::area_lights (Penumbra's extras schema)
  std::vector<float> morph_weights;  // node.weights, else the mesh's default weights
};

enum class Topology : uint8_t { Points, Lines, LineLoop, LineStrip, Triangles, TriangleStrip, TriangleFan };

struct MorphTarget {
  std::vector<glm::vec3> positions;  // displacements; empty when the target has none
  std::vector<glm::vec3> normals;
  std::vector<glm::vec3> tangents;  // xyz displacement of TANGENT
};

struct Primitive {
  Topology topology = Topology::Triangles;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // generated (flat, as the spec says) when the file has none
  bool normals_generated = false;
  std::vector<glm::vec4> tangents;  // empty when absent
  std::vector<glm::vec2> texcoords0;
  std::vector<glm::vec4> colors0;   // RGB files get alpha 1
  // Skinning influences, up to 8 per vertex (JOINTS_0/WEIGHTS_0 then _1);
  // unused slots have weight 0. Empty when the primitive is not skinned.
  std::vector<std::array<uint16_t, kMaxInfluences>> joints;
  std::vector<std::array<float, kMaxInfluences>> weights;
  uint32_t influence_count = 0;  // 0, 4 or 8
  std::vector<uint32_t> indices;  // widened to 32 bits; empty: non-indexed (draw in vertex order)
  int material = kNone;
  std::vector<MorphTarget> targets;
  // When flat-normal generation un-shared vertices: for each vertex, the
  // index in the file's POSITION accessor it came from (tools report vertices
  // in accessor order). Empty when the vertices are in accessor order.
  std::vector<uint32_t> source_vertex;
  uint32_t source_vertex_count = 0;  // the POSITION accessor's count
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<float> default_weights;  // mesh.weights, one per morph target
};

struct Skin {
  std::string name;
  std::vector<int> joints;                // node indices
  std::vector<glm::mat4> inverse_bind;    // one per joint; identity when the file has none
  int skeleton = kNone;
};

enum class Interpolation : uint8_t { Step, Linear, CubicSpline };
enum class AnimationPath : uint8_t { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
  std::vector<float> times;  // strictly increasing, finite
  // Flattened outputs: `components` floats per element (3 for T/S, 4 for R
  // as x,y,z,w, the morph target count for weights). CUBICSPLINE stores
  // (in-tangent, value, out-tangent) per key, as in the file.
  std::vector<float> values;
  uint32_t components = 0;
  Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
  int sampler = kNone;
  int node = kNone;
  AnimationPath path = AnimationPath::Translation;
};

struct Animation {
  std::string name;
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;
  float start_time = 0.0f;  // smallest input time over its samplers
  float end_time = 0.0f;    // largest
};

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};
  int base_color_texture = kNone;  // index into Asset::images (through the texture's source)
  uint32_t base_color_texcoord = 0;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
};

struct Image {
  std::string name;
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // decoded RGBA8; empty when it could not be decoded (warning given)
};

struct Camera {
  std::string name;
  bool perspective = true;
  float yfov = 0.8f, aspect = 0.0f;  // aspect 0: use the viewport's
  float znear = 0.1f, zfar = 0.0f;   // zfar 0: infinite (perspective)
  float xmag = 1.0f, ymag = 1.0f;    // orthographic
};

// KHR_lights_punctual.
struct PunctualLight {
  enum class Type : uint8_t { Directional, Point, Spot } type = Type::Point;
  std::string name;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float range = 0.0f;  // 0: infinite
  float inner_cone = 0.0f, outer_cone = 0.7853982f;
};

// Penumbra's rectangular area light, read from a node's `extras` (which is
// where Blender's glTF exporter writes an object's custom properties). Flat
// keys so that an artist can type them into Blender's custom-property panel:
//   "penumbra_area_light": 1                      marks the node (required)
//   "penumbra_width": 2.0, "penumbra_height": 1.0  rectangle size in metres (>= 0)
//   "penumbra_color": [1, 1, 1]                   linear RGB
//   "penumbra_intensity": 10.0                    radiant power scale (>= 0)
//   "penumbra_shadow_<setting>": value           any shadow setting (render/shadow_settings_schema.h:
//                                                 views, resolution, technique, vir.density, ...)
// The importer checks only that a setting's value is a number, a bool or a
// string; its name and range are checked when the scene is set up
// (render::area_light_for_asset), by the same table the CLIs use.
// The rectangle lies in the node's local XY plane, centred on its origin,
// emitting along local -Z (like KHR_lights_punctual spot lights). Every key
// but the marker is optional, defaults below. docs/CONTENT.md is the guide.
struct AreaLight {
  std::string name;
  float width = 1.0f, height = 1.0f;
  glm::vec3 color{1.0f};
  float intensity = 10.0f;
  // The "penumbra_shadow_*" keys, by name: the name after the
  // prefix, the value as text, and where it was ("nodes[2].extras.penumbra_shadow_views").
  struct ShadowSetting {
    std::string name, value, where;
  };
  std::vector<ShadowSetting> shadow_settings;
};

struct Asset {
  std::string source_name;  // the file name, as error messages print it
  std::vector<Node> nodes;
  std::vector<int> scene_roots;  // root nodes of the default scene (or scene 0, or every parentless node)
  std::vector<Mesh> meshes;
  std::vector<Skin> skins;
  std::vector<Animation> animations;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<Camera> cameras;
  std::vector<PunctualLight> lights;
  std::vector<AreaLight> area_lights;
  std::vector<std::string> warnings;  // tolerable defects, one line each, naming file and object
};

}  // namespace penumbra::scene
