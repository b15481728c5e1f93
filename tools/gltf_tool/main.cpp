// penumbra-gltf: the engine's glTF importer on the command line.
//   check FILE                 exit 0 when it loads (warnings on stderr), 2 when rejected
//                              (the one-line error on stderr), 1 on bad usage; never crashes
//   dump-skinned FILE [--anim N] --times t0,t1,... --out OUT.json
//                              world-space positions of every primitive instance per time
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>

#include "dump_skinned.h"
#include "scene/gltf_loader.h"

namespace {

constexpr int kExitLoaded = 0;
constexpr int kExitUsage = 1;
constexpr int kExitRejected = 2;

int check(const std::string& file) {
  const auto result = penumbra::scene::load_gltf(file);
  if (!result) {
    std::fprintf(stderr, "%s\n", result.error().message.c_str());
    return kExitRejected;
  }
  const auto& asset = result.value();
  for (const auto& w : asset.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("%s: ok: %zu nodes, %zu meshes, %zu skins, %zu animations, %zu images, %zu warnings\n",
              asset.source_name.c_str(), asset.nodes.size(), asset.meshes.size(), asset.skins.size(),
              asset.animations.size(), asset.images.size(), asset.warnings.size());
  return kExitLoaded;
}

int dump_skinned(const std::string& file, const penumbra::tools::DumpSkinnedOptions& options, const std::string& out) {
  const auto result = penumbra::scene::load_gltf(file);
  if (!result) {
    std::fprintf(stderr, "%s\n", result.error().message.c_str());
    return kExitRejected;
  }
  for (const auto& w : result.value().warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const auto json = penumbra::tools::dump_skinned_json(result.value(), options);
  if (!json) {
    std::fprintf(stderr, "%s\n", json.error().message.c_str());
    return kExitUsage;
  }
  std::ofstream stream(out, std::ios::binary);
  stream << json.value() << '\n';
  if (!stream) {
    std::fprintf(stderr, "%s: cannot write\n", out.c_str());
    return kExitUsage;
  }
  return kExitLoaded;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"penumbra-gltf: check glTF files and dump skinned positions through Penumbra's importer"};
  app.require_subcommand(1);
  std::string file, out;
  penumbra::tools::DumpSkinnedOptions dump;
  CLI::App* check_cmd = app.add_subcommand("check", "load and validate FILE (exit 0 loaded, 2 rejected)");
  check_cmd->add_option("FILE", file, "a .gltf or .glb file")->required();
  CLI::App* dump_cmd = app.add_subcommand("dump-skinned", "world-space positions of every primitive at given times");
  dump_cmd->add_option("FILE", file, "a .gltf or .glb file")->required();
  dump_cmd->add_option("--anim", dump.animation, "animation index (default 0)");
  dump_cmd->add_option("--times", dump.times, "comma-separated times in seconds")->delimiter(',')->required();
  dump_cmd->add_option("--out", out, "output JSON file")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  }
  try {
    if (check_cmd->parsed()) return check(file);
    return dump_skinned(file, dump, out);
  } catch (const std::exception& e) {  // the importer does not throw; a last line of defence
    std::fprintf(stderr, "%s: internal error: %s\n", file.c_str(), e.what());
    return kExitRejected;
  }
}
