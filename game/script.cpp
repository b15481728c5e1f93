#include "game/script.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "render/asset_scene.h"
#include "render/shadow_settings_schema.h"

namespace penumbra::game {
namespace {

using Type = ScriptEvent::Type;

struct EventName {
  std::string_view name;
  Type type;
};
constexpr EventName kEvents[] = {
    {"camera", Type::Camera},       {"press", Type::Press},  {"hold", Type::Hold},
    {"look", Type::Look},           {"light", Type::Light},  {"technique", Type::Technique},
    {"views", Type::Views},         {"res", Type::Resolution}, {"lod", Type::Lod}, {"set", Type::Set}, {"resize", Type::Resize},
    {"screenshot", Type::Screenshot}, {"quit", Type::Quit}};

std::string_view event_name(Type type) {
  for (const EventName& e : kEvents) {
    if (e.type == type) return e.name;
  }
  return "?";
}

Error line_error(const std::string& source, int line, const std::string& what) {
  return Error{source + ":" + std::to_string(line) + ": " + what};
}

// Reads `count` floats; false when a number is missing or malformed.
bool read_floats(std::istringstream& in, float* out, int count) {
  for (int i = 0; i < count; ++i) {
    if (!(in >> out[i]) || !std::isfinite(out[i])) return false;
  }
  return true;
}

}  // namespace

Result<Script> parse_script(const std::string& text, const std::string& source) {
  Script script;
  script.source = source;
  std::istringstream lines(text);
  std::string line_text;
  int line = 0;
  while (std::getline(lines, line_text)) {
    ++line;
    if (const size_t hash = line_text.find('#'); hash != std::string::npos) line_text.resize(hash);
    std::istringstream in(line_text);
    ScriptEvent event;
    event.line = line;
    std::string name;
    if (!(in >> event.time_s)) {
      std::string rest;
      if (std::istringstream(line_text) >> rest) return line_error(source, line, "expected a time in seconds");
      continue;  // blank or comment
    }
    if (!std::isfinite(event.time_s) || event.time_s < 0.0) {
      return line_error(source, line, "the time must be a non-negative number of seconds");
    }
    if (!(in >> name)) return line_error(source, line, "expected an event after the time");
    const auto* found = std::find_if(std::begin(kEvents), std::end(kEvents),
                                     [&](const EventName& e) { return e.name == name; });
    if (found == std::end(kEvents)) return line_error(source, line, "unknown event '" + name + "'");
    event.type = found->type;
    std::string word;
    switch (event.type) {
      case Type::Camera:
        if (!read_floats(in, event.values, 5)) return line_error(source, line, "camera needs x y z yaw pitch");
        break;
      case Type::Press:
      case Type::Hold: {
        if (!(in >> word)) return line_error(source, line, name + " needs a key");
        if (word.rfind("shift+", 0) == 0) {
          event.shift = true;
          word = word.substr(6);
        }
        const std::optional<Key> key = key_from_name(word);
        if (!key) return line_error(source, line, "unknown key '" + word + "'");
        event.key = *key;
        if (event.type == Type::Hold && (!read_floats(in, event.values, 1) || event.values[0] < 0.0f)) {
          return line_error(source, line, "hold needs a key and a duration in seconds");
        }
        break;
      }
      case Type::Look:
        if (!read_floats(in, event.values, 2)) return line_error(source, line, "look needs dx dy in pixels");
        break;
      case Type::Light:
        if (!read_floats(in, event.values, 3)) return line_error(source, line, "light needs x y z");
        break;
      case Type::Technique: {
        if (!(in >> word)) return line_error(source, line, "technique needs a name");
        auto technique = render::parse_shadow_technique(word);
        if (!technique) return line_error(source, line, technique.error().message);
        event.technique = technique.value();
        break;
      }
      case Type::Views:
      case Type::Resolution:
      case Type::Lod: {
        long long number = -1;
        if (!(in >> number) || number < 0 || number > 16384 || (event.type != Type::Lod && number == 0)) {
          return line_error(source, line, name + " needs a count from " + (event.type == Type::Lod ? "0" : "1") +
                                              " to 16384");
        }
        event.number = static_cast<uint32_t>(number);
        break;
      }
      case Type::Set: {
        std::string value;
        if (!(in >> word >> value)) return line_error(source, line, "set needs a shadow setting and a value");
        // Checked against the table now, so a typo stops the script before it plays.
        render::ShadowSettings scratch;
        if (Status valid = render::set_shadow_setting(scratch, word, value); !valid)
          return line_error(source, line, valid.error().message);
        event.path = word + "=" + value;
        break;
      }
      case Type::Resize: {
        long long width = 0, height = 0;
        if (!(in >> width >> height) || width < 16 || height < 16 || width > 8192 || height > 8192)
          return line_error(source, line, "resize needs a width and a height from 16 to 8192");
        event.values[0] = static_cast<float>(width);
        event.values[1] = static_cast<float>(height);
        break;
      }
      case Type::Screenshot:
        if (!(in >> event.path)) return line_error(source, line, "screenshot needs a file name");
        break;
      case Type::Quit: break;
    }
    if (in >> word) return line_error(source, line, "unexpected '" + word + "' after the " + name + " event");
    script.events.push_back(event);
  }
  std::stable_sort(script.events.begin(), script.events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.time_s < b.time_s; });
  return script;
}

