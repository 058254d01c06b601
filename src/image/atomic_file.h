#pragma once
// Temporary files beside their final path, renamed into place when complete, so a reader never
// sees a half-written PNG or MP4 and an interrupted run leaves nothing behind.
#include <string>

namespace ambient::image {

// Owns a temporary path in the same directory as a final path. The file itself is created by
// whoever writes to path(). commit() renames it to the final path; if it was never committed,
// the destructor removes it. While alive, the temporary path is listed in a process-wide
// registry so that removeAllTempFiles() (from a signal handler) can delete it.
class TempFile {
 public:
  // Picks "<dir>/.<name>.tmp-<pid>-<counter><suffix>" for final_path "<dir>/<name>". The
  // suffix lets a caller keep an extension that a library looks at (".mp4").
  explicit TempFile(std::string final_path, const std::string& suffix = "");
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return temp_path_; }
  const std::string& finalPath() const { return final_path_; }
  bool committed() const { return committed_; }

  // Renames the temporary file to the final path (replacing an existing file). With sync, the
  // file's data is flushed to disk first (fsync). Throws ImageError naming both paths; the
  // temporary file is then still removed by the destructor.
  void commit(bool sync = false);
  // Removes the temporary file now (if it exists); later calls and the destructor do nothing.
  void discard() noexcept;

 private:
  std::string final_path_;
  std::string temp_path_;
  int slot_ = -1;  // index in the registry, -1 if the registry was full
  bool committed_ = false;
  bool discarded_ = false;
};

// Deletes every temporary file of live TempFile objects in this process. Async-signal-safe
// (only reads a fixed array and calls unlink), so a SIGINT/SIGTERM handler may call it.
void removeAllTempFiles() noexcept;

// Number of temporary files currently registered (for tests).
int liveTempFileCount() noexcept;

}  // namespace ambient::image
