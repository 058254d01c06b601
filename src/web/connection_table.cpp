// Admission of HTTP connections, and who makes room.
#include "web/connection_table.h"

#include <vector>

namespace ambient::web {

uint64_t ConnectionTable::admit(const std::string& address, Clock::time_point now) {
  // room from this address first, then room in all; each may cost one waiting connection
  if (from(address) >= per_address_ && !evict(oldestWaiting(address))) return ++refused_, 0;
  if (size() >= total_ && !evict(oldestWaiting(""))) return ++refused_, 0;
  const uint64_t id = next_id_++;
  open_[id] = Connection{address, true, now, nullptr};
  ++per_address_count_[address];
  return id;
}

void ConnectionTable::setCloser(uint64_t id, Closer closer) {
  const auto it = open_.find(id);
  if (it != open_.end()) it->second.closer = std::move(closer);
}

void ConnectionTable::setWaiting(uint64_t id, bool waiting, Clock::time_point now) {
  const auto it = open_.find(id);
  if (it == open_.end()) return;
  if (waiting && !it->second.waiting) it->second.since = now;
  it->second.waiting = waiting;
}

void ConnectionTable::remove(uint64_t id) {
  const auto it = open_.find(id);
  if (it == open_.end()) return;
  const auto count = per_address_count_.find(it->second.address);
  if (count != per_address_count_.end() && --count->second <= 0) per_address_count_.erase(count);
  open_.erase(it);
}

void ConnectionTable::closeAll() {
  // a closer may end its session at once, which removes it from open_: copy them first
  std::vector<Closer> closers;
  for (auto& [id, c] : open_)
    if (c.closer) closers.push_back(c.closer);
  for (const Closer& close : closers) close();
}

int ConnectionTable::from(const std::string& address) const {
  const auto it = per_address_count_.find(address);
  return it == per_address_count_.end() ? 0 : it->second;
}

uint64_t ConnectionTable::oldestWaiting(const std::string& address) const {
  uint64_t oldest = 0;
  Clock::time_point since = Clock::time_point::max();
  for (const auto& [id, c] : open_)
    if (c.waiting && (address.empty() || c.address == address) && c.since < since) oldest = id, since = c.since;
  return oldest;
}

bool ConnectionTable::evict(uint64_t id) {
  const auto it = open_.find(id);
  if (it == open_.end()) return false;
  Closer closer = std::move(it->second.closer);
  remove(id);  // its place is free now, whenever its socket goes
  ++evicted_;
  if (closer) closer();
  return true;
}

}  // namespace ambient::web