Result<Script> load_script(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return Error{"--script: cannot read " + path};
  std::ostringstream text;
  text << file.rdbuf();
  return parse_script(text.str(), path);
}

Script random_script(uint64_t seed, double seconds, glm::uvec2 size) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const Key held[] = {Key::W, Key::A, Key::S, Key::D, Key::Q, Key::E, Key::Left, Key::Right, Key::Up, Key::Down,
                      Key::Comma, Key::Period, Key::LeftBracket, Key::RightBracket, Key::Shift};
  const Key pressed[] = {Key::Num1, Key::Num2, Key::Num3, Key::Num4, Key::V, Key::R, Key::L, Key::P,
                         Key::Minus, Key::Equal, Key::F1, Key::F2, Key::F3, Key::F4, Key::F5, Key::N};
  Script script;
  script.source = "random:" + std::to_string(seed);
  for (double t = 0.0; t < seconds; t += 0.05 + 0.25 * unit(rng)) {
    ScriptEvent event;
    event.time_s = t;
    const float pick = unit(rng);
    if (pick < 0.45f) {
      event.type = Type::Hold;
      event.key = held[rng() % std::size(held)];
      event.values[0] = 0.1f + 0.6f * unit(rng);
    } else if (pick < 0.7f) {
      event.type = Type::Look;
      event.values[0] = 200.0f * (unit(rng) - 0.5f);
      event.values[1] = 100.0f * (unit(rng) - 0.5f);
    } else if (size.x > 0 && pick < 0.72f) {
      event.type = Type::Resize;
      const float scale = 0.5f + 0.25f * static_cast<float>(rng() % 4);
      event.values[0] = 2.0f * std::round(0.5f * scale * static_cast<float>(size.x));
      event.values[1] = 2.0f * std::round(0.5f * scale * static_cast<float>(size.y));
    } else {
      event.type = Type::Press;
      event.key = pressed[rng() % std::size(pressed)];
      event.shift = unit(rng) < 0.5f;  // V and R halve as often as they double
    }
    script.events.push_back(event);
  }
  return script;
}

Script soak_script(uint64_t seed, double seconds, const DemoControls& start, glm::uvec2 size) {
  const Script play = random_script(seed, seconds / 2.0 - 0.1, size);
  // The events that put the controls back where `start` has them.
  std::vector<ScriptEvent> reset(5);
  reset[0].type = Type::Camera;
  const FlyCamera& camera = start.camera;
  const float pose[5] = {camera.position.x, camera.position.y, camera.position.z, glm::degrees(camera.yaw_radians),
                         glm::degrees(camera.pitch_radians)};
  std::copy(std::begin(pose), std::end(pose), reset[0].values);
  reset[1].type = Type::Light;
  for (int i = 0; i < 3; ++i) reset[1].values[i] = start.light.center[i];
  reset[2].type = Type::Views;
  reset[2].number = start.views;
  reset[3].type = Type::Resolution;
  reset[3].number = start.resolution;
  reset[4].type = Type::Technique;
  reset[4].technique = start.technique;
  if (size.x > 0) {
    ScriptEvent resize;
    resize.type = Type::Resize;
    resize.values[0] = static_cast<float>(size.x);
    resize.values[1] = static_cast<float>(size.y);
    reset.push_back(resize);
  }
  Script soak;
  soak.source = "soak:" + std::to_string(seed);
  for (int pass = 0; pass < 2; ++pass) {
    const double offset = pass * seconds / 2.0;
    for (const std::vector<ScriptEvent>* events : {static_cast<const std::vector<ScriptEvent>*>(&reset), &play.events})
      for (ScriptEvent e : *events) {
        e.time_s += offset;
        soak.events.push_back(e);
      }
  }
  return soak;
}

