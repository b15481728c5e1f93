#pragma once
// Golden files: `actual` against a file committed under tests/. With
// PENUMBRA_UPDATE_GOLDEN=1 the file is rewritten instead, and the test fails:
// updating is a step of its own that never passes a test (review the diff,
// then run again without the variable).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace penumbra::test_support {

inline bool updating_goldens() {
  const char* update = std::getenv("PENUMBRA_UPDATE_GOLDEN");
  return update != nullptr && std::string(update) == "1";
}

inline void expect_matches_golden(const std::string& path, const std::string& actual) {
  if (updating_goldens()) {
    std::ofstream(path, std::ios::binary) << actual;
    ADD_FAILURE() << "rewrote golden " << path << " (PENUMBRA_UPDATE_GOLDEN=1): review the diff and run again "
                  << "without the variable; an update never passes";
    return;
  }
  std::ifstream file(path, std::ios::binary);
  ASSERT_TRUE(file.good()) << path << " is missing; PENUMBRA_UPDATE_GOLDEN=1 writes it (and fails the run)";
  std::stringstream expected;
  expected << file.rdbuf();
  EXPECT_EQ(expected.str(), actual) << "differs from " << path
                                    << " (PENUMBRA_UPDATE_GOLDEN=1 rewrites it; review the diff)";
}

}  // namespace penumbra::test_support
