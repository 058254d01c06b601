#pragma once
// A Frame as a vector figure: PDF (text as text, DejaVu Sans embedded) or SVG (<text>
// elements, the font embedded as @font-face), with paths for the geometry and images only
// for Raster items. The page is the frame's size at `dpi`: points = px * 72 / dpi.
#include <optional>
#include <string>

#include "viz/frame.h"

namespace ambient::vector {

enum class VectorFormat { kPdf, kSvg };

// the format a path's extension asks for (.pdf, .svg; case-sensitive), if any
std::optional<VectorFormat> vectorFormatOf(const std::string& path);

// The document's bytes.
std::string pdfDocument(const viz::Frame& frame, double dpi);
std::string svgDocument(const viz::Frame& frame, double dpi);

// Writes the document the path's extension names through a temporary file renamed into place
// (nothing is left on failure). Throws VectorError for another extension, a dpi <= 0, an
// empty frame, or a failure to draw or write.
void writeVectorFigure(const viz::Frame& frame, double dpi, const std::string& path);

}  // namespace ambient::vector
