// PDF and SVG documents of a small Frame: page size from the dpi, text kept as text, the
// files written whole or not at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "temp_dir_test.h"
#include "vector/figure_writer.h"
#include "vector/vector_error.h"

namespace ambient::vector {
namespace {

viz::Frame labelled(const std::string& text) {
  viz::Frame f;
  f.width = 300;
  f.height = 150;
  viz::Panel p;
  p.viewport = {0, 0, 300, 150};
  p.world = {0, 1, 0, 1};
  viz::Polyline l;
  l.points = {{0.1f, 0.1f}, {0.9f, 0.9f}};
  p.items.push_back(l);
  viz::Text t;
  t.text = text;
  t.pos = {0.5f, 0.5f};
  t.size_px = 18;
  p.items.push_back(t);
  f.panels.push_back(p);
  return f;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FigureWriter, FormatComesFromTheExtension) {
  EXPECT_EQ(vectorFormatOf("a/b.pdf"), VectorFormat::kPdf);
  EXPECT_EQ(vectorFormatOf("b.svg"), VectorFormat::kSvg);
  EXPECT_FALSE(vectorFormatOf("b.png"));
  EXPECT_FALSE(vectorFormatOf(".pdf/"));
}

TEST(FigureWriter, PdfPageIsTheFrameAtItsDpi) {
  // 300 x 150 px at 150 dpi: 2 x 1 in = 144 x 72 pt (a thousandth short, see drawDocument)
  const std::string pdf = pdfDocument(labelled("x"), 150);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 143.999 71.999 ]"), std::string::npos) << pdf.substr(0, 2000);
}

TEST(FigureWriter, SvgHoldsTheTextAsTextEscaped) {
  const std::string svg = svgDocument(labelled("a < b & \"c\""), 72);
  EXPECT_NE(svg.find("width=\"299.999pt\""), std::string::npos);
  EXPECT_NE(svg.find(">a &lt; b &amp; &quot;c&quot;</text>"), std::string::npos);
  EXPECT_NE(svg.find("@font-face"), std::string::npos);
  // the text block sits inside the document, before its end
  EXPECT_LT(svg.find("<text"), svg.rfind("</svg>"));
}

class FigureFiles : public testing::TempDirTest {};

TEST_F(FigureFiles, WritesThePdfAndNothingElse) {
  writeVectorFigure(labelled("x"), 100, file("fig.pdf"));
  EXPECT_EQ(slurp(file("fig.pdf")).rfind("%PDF-", 0), 0u);
  EXPECT_EQ(entries(), 1);  // no temporary file left
}

TEST_F(FigureFiles, RefusesOtherExtensionsAndBadSizesWritingNothing) {
  EXPECT_THROW(writeVectorFigure(labelled("x"), 100, file("fig.png")), VectorError);
  EXPECT_THROW(writeVectorFigure(labelled("x"), 0, file("fig.pdf")), VectorError);
  EXPECT_THROW(writeVectorFigure(viz::Frame{}, 100, file("fig.svg")), VectorError);
  EXPECT_EQ(entries(), 0);
}

}  // namespace
}  // namespace ambient::vector
