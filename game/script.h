#pragma once
// --script FILE: timed input events replayed on the demo's clock (frame
// index x the fixed time step), so a script drives the same frames on any
// machine. One event per line, '#' starts a comment:
//
//   # seconds  event       arguments
//   0.0        camera      6 5 8 -30 -20   # position x y z, yaw and pitch (degrees)
//   0.0        press       P               # a key press (names: controls.h Key; "shift+V")
//   0.5        hold        W 1.0           # hold a key for 1.0 s
//   1.0        look        120 -40         # turn the camera like a mouse drag of (dx, dy) pixels
//   1.5        light       0 6 1           # the light's centre
//   2.0        technique   mvr             # off, vir, mvr, mvr_layered, mvr_multiview, pcss
//   2.0        views 8  |  res 512  |  lod 1
//   2.5        set         vir.density 2   # any shadow setting (penumbra --list-shadow-settings)
//   3.0        screenshot  shot.png
//   4.0        quit
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "game/controls.h"

namespace penumbra::game {

struct ScriptEvent {
  enum class Type : uint8_t { Camera, Press, Hold, Look, Light, Technique, Views, Resolution, Lod, Set, Resize, Screenshot, Quit };
  double time_s = 0.0;
  Type type = Type::Quit;
  Key key = Key::Escape;
  bool shift = false;
  float values[5] = {};  // camera: x y z yaw pitch; hold: seconds; look: dx dy; light: x y z; resize: width height
  uint32_t number = 0;   // views, res, lod
  render::ShadowTechnique technique = render::ShadowTechnique::Off;
  std::string path;      // screenshot; set: "name=value"
  int line = 0;          // where it came from, for messages
};

struct Script {
  std::string source;  // the file, for messages
  std::vector<ScriptEvent> events;  // by time, file order among equal times
};

// Errors name the file and line: "tour.txt:7: unknown key 'X'".
Result<Script> parse_script(const std::string& text, const std::string& source);
Result<Script> load_script(const std::string& path);

// Random play for soak runs: `seconds` of events (camera moves, holds, key
// presses, technique, V and R switches, and with a `size` resizes to half,
// three quarters, all and five quarters of it), the same for the same seed.
Script random_script(uint64_t seed, double seconds, glm::uvec2 size = glm::uvec2(0));
// Soak play: `seconds` of two passes of the same random play, each starting
// from `start`'s camera, light, technique, V and R (and `size`, the frame's),
// so the first pass reaches every size the pools and caches will have and
// resident memory must hold still over the second.
Script soak_script(uint64_t seed, double seconds, const DemoControls& start, glm::uvec2 size = glm::uvec2(0));
std::string script_text(const Script& script);

// Replays a script into controls and input, frame by frame.
class ScriptPlayer {
 public:
  explicit ScriptPlayer(Script script) : script_(std::move(script)) {}
  // Applies every event due by `time_s` and sets the held keys and mouse
  // motion for this frame in `input`.
  void advance(double time_s, DemoControls& controls, InputState& input);
  bool finished() const { return next_ == script_.events.size() && holds_.empty(); }

 private:
  struct Hold {
    Key key;
    double until_s;
  };
  Script script_;
  size_t next_ = 0;
  std::vector<Hold> holds_;
};

}  // namespace penumbra::game
