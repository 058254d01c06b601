#pragma once
// [figure] stills: runs what every panel needs (time series, sweeps, paths, flow snapshots) and
// lays the plots out in one frame; the data behind each plot can be written as CSV.
#include <string>
#include <vector>

#include "scene/load_scene.h"
#include "viz/frame.h"

namespace ambient::study {

// one plotted point: which panel, which series, and its coordinates
struct FigureRow {
  int panel;
  std::string series;
  double x, y;
};

// Builds the figure of `spec` (spec.figure.present). Panel runs are new specs from `doc` with
// `sets`, then the panel's own `set`, then its family value. Throws SceneError for a bad panel
// key, SimulationError for a failed run.
viz::Frame buildFigure(const scene::SceneDocument& doc, const std::vector<std::string>& sets,
                       const scene::SceneSpec& spec, std::vector<FigureRow>* data);

// panel, series, x, y rows through a temporary file
void writeFigureData(const std::string& path, const std::vector<FigureRow>& rows);

}  // namespace ambient::study
