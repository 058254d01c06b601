// The PNG still sink and the parallel PNG sequence sink.
#include "output/png_sink.h"

#include <cctype>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "output/bounded_queue.h"

namespace ambient::output {
namespace {

// one still, written on finish() so abort() leaves nothing behind
class PngSink : public FrameSink {
 public:
  explicit PngSink(std::string path) : path_(std::move(path)) {}

  void write(const image::Image& frame, int index) override {
    if (frame_) throw EncodeError("'" + path_ + "' is a single still but got a second frame");
    frame_ = frame;
  }

  void finish() override {
    if (done_) return;
    done_ = true;
    if (!frame_) throw EncodeError("no frame was rendered for '" + path_ + "'");
    try {
      image::writePng(*frame_, path_, image::PngLevel::Small);
    } catch (const image::ImageError& e) {
      throw EncodeError(e.what());
    }
    frame_.reset();
  }

  void abort() override {
    done_ = true;
    frame_.reset();
  }

 private:
  std::string path_;
  std::optional<image::Image> frame_;
  bool done_ = false;
};

// numbered frames on worker threads; each worker writes whole files (temp + rename)
class PngSequenceSink : public FrameSink {
 public:
  PngSequenceSink(std::string directory, image::PngLevel level, int threads, std::string pattern)
      : directory_(std::move(directory)),
        pattern_(std::move(pattern)),
        level_(level),
        queue_(static_cast<size_t>(2 * std::max(1, threads))) {
    formatFrameName(pattern_, 0);  // validates the pattern before anything is created
    std::error_code ec;
    std::filesystem::create_directories(directory_, ec);
    if (ec || !std::filesystem::is_directory(directory_)) {
      throw EncodeError("cannot create directory '" + directory_ + "': " + ec.message());
    }
    for (int i = 0; i < std::max(1, threads); ++i) workers_.emplace_back([this] { work(); });
  }

  ~PngSequenceSink() override { abort(); }

  void write(const image::Image& frame, int index) override { submit(image::Image(frame), index); }

  void submit(image::Image&& frame, int index) override {
    rethrowError();
    if (done_) throw EncodeError("PNG sequence '" + directory_ + "' already finished");
    if (!queue_.push(Job{std::move(frame), index})) rethrowError();
  }

  void finish() override {
    if (done_) return;
    done_ = true;
    queue_.close();
    join();
    rethrowError();
  }

  void abort() override {
    done_ = true;
    queue_.cancel();
    join();
  }

 private:
  struct Job {
    image::Image frame;
    int index;
  };

  // a worker: encode until the queue is closed and empty; the first error stops everyone
  void work() {
    while (std::optional<Job> job = queue_.pop()) {
      try {
        const std::string name = formatFrameName(pattern_, job->index);
        image::writePng(job->frame, (std::filesystem::path(directory_) / name).string(), level_);
      } catch (const std::exception& e) {
        std::lock_guard lock(error_mutex_);
        if (error_.empty()) error_ = e.what();
        queue_.cancel();
      }
    }
  }

  void join() {
    for (auto& w : workers_) {
      if (w.joinable()) w.join();
    }
  }

  void rethrowError() {
    std::lock_guard lock(error_mutex_);
    if (!error_.empty()) throw EncodeError(error_);
  }

  std::string directory_, pattern_;
  image::PngLevel level_;
  BoundedQueue<Job> queue_;
  std::vector<std::thread> workers_;
  std::mutex error_mutex_;
  std::string error_;  // the first worker error, empty if none
  bool done_ = false;
};

}  // namespace

std::string formatFrameName(const std::string& pattern, int index) {
  // a tiny printf subset (%d, %0Nd, %%), so a user pattern can never be a format-string attack
  std::string out;
  int conversions = 0;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    size_t j = i + 1;
    const bool zero = j < pattern.size() && pattern[j] == '0';
    int width = 0;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) {
      width = std::min(width * 10 + (pattern[j++] - '0'), 32);
    }
    if (j >= pattern.size() || pattern[j] != 'd') {
      throw EncodeError("bad frame name pattern '" + pattern + "' (use e.g. frame_%05d.png)");
    }
    std::string digits = std::to_string(index);
    if (static_cast<int>(digits.size()) < width) {
      digits.insert(index < 0 && zero ? 1 : 0, width - digits.size(), zero ? '0' : ' ');
    }
    out += digits;
    ++conversions;
    i = j;
  }
  if (conversions != 1) {
    throw EncodeError("frame name pattern '" + pattern + "' needs exactly one %d conversion");
  }
  return out;
}

std::unique_ptr<FrameSink> makePngSink(const std::string& path) {
  return std::make_unique<PngSink>(path);
}

std::unique_ptr<FrameSink> makePngSequenceSink(const std::string& directory, image::PngLevel level,
                                               int threads, std::string pattern) {
  return std::make_unique<PngSequenceSink>(directory, level, threads, std::move(pattern));
}

}  // namespace ambient::output
