#pragma once
// The messages a page sends the server over its WebSocket: one short line of ASCII text each,
// a letter naming the type, then its fields separated by single spaces:
//   m X Y              mouse moved to (X, Y) px of the image
//   b BUTTON DOWN      mouse button 0 left, 1 right, 2 middle; DOWN 1 pressed, 0 released
//   w DX DY            wheel, notches (DY > 0 up)
//   k KEY DOWN         a key by its name in viewer::Key ("Space", "Left", "A", "F1", ...)
//   o CTRL SHIFT ALT SUPER   the modifier keys, each 0 or 1
//   t CODEPOINT        one character of text input (Unicode, decimal)
//   r WIDTH HEIGHT SCALE     the canvas' size in device px and the device pixel ratio
//   e KEY VALUE        an edit of the scene, as --set KEY=VALUE
//   p ID               a ping: the server acknowledges ID with the first frame after it
//   c CODEC            the frames this page wants: "jpeg" (the default) or "h264"
// Anything else (another type, a missing or extra field, a number out of range, a message
// over kMaxMessageBytes) is refused with a reason: the server logs it and drops it.
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "viewer/input.h"

namespace ambient::web {

constexpr size_t kMaxMessageBytes = 4096;
constexpr int kMaxCanvasSide = 4096;  // px; a larger resize is refused

struct EditMessage {
  std::string key, value;
};
struct PingMessage {
  uint32_t id = 0;
};
// how a client's frames are encoded (ws_client.h: the frame header says which)
enum class Codec { Jpeg, H264 };
struct CodecMessage {
  Codec codec = Codec::Jpeg;
};
struct Refused {
  std::string reason;
};

using Message = std::variant<viewer::InputEvent, EditMessage, PingMessage, CodecMessage, Refused>;

// Parses one message; never throws.
Message parseMessage(std::string_view text);

// The name of a key as messages spell it, and back (nullopt-like: Key::Count when unknown).
const char* keyName(viewer::Key key);
viewer::Key keyByName(std::string_view name);

}  // namespace ambient::web
