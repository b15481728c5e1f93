// The demo executable end to end: a scripted tour in a window under Xvfb
// (camera moves, technique switches, screenshots that must show a
// character's shadow), and a soak of random scripted input whose resident
// memory must stay flat. Both run build/bin/penumbra itself with the
// validation layer on and read what it prints.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <stb_image.h>

#include "game/script.h"
#include "frame/frame_loop.h"
#include "render/view_math.h"
#include "anim/animation_systems.h"
#include "gpu/testing/gpu_test_fixture.h"

namespace penumbra::game {
namespace {

namespace fs = std::filesystem;

const std::string kScene = PENUMBRA_CONTENT_DIR "/scene_10k.gltf";
constexpr uint32_t kWidth = 320, kHeight = 180;

fs::path work_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("penumbra_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs a shell command with its output in `log`; the exit status.
int run(const std::string& command, const fs::path& log) {
  const std::string line = command + " > '" + log.string() + "' 2>&1";
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The value of `key=` on the line starting with `prefix`, NaN when missing.
double field(const std::string& log, const std::string& prefix, const std::string& key) {
  const size_t line = log.rfind(prefix);
  if (line == std::string::npos) return std::nan("");
  const size_t at = log.find(" " + key + "=", line);
  if (at == std::string::npos) return std::nan("");
  return std::atof(log.c_str() + at + key.size() + 2);
}

struct Png {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  // Mean luminance (0..1) of a disc of pixels around (x, y).
  double mean_luminance(glm::vec2 centre, float radius) const {
    double sum = 0.0;
    int n = 0;
    for (int y = static_cast<int>(centre.y - radius); y <= static_cast<int>(centre.y + radius); ++y) {
      for (int x = static_cast<int>(centre.x - radius); x <= static_cast<int>(centre.x + radius); ++x) {
        if (x < 0 || y < 0 || x >= width || y >= height || glm::length(glm::vec2(x, y) - centre) > radius) continue;
        const uint8_t* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
        sum += (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
        ++n;
      }
    }
    return n ? sum / n : std::nan("");
  }
};

Png load_png(const fs::path& path) {
  Png png;
  int channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &png.width, &png.height, &channels, 4);
  if (pixels) {
    png.rgba.assign(pixels, pixels + static_cast<size_t>(png.width) * png.height * 4);
    stbi_image_free(pixels);
  }
  return png;
}

// Where the scene puts the idle character and what the camera's lens is,
// read through the engine (a headless loop, nothing drawn).
class SceneFacts : public GpuTest {
 protected:
  struct Facts {
    glm::vec3 bystander{0.0f};
    float vertical_fov = 0.0f;
  };
  Facts facts() {
    render::FrameLoopOptions options;
    options.scene_path = kScene;
    options.width = 16;
    options.height = 16;
    auto loop = render::FrameLoop::create(device(), options);
    EXPECT_TRUE(loop) << (loop ? "" : loop.error().message);
    Facts f;
    if (!loop) return f;
    const scene::Asset& asset = *loop.value()->asset();
    const auto& instance = loop.value()->registry().get<anim::AssetInstance>(loop.value()->scene().asset);
    for (size_t i = 0; i < asset.nodes.size(); ++i) {
      if (asset.nodes[i].name == "bystander") f.bystander = glm::vec3(instance.world[i][3]);
    }
    f.vertical_fov = loop.value()->registry().get<render::Camera>(loop.value()->scene().camera).vertical_fov_radians;
    return f;
  }
};

using DemoWindowed = SceneFacts;

// The shadow check the tour's screenshots must pass: the floor just beside
// the character, on the side away from the light (the light hangs over the
// origin), is darker than open floor on the light's side by a clear margin.
struct ShadowProbe {
  glm::vec2 under, open;
  float radius;
  bool shows_shadow(const Png& png, double* under_luma, double* open_luma) const {
    *under_luma = png.mean_luminance(under, radius);
    *open_luma = png.mean_luminance(open, radius);
    return *under_luma < 0.75 * *open_luma;
  }
};

TEST_F(DemoWindowed, ScriptedTourUnderXvfbShowsACharacterShadow) {
  const Facts scene = facts();
  ASSERT_NE(scene.bystander, glm::vec3(0.0f)) << "no node 'bystander' in " << kScene;
  const fs::path dir = work_dir("tour");
  // A camera 3.5 m in front of the character (+z) and 2.5 m up, looking at its feet.
  const glm::vec3 eye = scene.bystander + glm::vec3(0.0f, 2.5f, 3.5f);
  const glm::vec3 feet = scene.bystander + glm::vec3(0.0f, 0.0f, 0.3f);
  const glm::vec3 to_feet = glm::normalize(feet - eye);
  const float pitch = glm::degrees(std::asin(to_feet.y));
  char pose[128];
  std::snprintf(pose, sizeof pose, "camera %g %g %g 0 %g", eye.x, eye.y, eye.z, pitch);
  const std::string shot_off = (dir / "off.png").string(), shot_vir = (dir / "vir.png").string(),
                    shot_mvr = (dir / "mvr.png").string();
  std::ofstream(dir / "tour.txt") << "# the tour: fly, switch techniques, take screenshots\n"
                                  << "0.00 press P\n"
                                  << "0.00 hold W 0.4\n0.10 look 60 -20\n0.20 hold shift+D 0.2\n"
                                  << "0.30 press 2\n0.40 press 3\n0.50 press 1\n"
                                  << "0.60 " << pose << "\n"
                                  << "0.60 press 4\n0.70 screenshot " << shot_off << "\n"
                                  << "0.80 press 1\n0.90 screenshot " << shot_vir << "\n"
                                  << "1.00 press 2\n1.10 screenshot " << shot_mvr << "\n"
                                  << "1.20 quit\n";
  const fs::path log = dir / "log.txt";
  const int code = run("xvfb-run -a -s '-screen 0 1024x768x24' " PENUMBRA_DEMO_BINARY " --validate --scene '" +
                           kScene + "' --width " + std::to_string(kWidth) + " --height " + std::to_string(kHeight) +
                           " --views 8 --res 256 --script '" + (dir / "tour.txt").string() + "'",
                       log);
  const std::string output = read_text(log);
  ASSERT_EQ(code, 0) << output;
  ASSERT_NE(output.find("windowed swapchain"), std::string::npos) << "the run was not windowed:\n" << output;
  EXPECT_EQ(field(output, "summary:", "validation_errors"), 0.0) << output;
  EXPECT_GT(field(output, "summary:", "frames"), 60.0) << output;

  const glm::mat4 view_proj = render::camera_view_projection(eye, feet, scene.vertical_fov,
                                                             static_cast<float>(kWidth) / kHeight, 0.1f, 200.0f);
  const auto to_pixel = [&](glm::vec3 p) {
    const glm::vec4 clip = view_proj * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return glm::vec2((ndc.x * 0.5f + 0.5f) * kWidth, (ndc.y * 0.5f + 0.5f) * kHeight);
  };
  // Away from the light over the origin, on the floor, 0.6 m from the feet;
  // open floor 1.5 m towards the light.
  const glm::vec3 away = glm::normalize(glm::vec3(scene.bystander.x, 0.0f, scene.bystander.z));
  const ShadowProbe probe{to_pixel(scene.bystander + 0.6f * away), to_pixel(scene.bystander - 1.5f * away), 4.0f};

  const Png off = load_png(shot_off), vir = load_png(shot_vir), mvr = load_png(shot_mvr);
  ASSERT_EQ(off.width, static_cast<int>(kWidth));
  ASSERT_EQ(vir.width, static_cast<int>(kWidth));
  ASSERT_EQ(mvr.width, static_cast<int>(kWidth));
  double under = 0.0, open = 0.0;
  const auto report = [&](const char* name) {
    std::printf("%s: luminance under the character %.3f, in the open %.3f (pixels (%.0f, %.0f) and (%.0f, %.0f))\n",
                name, under, open, probe.under.x, probe.under.y, probe.open.x, probe.open.y);
  };
  EXPECT_TRUE(probe.shows_shadow(vir, &under, &open)) << "VIR: under " << under << ", open " << open;
  report("vir");
  EXPECT_TRUE(probe.shows_shadow(mvr, &under, &open)) << "MVR: under " << under << ", open " << open;
  report("mvr");
  // The broken case: with the shadow off the same check must fail, or it proves nothing.
  EXPECT_FALSE(probe.shows_shadow(off, &under, &open)) << "off: under " << under << ", open " << open;
  report("off");
  if (!HasFailure() && !std::getenv("PENUMBRA_KEEP_TEST_FILES")) fs::remove_all(dir);
}

// 2,000 frames of random play: two passes of the same 1,000-frame random
// script, each starting from the same state, so the first pass reaches every
// size the caches and pools will have and the second must not grow them.
TEST(DemoSoak, TwoThousandFramesOfRandomInputKeepResidentMemoryFlat) {
  const fs::path dir = work_dir("soak");
  const double pass_s = 1000.0 / 60.0;
  const Script random = random_script(2026, pass_s - 0.1, glm::uvec2(160, 90));  // with resizes
  Script soak;
  soak.source = "soak";
  for (int pass = 0; pass < 2; ++pass) {
    auto reset = parse_script(
        "0 camera 0 4.5 11 0 -20\n0 light 0 7 0\n0 views 4\n0 res 128\n0 technique vir\n0 resize 160 90\n", "reset");
    ASSERT_TRUE(reset);
    for (ScriptEvent e : reset.value().events) {
      e.time_s += pass * pass_s;
      soak.events.push_back(e);
    }
    for (ScriptEvent e : random.events) {
      e.time_s += pass * pass_s;
      soak.events.push_back(e);
    }
  }
  std::ofstream(dir / "soak.txt") << script_text(soak);
  const fs::path log = dir / "log.txt";
  const int code = run(std::string(PENUMBRA_DEMO_BINARY) + " --headless --validate --scene '" + kScene +
                           "' --width 160 --height 90 --frames 2000 --script '" + (dir / "soak.txt").string() + "'",
                       log);
  const std::string output = read_text(log);
  ASSERT_EQ(code, 0) << output.substr(output.size() > 4000 ? output.size() - 4000 : 0);
  EXPECT_EQ(field(output, "summary:", "frames"), 2000.0);
  EXPECT_EQ(field(output, "summary:", "validation_errors"), 0.0);
  // The second half's highest resident memory against the first half's (resident_memory.h).
  const double growth = field(output, "memory: rss_", "growth_percent");
  const size_t line = output.rfind("memory: rss_");
  ASSERT_NE(line, std::string::npos) << output.substr(output.size() > 4000 ? output.size() - 4000 : 0);
  EXPECT_LT(growth, 2.0) << output.substr(line);
  std::printf("%s\n", output.substr(line, output.find('\n', line) - line).c_str());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace penumbra::game
