#pragma once
// The error of the vector layer: a figure could not be drawn or written as PDF/SVG.
#include <stdexcept>

namespace ambient::vector {

class VectorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ambient::vector
