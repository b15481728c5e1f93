#pragma once
// Internal to scene/: every file that includes tinygltf does it through here,
// so all translation units see the same configuration (its inline
// constructor depends on these macros):
// - TINYGLTF_NO_FS: no file-system callbacks of its own; ours confine every URI
//   to the asset's folder (fs_callbacks.cpp).
// - No stb_image/stb_image_write inside tinygltf: our image callback only
//   stores encoded bytes, import_images.cpp decodes them after range checks.
#include <fstream>  // tinygltf 2.7's writer uses std::ofstream even with TINYGLTF_NO_FS

#define TINYGLTF_NO_FS
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
