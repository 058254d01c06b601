// Figure composition: one plot per [[figure.panel]], laid out on a grid.
#include "study/figure.h"

#include <algorithm>
#include <cmath>

#include "study/csv_writer.h"
#include "study/figure_panels.h"
#include "viz/figure_layout.h"
#include "viz/style.h"

namespace ambient::study {

viz::Frame buildFigure(const scene::SceneDocument& doc, const std::vector<std::string>& sets,
                       const scene::SceneSpec& spec, std::vector<FigureRow>* data) {
  // size from inches and dpi; text and lines in points at dpi / 72 px each
  const scene::FigureSpec& fig = spec.figure;
  viz::Frame frame;
  frame.width = static_cast<int>(std::lround(fig.width_in * fig.dpi));
  frame.height = static_cast<int>(std::lround(fig.height_in * fig.dpi));
  frame.background = viz::toColor(spec.view.background);
  const float pt = static_cast<float>(fig.dpi / 72.0);
  const float title_px = fig.title.empty() ? 0 : viz::figureTitlePx(pt);
  const std::vector<viz::PixelRect> rects =
      viz::layoutPanels(frame.width, frame.height, static_cast<int>(fig.panels.size()), fig.columns, title_px);

  // each panel: gather its data, then draw it into its rectangle
  for (size_t i = 0; i < fig.panels.size(); ++i) {
    const PanelContext ctx{doc, sets, spec, fig.panels[i], static_cast<int>(i) + 1, pt,
                           rects[i].w / std::max(1.0f, rects[i].h)};
    PanelPlot plot = buildPanel(ctx);
    const viz::PlotArea area = viz::drawPlot(frame, rects[i], plot.plot, pt);
    if (plot.underlay) plot.underlay(frame, area);
    // the data behind the plot: every series with a name
    for (size_t k = 0; data && k < plot.plot.series.size() && k < plot.names.size(); ++k) {
      const viz::PlotSeries& s = plot.plot.series[k];
      if (plot.names[k].empty()) continue;
      for (size_t j = 0; j < s.x.size() && j < s.y.size(); ++j)
        data->push_back({static_cast<int>(i) + 1, plot.names[k], s.x[j], s.y[j]});
    }
  }
  if (!fig.title.empty()) viz::addFigureTitle(frame, fig.title, pt);
  return frame;
}

void writeFigureData(const std::string& path, const std::vector<FigureRow>& rows) {
  CsvWriter out(path, {"panel", "series", "x", "y"});
  for (const FigureRow& r : rows) {
    std::string series = r.series;
    for (char& c : series)
      if (c == ',') c = ';';
    out.rowText({std::to_string(r.panel), series, formatNumber(r.x), formatNumber(r.y)});
  }
  out.commit();
}

}  // namespace ambient::study
