// PDF and SVG documents from a Frame through cairo's PDF and SVG surfaces.
#include "vector/figure_writer.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cstdio>
#include <fstream>
#include <functional>

#include "image/atomic_file.h"
#include "vector/frame_painter.h"
#include "vector/svg_text.h"
#include "vector/vector_error.h"

namespace ambient::vector {
namespace {

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw VectorError(std::string(what) + ": " + cairo_status_to_string(status));
}

// Draws the frame on a surface of its size in points (make(closure, w_pt, h_pt)), pixels
// scaled to points; returns the texts as placed, for a writer that emits them itself.
std::vector<TextPlacement> drawDocument(const viz::Frame& frame, double dpi, TextMode mode,
                                        const std::function<cairo_surface_t*(double, double)>& make) {
  if (frame.width <= 0 || frame.height <= 0) throw VectorError("the figure has no size");
  if (!(dpi > 0)) throw VectorError("the figure's dpi must be positive");
  // the page a thousandth of a point short of px * 72 / dpi: a rasterizer that rounds the
  // page's pixel size up (pdftoppm) would otherwise get one more row when the product lands a
  // rounding error above a whole number (3.8 in at 200 dpi: 273.6 pt -> 760.0000000001 px)
  const double pt_per_px = 72.0 / dpi;
  cairo_surface_t* surface = make(frame.width * pt_per_px - 1e-3, frame.height * pt_per_px - 1e-3);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, pt_per_px, pt_per_px);
  const std::vector<TextPlacement> texts = paintFrame(cr, frame, mode);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check(drawn, "drawing the figure failed");
  check(finished, "finishing the document failed");
  return texts;
}

}  // namespace

std::optional<VectorFormat> vectorFormatOf(const std::string& path) {
  auto ends = [&](const std::string& e) {
    return path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".pdf")) return VectorFormat::kPdf;
  if (ends(".svg")) return VectorFormat::kSvg;
  return std::nullopt;
}

std::string pdfDocument(const viz::Frame& frame, double dpi) {
  std::string bytes;
  drawDocument(frame, dpi, TextMode::kGlyphs, [&](double w, double h) {
    cairo_surface_t* s = cairo_pdf_surface_create_for_stream(appendBytes, &bytes, w, h);
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "ambient");
    return s;
  });
  return bytes;
}

std::string svgDocument(const viz::Frame& frame, double dpi) {
  // cairo draws the geometry; the text goes in as <text> after it (text is always on top)
  std::string bytes;
  const std::vector<TextPlacement> texts = drawDocument(frame, dpi, TextMode::kCollect, [&](double w, double h) {
    cairo_surface_t* s = cairo_svg_surface_create_for_stream(appendBytes, &bytes, w, h);
    cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PT);
    return s;
  });
  const size_t end = bytes.rfind("</svg>");
  if (end == std::string::npos) throw VectorError("cairo's SVG has no closing </svg>");
  bytes.insert(end, svgTextBlock(texts, 72.0 / dpi));
  return bytes;
}

void writeVectorFigure(const viz::Frame& frame, double dpi, const std::string& path) {
  const std::optional<VectorFormat> format = vectorFormatOf(path);
  if (!format) throw VectorError("'" + path + "' is neither a .pdf nor a .svg");
  const std::string bytes = *format == VectorFormat::kPdf ? pdfDocument(frame, dpi) : svgDocument(frame, dpi);

  // the whole document into a temporary file beside the target, then renamed into place
  image::TempFile temp(path);
  {
    std::ofstream out(temp.path(), std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw VectorError("cannot write '" + path + "'");
  }
  try {
    temp.commit();
  } catch (const std::exception& e) {
    throw VectorError(e.what());
  }
}

}  // namespace ambient::vector
