// TempFile and the signal-safe registry of live temporary files.
#include "image/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "image/image_error.h"

namespace ambient::image {
namespace {

// the registry: a fixed array a signal handler can walk without locks or allocation. a slot is
// free (0), being filled or emptied by its owner (1), or holds a live path (2).
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
struct Slot {
  std::atomic<int> state{0};
  char path[kPathMax];
};
static_assert(std::atomic<int>::is_always_lock_free, "the registry needs lock-free atomics");
std::array<Slot, kSlots> g_slots;
std::atomic<unsigned> g_counter{0};

int registerPath(const std::string& path) {
  if (path.size() + 1 > kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (g_slots[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
      g_slots[i].state.store(2);
      return i;
    }
  }
  return -1;  // full: the file still works, only signal cleanup misses it
}

void unregisterPath(int slot) {
  if (slot < 0) return;
  g_slots[slot].state.store(1);
  g_slots[slot].path[0] = '\0';
  g_slots[slot].state.store(0);
}

std::string errnoText() { return std::strerror(errno); }

}  // namespace

TempFile::TempFile(std::string final_path, const std::string& suffix)
    : final_path_(std::move(final_path)) {
  // split into directory (kept as written, possibly empty) and file name
  const size_t slash = final_path_.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : final_path_.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? final_path_ : final_path_.substr(slash + 1);
  if (name.empty()) throw ImageError("not a file path: '" + final_path_ + "'");

  // a hidden name unique within the process (counter) and across processes (pid)
  temp_path_ = dir + "." + name + ".tmp-" + std::to_string(::getpid()) + "-" +
               std::to_string(g_counter.fetch_add(1)) + suffix;
  slot_ = registerPath(temp_path_);
}

TempFile::~TempFile() {
  if (!committed_) discard();
  unregisterPath(slot_);
}

void TempFile::commit(bool sync) {
  if (committed_ || discarded_)
    throw ImageError("temporary file for '" + final_path_ + "' already closed");

  // optional durability: flush the data before the rename makes it visible
  if (sync) {
    const int fd = ::open(temp_path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
      const std::string why = errnoText();
      if (fd >= 0) ::close(fd);
      throw ImageError("cannot sync '" + temp_path_ + "' for '" + final_path_ + "': " + why);
    }
    ::close(fd);
  }

  // rename is atomic within one file system, which is why the temp file sits beside the target
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    throw ImageError("cannot rename '" + temp_path_ + "' to '" + final_path_ + "': " + errnoText());
  }
  committed_ = true;
  unregisterPath(slot_);
  slot_ = -1;
}

void TempFile::discard() noexcept {
  if (committed_ || discarded_) return;
  ::unlink(temp_path_.c_str());
  discarded_ = true;
  unregisterPath(slot_);
  slot_ = -1;
}

void removeAllTempFiles() noexcept {
  for (auto& slot : g_slots) {
    if (slot.state.load() == 2) ::unlink(slot.path);
  }
}

int liveTempFileCount() noexcept {
  int n = 0;
  for (auto& slot : g_slots) n += slot.state.load() == 2 ? 1 : 0;
  return n;
}

}  // namespace ambient::image
