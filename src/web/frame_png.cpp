// /frame.png on its own thread.
#include "web/frame_png.h"

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include "image/png.h"

namespace ambient::web {

struct FramePng::Pool {
  boost::asio::thread_pool threads{1};
};

FramePng::FramePng() : pool_(std::make_unique<Pool>()) {}

FramePng::~FramePng() { join(); }

void FramePng::join() { pool_->threads.join(); }

void FramePng::encode(std::shared_ptr<const image::Image> image, Done done) {
  boost::asio::post(pool_->threads, [this, image = std::move(image), done = std::move(done)] {
    std::shared_ptr<const std::string> png;
    {
      std::lock_guard lock(mutex_);
      if (image == last_image_) png = last_png_;
    }
    if (!png) {
      const std::vector<uint8_t> bytes = image::encodePng(*image);
      png = std::make_shared<const std::string>(bytes.begin(), bytes.end());
      std::lock_guard lock(mutex_);
      last_image_ = image;
      last_png_ = png;
    }
    done(std::move(png));
  });
}

}  // namespace ambient::web
