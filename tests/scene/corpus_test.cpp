// Every file of the conformance corpus and of the sample models, found by
// walking the folders so that files added later are covered too.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene/gltf_loader.h"

namespace {

namespace fs = std::filesystem;
using penumbra::scene::load_gltf;

std::vector<fs::path> gltf_files_under(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const auto ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb")) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());  // deterministic order
  return files;
}

const fs::path kShared = PENUMBRA_SHARED_DIR;

TEST(GltfCorpus, EveryMustRejectFileIsRejectedWithOneLineNamingTheFile) {
  const auto files = gltf_files_under(kShared / "gltf-conformance/must-reject");
  ASSERT_GE(files.size(), 60u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const auto result = load_gltf(path.string());
    ASSERT_FALSE(result.ok());
    const std::string& message = result.error().message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind(path.filename().string() + ": ", 0), 0u) << message;
    EXPECT_GT(message.size(), path.filename().string().size() + 4) << message;
  }
}

// The corpus README allows either outcome for these (no crash either way):
// valid_placeholder.glb has a GLB buffer with no data (filled by an extension),
// which tinygltf 2.7 refuses before we see the model.
bool either_outcome_allowed(const fs::path& path) { return path.filename() == "valid_placeholder.glb"; }

TEST(GltfCorpus, EveryMustLoadFileLoads) {
  const auto files = gltf_files_under(kShared / "gltf-conformance/must-load");
  ASSERT_GE(files.size(), 9u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const auto result = load_gltf(path.string());
    if (either_outcome_allowed(path) && !result.ok()) {
      EXPECT_EQ(result.error().message.rfind(path.filename().string() + ": ", 0), 0u);
      EXPECT_EQ(result.error().message.find('\n'), std::string::npos);
      continue;
    }
    ASSERT_TRUE(result.ok()) << result.error().message;
    for (const auto& w : result.value().warnings) EXPECT_EQ(w.find('\n'), std::string::npos) << w;
  }
}

TEST(GltfCorpus, EverySampleModelLoads) {
  const auto files = gltf_files_under(kShared / "gltf-samples");
  ASSERT_GE(files.size(), 15u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const auto result = load_gltf(path.string());
    ASSERT_TRUE(result.ok()) << result.error().message;
  }
}

}  // namespace
