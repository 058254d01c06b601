#pragma once
// The session's Dear ImGui panels: Playback (with export), Scene parameters, View,
// Diagnostics (with a live plot drawn by ambient's plot code), Sweep (the response curve of a
// [sweep]) and Help. Each panel reads the core and sends it commands (edits, seeks, export
// requests); what it lays out goes into the view's state. Call between UiContext::newFrame and
// endFrame.
#include <string>

namespace ambient::viewer {

class SessionCore;
struct ViewState;

void drawPanels(SessionCore& core, ViewState& view);
void drawPlaybackPanel(SessionCore& core, ViewState& view);
void drawScenePanel(SessionCore& core, ViewState& view);
void drawViewPanel(SessionCore& core, ViewState& view);
void drawDiagnosticsPanel(SessionCore& core, ViewState& view);
void drawSweepPanel(SessionCore& core, ViewState& view);
void drawHelpPanel(SessionCore& core, ViewState& view);
void drawPerturbPanel(SessionCore& core, ViewState& view);  // open in perturb mode (P)

// The keyboard and mouse controls, one per line ("Space  play / pause"), for the Help panel and
// `ambient view --help`.
std::string controlsHelp(bool esc_quits = true);

}  // namespace ambient::viewer
