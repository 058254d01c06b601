#pragma once
// FramePng: /frame.png's encoder, on a thread of its own so that a large frame (a 4096 px
// canvas takes over a second) never holds up the network thread. One picture is encoded
// once: the next request for the same picture gets the same bytes.
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "image/image.h"

namespace ambient::web {

class FramePng {
 public:
  using Done = std::function<void(std::shared_ptr<const std::string> png)>;
  FramePng();
  ~FramePng();  // joins
  // Waits for the pictures asked for; none may be asked for after.
  void join();
  FramePng(const FramePng&) = delete;
  FramePng& operator=(const FramePng&) = delete;

  // Encodes `image` on the encoder's thread (or takes the last encoding of it) and calls
  // `done` there with the PNG.
  void encode(std::shared_ptr<const image::Image> image, Done done);

 private:
  struct Pool;
  std::unique_ptr<Pool> pool_;
  std::mutex mutex_;
  std::shared_ptr<const image::Image> last_image_;
  std::shared_ptr<const std::string> last_png_;
};

}  // namespace ambient::web
