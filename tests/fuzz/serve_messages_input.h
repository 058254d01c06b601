#pragma once
// The serve-messages fuzz target's body, shared with its regression test: parse the bytes as
// a page's WebSocket message (src/web/messages.h). Whatever the bytes, the parser returns, and
// what it accepts is within the documented bounds; a violation aborts (the fuzzer reports it).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "web/messages.h"

namespace ambient::fuzz {

inline void require(bool ok) {
  if (!ok) std::abort();
}

inline void checkEvent(const viewer::InputEvent& e) {
  using namespace viewer;
  if (const auto* m = std::get_if<MouseMove>(&e)) require(std::isfinite(m->x) && std::fabs(m->x) <= 1e5f && std::fabs(m->y) <= 1e5f);
  if (const auto* b = std::get_if<MouseButton>(&e)) require(b->button >= 0 && b->button < 3);
  if (const auto* w = std::get_if<Wheel>(&e)) require(std::fabs(w->dx) <= 100 && std::fabs(w->dy) <= 100);
  if (const auto* k = std::get_if<KeyEvent>(&e)) require(k->key != Key::Count);
  if (const auto* t = std::get_if<TextInput>(&e)) require(t->codepoint >= 0x20 && t->codepoint <= 0x10FFFF);
  if (const auto* r = std::get_if<Resize>(&e))
    require(r->width >= 16 && r->height >= 16 && r->width <= web::kMaxCanvasSide && r->height <= web::kMaxCanvasSide &&
            r->ui_scale >= 0.25f && r->ui_scale <= 8);
}

inline void parseServeMessage(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const web::Message m = web::parseMessage(text);
  if (const auto* e = std::get_if<viewer::InputEvent>(&m)) checkEvent(*e);
  if (const auto* edit = std::get_if<web::EditMessage>(&m)) require(!edit->key.empty() && !edit->value.empty() && edit->value.size() <= 1024);
  if (std::holds_alternative<web::CodecMessage>(m)) require(text == "c jpeg" || text == "c h264");
  if (std::get_if<web::Refused>(&m) == nullptr) require(size <= web::kMaxMessageBytes);
}

}  // namespace ambient::fuzz
