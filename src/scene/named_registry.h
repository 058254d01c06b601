#pragma once
// A thread-safe list of named entries that hands out stable references: an entry is never
// changed in place, a replacement is a new entry (the old one stays alive, so a reference taken
// before it still reads the old, whole entry). The system registries (scene/system_sections.h,
// study/system.h) are two of these.
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ambient::scene {

template <class T>
class NamedRegistry {
 public:
  // Adds `value` as `name`, or replaces the entry of that name (keeping its place in the order).
  const T& add(const std::string& name, T value) {
    auto entry = std::make_shared<const T>(std::move(value));
    std::lock_guard lock(mutex_);
    retired_.push_back(entry);  // every entry ever handed out stays alive
    for (Slot& s : slots_)
      if (s.name == name) {
        s.entry = entry;
        return *entry;
      }
    slots_.push_back({name, entry});
    return *entry;
  }
  // the entry of `name` (nullptr for none); the reference stays valid for the program's life
  const T* find(const std::string& name) const {
    std::lock_guard lock(mutex_);
    for (const Slot& s : slots_)
      if (s.name == name) return s.entry.get();
    return nullptr;
  }
  // the current entries, in the order their names were first added
  std::vector<std::shared_ptr<const T>> all() const {
    std::lock_guard lock(mutex_);
    std::vector<std::shared_ptr<const T>> out;
    for (const Slot& s : slots_) out.push_back(s.entry);
    return out;
  }

 private:
  struct Slot {
    std::string name;
    std::shared_ptr<const T> entry;
  };
  mutable std::mutex mutex_;
  std::deque<Slot> slots_;
  std::vector<std::shared_ptr<const T>> retired_;
};

}  // namespace ambient::scene
