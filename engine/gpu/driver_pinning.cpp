#include "gpu/driver_pinning.h"

#include <dlfcn.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace penumbra {
namespace {

// "library_path" of every lvp_icd.*.json in the loader's standard ICD folders.
// A tiny string search is enough for these one-key files; no JSON parser needed.
std::vector<std::string> lavapipe_library_paths() {
  std::vector<std::string> paths;
  for (const char* dir : {"/usr/share/vulkan/icd.d", "/etc/vulkan/icd.d", "/usr/local/share/vulkan/icd.d"}) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("lvp_icd", 0) != 0 || entry.path().extension() != ".json") continue;
      std::ifstream file(entry.path());
      std::stringstream text;
      text << file.rdbuf();
      const std::string json = text.str();
      size_t key = json.find("\"library_path\"");
      if (key == std::string::npos) continue;
      size_t open = json.find('"', json.find(':', key) + 1);
      size_t close = open == std::string::npos ? open : json.find('"', open + 1);
      if (close != std::string::npos) paths.push_back(json.substr(open + 1, close - open - 1));
    }
  }
  paths.push_back("libvulkan_lvp.so");  // the soname, in case no manifest was found
  return paths;
}

}  // namespace

void pin_vulkan_driver_libraries() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::vector<std::string> libraries = lavapipe_library_paths();
    libraries.push_back("libVkLayer_khronos_validation.so");
    for (const std::string& library : libraries) {
      // The handle is deliberately never closed: RTLD_NODELETE keeps the
      // library mapped for the life of the process. Failure is fine (not installed).
      (void)dlopen(library.c_str(), RTLD_NOW | RTLD_NODELETE | RTLD_LOCAL);
    }
  });
}

}  // namespace penumbra
