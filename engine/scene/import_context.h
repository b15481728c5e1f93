#pragma once
// Internal to scene/: the state shared by the import passes, and how they
// report. A defect throws ImportFailure (caught once, in loader.cpp, and
// turned into Result's Error) so that the decode code reads straight down;
// no exception leaves the module.
#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "scene/tinygltf_config.h"

#include "scene/asset.h"
#include "scene/gltf_loader.h"

namespace penumbra::scene::detail {

struct ImportFailure {
  std::string message;  // one line, already prefixed with the file name
};

// Makes any text one line: newlines become "; ", trailing blanks go.
std::string one_line(std::string_view text);

// What the JSON pre-scan learned that tinygltf does not keep.
struct JsonFacts {
  std::vector<uint64_t> buffer_byte_lengths;  // declared buffers[].byteLength
  std::vector<std::string> image_mime_types;  // declared images[].mimeType ("" if none; tinygltf overwrites it from a data: URI)
  std::vector<int> ignored_cameras;           // of a type not in the list (a warning): no node uses them
  std::string rewritten_json;                 // non-empty: the JSON tinygltf parses instead, with those cameras made valid
};

// Encoded image bytes handed to our tinygltf image callback (uri and data:
// images only; bufferView images are read after their range is checked).
struct ImageBytes {
  std::map<int, std::vector<uint8_t>> encoded;
};

struct ImportContext {
  const tinygltf::Model& model;
  const LoadOptions& options;
  std::string file;
  JsonFacts facts;
  ImageBytes images;
  std::vector<std::string>* warnings = nullptr;

  [[noreturn]] void fail(std::string_view where, const std::string& defect) const;
  void warn(std::string_view where, const std::string& defect) const;
};

[[noreturn]] void fail_file(std::string_view file, std::string_view where, const std::string& defect);

}  // namespace penumbra::scene::detail
