#include "viewer/view_script.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "scene/text_file.hpp"

namespace orbit::viewer {
namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::size_t wholeNumber(const std::string& text, const std::string& what, std::size_t lo) {
  const double v = base::parseNumber(text, what);
  if (v != std::floor(v) || v < double(lo) || v > 1e6)
    throw InputError(what + " must be a whole number from " + std::to_string(lo) + " to 1000000, got '" + text + "'");
  return static_cast<std::size_t>(v);
}

void expectCount(const std::vector<std::string>& w, std::size_t lo, std::size_t hi, const char* usage) {
  if (w.size() < lo || w.size() > hi) throw InputError(std::string("expected '") + usage + "'");
}

double pixel(const std::string& text, const char* what) {
  const double v = base::parseNumber(text, what);
  if (std::abs(v) > 1e6)
    throw InputError(std::string(what) + " '" + text + "' is not a pixel position (|v| <= 1000000)");
  return v;
}

/// drag X0 Y0 X1 Y1 [left|right|middle] [steps N] [shift]
ScriptCommand parseDrag(const std::vector<std::string>& w) {
  const char* usage = "drag X0 Y0 X1 Y1 [left|right|middle] [steps N] [shift]";
  expectCount(w, 5, 9, usage);
  ScriptCommand c;
  c.kind = ScriptCommand::Kind::Drag;
  c.x0 = pixel(w[1], "X0");
  c.y0 = pixel(w[2], "Y0");
  c.x1 = pixel(w[3], "X1");
  c.y1 = pixel(w[4], "Y1");
  for (std::size_t i = 5; i < w.size(); ++i) {
    if (w[i] == "left") {
      c.button = MouseButton::Left;
    } else if (w[i] == "right") {
      c.button = MouseButton::Right;
    } else if (w[i] == "middle") {
      c.button = MouseButton::Middle;
    } else if (w[i] == "shift") {
      c.modifiers.shift = true;
    } else if (w[i] == "steps" && i + 1 < w.size()) {
      c.steps = wholeNumber(w[++i], "steps", 1);
    } else {
      throw InputError("unexpected '" + w[i] + "' in a drag (expected '" + usage + "')");
    }
  }
  return c;
}

/// key NAME, with any ctrl+ and shift+ prefixes
ScriptCommand parseKey(const std::vector<std::string>& w) {
  expectCount(w, 2, 2, "key NAME");
  ScriptCommand c;
  c.kind = ScriptCommand::Kind::Key;
  std::string name = w[1];
  for (;;) {
    if (name.rfind("ctrl+", 0) == 0) {
      c.modifiers.control = true;
      name = name.substr(5);
    } else if (name.rfind("shift+", 0) == 0) {
      c.modifiers.shift = true;
      name = name.substr(6);
    } else {
      break;
    }
  }
  const auto key = keyFromName(name);
  if (!key)
    throw InputError("unknown key '" + w[1] + "' (known: t f r space e h p escape q 1-9, with ctrl+ or shift+)");
  c.key = *key;
  return c;
}

ScriptCommand parseLine(const std::vector<std::string>& w) {
  const std::string& verb = w[0];
  if (verb == "drag") return parseDrag(w);
  if (verb == "key") return parseKey(w);
  ScriptCommand c;
  if (verb == "scroll") {
    expectCount(w, 2, 2, "scroll DY");
    c.kind = ScriptCommand::Kind::Scroll;
    c.amount = base::parseNumber(w[1], "DY");
  } else if (verb == "wait") {
    expectCount(w, 2, 2, "wait FRAMES");
    c.kind = ScriptCommand::Kind::Wait;
    c.frames = wholeNumber(w[1], "FRAMES", 0);
  } else if (verb == "screenshot") {
    expectCount(w, 2, 2, "screenshot PATH");
    c.kind = ScriptCommand::Kind::Screenshot;
    c.path = w[1];
  } else if (verb == "quit") {
    expectCount(w, 1, 1, "quit");
    c.kind = ScriptCommand::Kind::Quit;
  } else {
    throw InputError("unknown command '" + verb + "' (expected drag, scroll, key, wait, screenshot or quit)");
  }
  return c;
}

}  // namespace

std::vector<ScriptCommand> parseScript(const std::string& text, const std::string& name) {
  std::vector<ScriptCommand> commands;
  std::istringstream in(text);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    // A control byte (binary data, UTF-16 without a byte order mark) is refused before the
    // words are read: a NUL in a quoted word would cut the message short.
    const auto control = std::find_if(line.begin(), line.end(), [](char ch) {
      const auto u = static_cast<unsigned char>(ch);
      return (u < 0x20 && !std::isspace(u)) || u == 0x7f;
    });
    if (control != line.end()) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(*control));
      throw InputError(name + ":" + std::to_string(number) + ": control character " + byte +
                       ": not a text file (UTF-16 or binary?)");
    }
    const std::vector<std::string> w = words(line.substr(0, line.find('#')));  // # starts a comment
    if (w.empty()) continue;
    try {
      ScriptCommand c = parseLine(w);
      c.line = number;
      commands.push_back(std::move(c));
    } catch (const InputError& e) {
      throw InputError(name + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return commands;
}

std::vector<ScriptCommand> loadScript(const std::string& path) {
  // A pipe is fine (`--script <(...)`).
  return parseScript(scene::readUserText(path, "script file", /*regularOnly=*/false), path);
}

void ScriptPlayer::step(ViewerInput& input, const std::function<void(const std::string&)>& screenshot) {
  while (next_ < commands_.size()) {
    const ScriptCommand& c = commands_[next_];
    switch (c.kind) {
      case ScriptCommand::Kind::Drag: {
        if (progress_ == 0) {
          input.cursorMoved(c.x0, c.y0);
          input.mouseButton(c.button, true, c.modifiers);
        }
        ++progress_;
        const double s = double(progress_) / double(c.steps);
        input.cursorMoved(c.x0 + (c.x1 - c.x0) * s, c.y0 + (c.y1 - c.y0) * s);
        if (progress_ == c.steps) {
          input.mouseButton(c.button, false, c.modifiers);
          progress_ = 0;
          ++next_;
        }
        return;  // one step a frame
      }
      case ScriptCommand::Kind::Wait:
        if (progress_ < c.frames) {
          if (++progress_ == c.frames) {
            progress_ = 0;
            ++next_;
          }
          return;
        }
        ++next_;  // wait 0
        break;
      case ScriptCommand::Kind::Scroll:
        input.scroll(c.amount);
        ++next_;
        break;
      case ScriptCommand::Kind::Key:
        input.key(c.key, c.modifiers);
        ++next_;
        break;
      case ScriptCommand::Kind::Screenshot:
        screenshot(c.path);
        ++next_;
        break;
      case ScriptCommand::Kind::Quit:
        next_ = commands_.size();
        break;
    }
  }
  input.key(Key::Q, {});  // the end of the script quits
}

}  // namespace orbit::viewer
