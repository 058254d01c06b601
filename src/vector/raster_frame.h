#pragma once
// A Frame rasterized by cairo (an image surface): the vector path's drawing without a PDF or
// SVG in between, for tests that compare it with the GL renderer's pixels.
#include "image/image.h"
#include "viz/frame.h"

namespace ambient::vector {

// RGBA, straight alpha, frame.width x frame.height px. Throws VectorError for an empty frame.
image::Image rasterizeFrame(const viz::Frame& frame);

}  // namespace ambient::vector
