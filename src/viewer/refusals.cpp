// The refused edits, newest kept.
#include "viewer/refusals.h"

#include <algorithm>

namespace ambient::viewer {

void Refusals::set(const std::string& key, const std::string& message) {
  // the key becomes the newest; past the cap the oldest is dropped
  erase(key);
  messages_[key] = message;
  order_.push_back(key);
  while (order_.size() > kMaxKeys) {
    messages_.erase(order_.front());
    order_.pop_front();
  }
}

void Refusals::erase(const std::string& key) {
  if (messages_.erase(key) == 0) return;
  order_.erase(std::find(order_.begin(), order_.end(), key));
}

}  // namespace ambient::viewer
