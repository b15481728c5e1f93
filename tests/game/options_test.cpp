// The demo's command line (game/options.h): what --vir-costs loads, and that
// a broken cost file or shadow setting stops the demo with exit status 2
// before anything starts.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "game/options.h"

namespace penumbra::game {
namespace {

std::optional<int> parse(std::vector<std::string> args, DemoOptions& options) {
  args.insert(args.begin(), "penumbra");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return parse_options(static_cast<int>(argv.size()), argv.data(), options);
}

TEST(DemoOptionsTest, VirCostsLoadsTheFileAndRefusesABrokenOne) {
  const std::string path = ::testing::TempDir() + "demo_options_costs.json";
  std::ofstream(path) << R"({"schema": "penumbra-hybrid-costs/1", "costs": {"point_view": 4.25}})";
  DemoOptions options;
  EXPECT_FALSE(parse({"--vir-costs", path}, options).has_value());
  ASSERT_TRUE(options.vir_costs.has_value());
  EXPECT_EQ(options.vir_costs->point_view, 4.25);
  EXPECT_EQ(options.vir_costs->raster_texel, points::HybridCosts{}.raster_texel);

  std::ofstream(path) << R"({"schema": "penumbra-hybrid-costs/1", "costs": {"point_view": -4}})";
  DemoOptions broken;
  EXPECT_EQ(parse({"--vir-costs", path}, broken), std::optional<int>(2));
  EXPECT_FALSE(broken.vir_costs.has_value());
  DemoOptions none;
  EXPECT_FALSE(parse({}, none).has_value());
  EXPECT_FALSE(none.vir_costs.has_value()) << "no file: the built-in constants";
  std::remove(path.c_str());
}

TEST(DemoOptionsTest, ShadowSetAssignmentsAreKeptAndABadOneStopsTheDemo) {
  DemoOptions options;
  EXPECT_FALSE(parse({"--shadow-set", "vir.density=2", "--shadow-set", "pcf=false"}, options).has_value());
  EXPECT_EQ(options.shadow_assignments, (std::vector<std::string>{"vir.density=2", "pcf=false"}));
  for (const char* bad : {"views=999", "vir.densty=2", "views"}) {
    DemoOptions refused;
    EXPECT_EQ(parse({"--shadow-set", bad}, refused), std::optional<int>(2)) << bad;
  }
  DemoOptions list;
  EXPECT_EQ(parse({"--list-shadow-settings"}, list), std::optional<int>(0));
}

}  // namespace
}  // namespace penumbra::game
