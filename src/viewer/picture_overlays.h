#pragma once
// What the view adds to the core's frame before drawing it: the panels' plots and a drag's
// spring. `bg` is the panels' window background (the plots' backing).
#include <imgui.h>

#include "viewer/session_core.h"
#include "viewer/view_state.h"
#include "viz/frame.h"

namespace ambient::viewer {

void addDiagnosticsPlot(viz::Frame& frame, const SessionCore& core, const ViewState& view, ImVec4 bg);
// also notes where each sweep value's point went (view.sweep_points_px, for clicks)
void addSweepPlot(viz::Frame& frame, SessionCore& core, ViewState& view, ImVec4 bg);
void addPerturbation(viz::Frame& frame, const SessionCore& core);

}  // namespace ambient::viewer
