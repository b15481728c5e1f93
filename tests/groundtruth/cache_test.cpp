// The disk cache: hits skip the computation and return the stored bits,
// anything that changes the key recomputes, broken files recompute.
#include "groundtruth/cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "scenes.h"

namespace penumbra::groundtruth {
namespace {

using namespace test_scenes;

class CacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("penumbra_gt_cache_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A small image with a background pixel and a value that is not a short decimal.
  std::function<metrics::VisibilityImage()> counting_compute() {
    return [this] {
      ++calls_;
      return metrics::VisibilityImage{2, 2, {1.0f / 3.0f, 0.0f, 1.0f, 0.125f}, {1, 0, 1, 1}};
    };
  }

  std::filesystem::path dir_;
  int calls_ = 0;
};

TEST_F(CacheTest, SecondCallWithTheSameKeyReadsTheFile) {
  const Result<CachedImage> first = cached_ground_truth(dir_, "key A", counting_compute());
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_FALSE(first.value().from_cache);
  EXPECT_TRUE(std::filesystem::exists(cache_file(dir_, "key A")));
  const Result<CachedImage> second = cached_ground_truth(dir_, "key A", counting_compute());
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_TRUE(second.value().from_cache);
  EXPECT_EQ(calls_, 1);
  const auto& a = first.value().image;
  const auto& b = second.value().image;
  EXPECT_EQ(b.width, a.width);
  EXPECT_EQ(b.height, a.height);
  EXPECT_EQ(b.receiver_mask, a.receiver_mask);
  ASSERT_EQ(b.visibility.size(), a.visibility.size());
  EXPECT_EQ(std::memcmp(b.visibility.data(), a.visibility.data(), a.visibility.size() * sizeof(float)), 0);
}

TEST_F(CacheTest, DifferentKeyRecomputes) {
  ASSERT_TRUE(cached_ground_truth(dir_, "key A", counting_compute()));
  const Result<CachedImage> other = cached_ground_truth(dir_, "key B", counting_compute());
  ASSERT_TRUE(other);
  EXPECT_FALSE(other.value().from_cache);
  EXPECT_EQ(calls_, 2);
  EXPECT_NE(cache_file(dir_, "key A"), cache_file(dir_, "key B"));
}

TEST_F(CacheTest, BrokenImageOrForeignKeyFileRecomputes) {
  ASSERT_TRUE(cached_ground_truth(dir_, "key A", counting_compute()));
  std::filesystem::resize_file(cache_file(dir_, "key A"), 10);  // truncated PFM
  Result<CachedImage> again = cached_ground_truth(dir_, "key A", counting_compute());
  ASSERT_TRUE(again);
  EXPECT_FALSE(again.value().from_cache);
  EXPECT_EQ(calls_, 2);
  // A key file that does not hold this key (a hash collision) is not a hit.
  std::filesystem::path key_path = cache_file(dir_, "key A");
  key_path.replace_extension(".key");
  std::ofstream(key_path) << "some other key";
  again = cached_ground_truth(dir_, "key A", counting_compute());
  ASSERT_TRUE(again);
  EXPECT_FALSE(again.value().from_cache);
  EXPECT_EQ(calls_, 3);
}

TEST_F(CacheTest, UnwritableDirectoryIsAnErrorNamingIt) {
  const Result<CachedImage> result = cached_ground_truth("/proc/penumbra_no_such_cache", "k", counting_compute());
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("/proc/penumbra_no_such_cache"), std::string::npos) << result.error().message;
}

TEST(CacheKey, Fnv1aMatchesPublishedValues) {
  // Reference values of the FNV-1a 64 test suite (isthe.com/chongo/tech/comp/fnv).
  EXPECT_EQ(fnv1a64(std::string_view("")), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64(std::string_view("a")), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64(std::string_view("foobar")), 0x85944171f73967e8ull);
}

TEST(CacheKey, GeometryHashSeesEveryBit) {
  Mesh mesh = occluder();
  const uint64_t base = hash_geometry(mesh.positions, mesh.indices);
  EXPECT_EQ(hash_geometry(mesh.positions, mesh.indices), base);
  mesh.positions[2].y = std::nextafter(mesh.positions[2].y, 10.0f);
  EXPECT_NE(hash_geometry(mesh.positions, mesh.indices), base);
  mesh = occluder();
  std::swap(mesh.indices[0], mesh.indices[1]);
  EXPECT_NE(hash_geometry(mesh.positions, mesh.indices), base);
  // Chaining: two meshes in a different order hash differently.
  const Mesh g = ground(), o = occluder();
  EXPECT_NE(hash_geometry(o.positions, o.indices, hash_geometry(g.positions, g.indices)),
            hash_geometry(g.positions, g.indices, hash_geometry(o.positions, o.indices)));
}

TEST(CacheKey, DescriptionChangesWithEveryInputButTheThreadCount) {
  const Camera camera = down_camera(32, 32);
  const RectLight light = area_light();
  const ConvergedOptions options{16, 1, 0};
  const std::string base = describe_converged(42, camera, 0.0, light, options);
  EXPECT_EQ(describe_converged(42, camera, 0.0, light, ConvergedOptions{16, 1, 7}), base);
  EXPECT_NE(describe_converged(43, camera, 0.0, light, options), base);
  EXPECT_NE(describe_converged(42, camera, 0.5, light, options), base);
  EXPECT_NE(describe_converged(42, camera, 0.0, light, ConvergedOptions{32, 1, 0}), base);
  EXPECT_NE(describe_converged(42, camera, 0.0, light, ConvergedOptions{16, 2, 0}), base);
  RectLight wider = light;
  wider.half_width = std::nextafter(wider.half_width, 1.0f);
  EXPECT_NE(describe_converged(42, camera, 0.0, wider, options), base);
  Camera moved = camera;
  moved.view_projection[3][0] += 1e-6f;
  EXPECT_NE(describe_converged(42, moved, 0.0, light, options), base);
  const glm::vec3 samples[] = {light.center};
  EXPECT_NE(describe_matched(42, camera, 0.0, samples), base);
}

TEST_F(CacheTest, CachesRealGroundTruth) {
  const auto scene = make_scene(true);
  const Camera camera = down_camera(24, 24);
  const ConvergedOptions options{4, 9, 0};
  const Mesh g = ground(), o = occluder();
  const uint64_t geometry = hash_geometry(o.positions, o.indices, hash_geometry(g.positions, g.indices));
  const std::string key = describe_converged(geometry, camera, 0.0, area_light(), options);
  auto compute = [&] {
    ++calls_;
    return render_converged(*scene, camera, area_light(), options).image;
  };
  const Result<CachedImage> first = cached_ground_truth(dir_, key, compute);
  const Result<CachedImage> second = cached_ground_truth(dir_, key, compute);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(calls_, 1);
  EXPECT_EQ(second.value().image.visibility, first.value().image.visibility);
}

}  // namespace
}  // namespace penumbra::groundtruth
