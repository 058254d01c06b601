#pragma once
// ConnectionTable: the HTTP connections open at once, by client address, and which of them
// wait for a request. It decides whether a new connection is let in: while there is room
// (at most `total` at once, `per_address` from one address) it is; when there is none, the
// oldest connection still waiting for its request's header makes room (its read is
// cancelled), so a few slow clients that send a byte a second cannot keep a normal page out
// (the page sends its whole request at once and never waits long). When no connection waits,
// the new one is refused. Only the network thread uses it.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace ambient::web {

class ConnectionTable {
 public:
  using Clock = std::chrono::steady_clock;
  using Closer = std::function<void()>;
  ConnectionTable(int total, int per_address) : total_(total), per_address_(per_address) {}

  // Lets a connection from `address` in (its id, > 0) or refuses it (0). May close one that
  // waits (calls its closer) to make room.
  uint64_t admit(const std::string& address, Clock::time_point now = Clock::now());
  // The connection's closer (called when it is chosen to make room).
  void setCloser(uint64_t id, Closer closer);
  // Whether it waits for a request (true from admit until its header is read; again between
  // requests of a kept-alive connection).
  void setWaiting(uint64_t id, bool waiting, Clock::time_point now = Clock::now());
  void remove(uint64_t id);
  // Closes every connection (calls each closer; each leaves the table when its session ends):
  // the server's shutdown.
  void closeAll();

  int size() const { return static_cast<int>(open_.size()); }
  int from(const std::string& address) const;
  long evicted() const { return evicted_; }
  long refused() const { return refused_; }

 private:
  struct Connection {
    std::string address;
    bool waiting = true;
    Clock::time_point since;  // when it began to wait
    Closer closer;
  };
  // the oldest waiting connection (of `address` when it is not empty); 0 when none
  uint64_t oldestWaiting(const std::string& address) const;
  bool evict(uint64_t id);

  int total_, per_address_;
  std::map<uint64_t, Connection> open_;
  std::map<std::string, int> per_address_count_;
  uint64_t next_id_ = 1;
  long evicted_ = 0, refused_ = 0;
};

}  // namespace ambient::web
