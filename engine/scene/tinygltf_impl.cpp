// The one translation unit that compiles tinygltf's implementation. Third-party
// code: built without our warning flags (see CMakeLists.txt). Debian's
// libstb.so carries stb_image's implementation, so STB_IMAGE_IMPLEMENTATION is
// defined nowhere.
#define TINYGLTF_IMPLEMENTATION
#include "scene/tinygltf_config.h"
