#pragma once
// The session_edit fuzz target's body, shared with its regression test: edits of a live
// viewer::Session as `ambient serve`'s page sends them. The input is lines; a first line
// "vortex" picks the vortex scene (else the beanie scene), every other line is a page message,
// parsed by web::parseMessage as the server does, and each "e KEY VALUE" it accepts goes to
// Session::edit (at most kMaxEdits); then the session ticks and renders a frame, so the edited
// scene is simulated and drawn. An edit may be refused, never throw; a frame may not throw and
// nothing may crash. One session per scene lives across inputs (a session costs tens of ms);
// each input's edits are taken back after it, or the session is made anew.
#include <memory>
#include <string>
#include <string_view>

#include "viewer/session.h"
#include "web/messages.h"

namespace ambient::fuzz {

constexpr size_t kMaxEdits = 16;

inline viewer::SessionOptions sessionEditOptions(const std::string& scene) {
  viewer::SessionOptions o;
  o.scene = std::string(AMBIENT_SOURCE_DIR) + "/scenes/" + scene;
  o.width = 160;  // px: small frames, the panels squeezed as on a small page
  o.height = 96;
  o.playing = true;
  o.esc_quits = false;
  return o;
}

// the session of `vortex` or the beanie scene, without the edits of the last input
inline viewer::Session& sessionFor(bool vortex) {
  // never destroyed: a session ending at exit would outlive the registries its threads read
  static auto* sessions = new std::unique_ptr<viewer::Session>[2];
  std::unique_ptr<viewer::Session>& s = sessions[vortex];
  if (s)
    for (const std::string& o : s->edits().overrides()) s->unedit(o.substr(0, o.find('=')));
  if (!s || !s->edits().overrides().empty())
    s = std::make_unique<viewer::Session>(sessionEditOptions(vortex ? "fig5_3_ejection_flow.toml" : "beanie_passive.toml"));
  s->playback().seek(0);
  return *s;
}

inline void runSessionEdits(std::string_view bytes) {
  const bool vortex = bytes.substr(0, 7) == "vortex\n";
  viewer::Session& session = sessionFor(vortex);
  size_t edits = 0;
  for (size_t start = 0; start < bytes.size() && edits < kMaxEdits;) {
    size_t end = bytes.find('\n', start);
    if (end == std::string_view::npos) end = bytes.size();
    const web::Message m = web::parseMessage(bytes.substr(start, end - start));
    start = end + 1;
    const auto* edit = std::get_if<web::EditMessage>(&m);
    if (!edit) continue;
    (void)session.edit(edit->key, edit->value);
    ++edits;
  }
  // a frame a little way into the run of whatever the edits left
  session.tick(0.1);
  session.render();
  session.tick(0.1);
  session.render();
}

}  // namespace ambient::fuzz
