#pragma once
// The error type of the image layer (PNG files, temporary files).
#include <stdexcept>

namespace ambient::image {

// Thrown when an image file cannot be read or written; the message names the path.
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ambient::image
