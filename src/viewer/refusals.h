#pragma once
// Refusals: why the last edit of each key was refused, for the panels to show beside the key.
// At most kMaxKeys keys are kept (a key refused again moves to the newest; the oldest goes), so
// a client sending edits of ever new keys cannot grow the session's memory.
#include <cstddef>
#include <deque>
#include <map>
#include <string>

namespace ambient::viewer {

class Refusals {
 public:
  static constexpr size_t kMaxKeys = 32;

  void set(const std::string& key, const std::string& message);
  void erase(const std::string& key);
  // key -> the message
  const std::map<std::string, std::string>& byKey() const { return messages_; }

 private:
  std::map<std::string, std::string> messages_;
  std::deque<std::string> order_;  // the keys of messages_, oldest first
};

}  // namespace ambient::viewer
