#pragma once
// The session's Dear ImGui panels: Playback (with export), Scene parameters, View,
// Diagnostics (with a live plot drawn by ambient's plot code), Sweep (the response curve of a
// [sweep]) and Help. Each panel is a
// function of the session's public operations; call between UiContext::newFrame and endFrame.
#include <string>

namespace ambient::viewer {

class Session;

void drawPanels(Session& session);
void drawPlaybackPanel(Session& session);
void drawScenePanel(Session& session);
void drawViewPanel(Session& session);
void drawDiagnosticsPanel(Session& session);
void drawSweepPanel(Session& session);
void drawHelpPanel(Session& session);
void drawPerturbPanel(Session& session);  // open in perturb mode (P)

// The keyboard and mouse controls, one per line ("Space  play / pause"), for the Help panel and
// `ambient view --help`.
std::string controlsHelp(bool esc_quits = true);

}  // namespace ambient::viewer