std::string script_text(const Script& script) {
  std::string out = "# " + script.source + "\n";
  char line[256];
  for (const ScriptEvent& e : script.events) {
    const std::string key = std::string(e.shift ? "shift+" : "") + std::string(key_name(e.key));
    const std::string name(event_name(e.type));
    switch (e.type) {
      case Type::Camera:
        std::snprintf(line, sizeof line, "%.4f camera %g %g %g %g %g\n", e.time_s, e.values[0], e.values[1],
                      e.values[2], e.values[3], e.values[4]);
        break;
      case Type::Press: std::snprintf(line, sizeof line, "%.4f press %s\n", e.time_s, key.c_str()); break;
      case Type::Hold: std::snprintf(line, sizeof line, "%.4f hold %s %g\n", e.time_s, key.c_str(), e.values[0]); break;
      case Type::Look: std::snprintf(line, sizeof line, "%.4f look %g %g\n", e.time_s, e.values[0], e.values[1]); break;
      case Type::Light:
        std::snprintf(line, sizeof line, "%.4f light %g %g %g\n", e.time_s, e.values[0], e.values[1], e.values[2]);
        break;
      case Type::Technique:
        std::snprintf(line, sizeof line, "%.4f technique %s\n", e.time_s,
                      std::string(render::shadow_technique_name(e.technique)).c_str());
        break;
      case Type::Views:
      case Type::Resolution:
      case Type::Lod: std::snprintf(line, sizeof line, "%.4f %s %u\n", e.time_s, name.c_str(), e.number); break;
      case Type::Resize: std::snprintf(line, sizeof line, "%.4f resize %g %g\n", e.time_s, e.values[0], e.values[1]); break;
      case Type::Set: {
        const size_t eq = e.path.find('=');
        std::snprintf(line, sizeof line, "%.4f set %s %s\n", e.time_s, e.path.substr(0, eq).c_str(),
                      e.path.substr(eq + 1).c_str());
        break;
      }
      case Type::Screenshot: std::snprintf(line, sizeof line, "%.4f screenshot %s\n", e.time_s, e.path.c_str()); break;
      case Type::Quit: std::snprintf(line, sizeof line, "%.4f quit\n", e.time_s); break;
    }
    out += line;
  }
  return out;
}

void ScriptPlayer::advance(double time_s, DemoControls& controls, InputState& input) {
  input.look = false;
  input.mouse_delta = glm::vec2(0.0f);
  for (; next_ < script_.events.size() && script_.events[next_].time_s <= time_s + 1e-9; ++next_) {
    const ScriptEvent& e = script_.events[next_];
    switch (e.type) {
      case Type::Camera:
        controls.camera.position = {e.values[0], e.values[1], e.values[2]};
        controls.camera.yaw_radians = glm::radians(e.values[3]);
        controls.camera.pitch_radians = glm::radians(e.values[4]);
        break;
      case Type::Press: press_key(controls, e.key, e.shift); break;
      case Type::Hold:
        holds_.push_back({e.key, e.time_s + e.values[0]});
        if (e.shift) holds_.push_back({Key::Shift, e.time_s + e.values[0]});
        break;
      case Type::Look:
        input.look = true;
        input.mouse_delta += glm::vec2(e.values[0], e.values[1]);
        break;
      case Type::Light: controls.light.center = {e.values[0], e.values[1], e.values[2]}; break;
      case Type::Technique: controls.technique = e.technique; break;
      case Type::Views: controls.views = e.number; break;
      case Type::Resolution: controls.resolution = e.number; break;
      case Type::Lod: controls.lod = e.number; break;
      case Type::Set: controls.shadow_assignments.push_back(e.path); break;
      case Type::Resize: controls.resize_request = glm::uvec2(e.values[0], e.values[1]); break;
      case Type::Screenshot:
        controls.screenshot_requested = true;
        controls.screenshot_path = e.path;
        break;
      case Type::Quit: controls.quit_requested = true; break;
    }
  }
  // (The tolerance: a duration read as float, 0.2f, ends a hair after 0.3.)
  std::erase_if(holds_, [&](const Hold& h) { return h.until_s <= time_s + 1e-6; });
  input.held.fill(false);
  for (const Hold& h : holds_) input.held[static_cast<size_t>(h.key)] = true;
}

}  // namespace penumbra::game
