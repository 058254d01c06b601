// The edit list and its --set form.
#include "viewer/edits.h"

#include <algorithm>

#include "study/perturb.h"

namespace ambient::viewer {

Edits::Edits(const std::vector<std::string>& initial) {
  for (const std::string& o : initial) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos) items_.push_back({o, ""});  // the validator names it
    else if (eq > 0 && o[eq - 1] == '+') items_.push_back({o.substr(0, eq), o.substr(eq + 1)});  // name+={...}
    else set(o.substr(0, eq), o.substr(eq + 1));
  }
}

void Edits::set(const std::string& key, const std::string& value) {
  for (auto& [k, v] : items_)
    if (k == key) {
      v = value;
      return;
    }
  items_.push_back({key, value});
}

void Edits::append(const std::string& list, const std::string& table) { items_.push_back({list + "+", table}); }

std::vector<std::string> Edits::appended(const std::string& list) const {
  std::vector<std::string> out;
  for (const auto& [k, v] : items_)
    if (k == list + "+") out.push_back(v);
  return out;
}

void Edits::erase(const std::string& key) {
  items_.erase(std::remove_if(items_.begin(), items_.end(), [&](const auto& kv) { return kv.first == key; }),
               items_.end());
}

bool Edits::has(const std::string& key) const {
  return std::any_of(items_.begin(), items_.end(), [&](const auto& kv) { return kv.first == key; });
}

std::vector<std::string> Edits::overrides() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : items_) out.push_back(v.empty() ? k : k + "=" + v);  // a bare word: the validator names it
  return out;
}

std::vector<std::string> Edits::with(const std::string& key, const std::string& value) const {
  Edits copy = *this;
  copy.set(key, value);
  return copy.overrides();
}

std::vector<std::string> Edits::without(const std::string& key) const {
  Edits copy = *this;
  copy.erase(key);
  return copy.overrides();
}

bool Edits::affectsSimulation(const std::string& key) {
  // the frame rate and the video's length set the sample grid the history is kept on
  if (key == "render.fps" || key == "render.duration") return true;
  for (const char* prefix : {"view.", "render.", "scene.title", "figure.", "sweep."})
    if (key.rfind(prefix, 0) == 0) return false;
  return true;
}

std::string formatNumber(double v) { return study::tomlNumber(v); }

}  // namespace ambient::viewer
