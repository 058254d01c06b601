// The HTML report of `ambient snapshot check` (snapshot_report.h): one page, no external file,
// images as data: URIs, a few lines of script for the expected/actual toggle and slider.
#include "app/snapshot_report.h"

#include <algorithm>
#include <sstream>

#include "app/snapshot_files.h"
#include "image/base64.h"

namespace ambient::app {
namespace {

const char* kStyle = R"(
body{font:14px/1.4 system-ui,sans-serif;margin:1.5em;color:#222;background:#fafafa}
h1{font-size:1.4em}h2{font-size:1.15em;margin:0 0 .4em}
.case{background:#fff;border:1px solid #ddd;border-left:6px solid #2a2;border-radius:4px;padding:1em;margin:1em 0}
.case.FAIL,.case.ERROR{border-left-color:#d22}.case.MISSING{border-left-color:#e90}
.status{font-weight:bold;margin-right:.5em}.FAIL .status,.ERROR .status{color:#d22}.MISSING .status{color:#b70}
.numbers{font-family:monospace;white-space:pre-wrap}
dl{display:grid;grid-template-columns:max-content auto;gap:.1em 1em;margin:.5em 0}dt{color:#666}dd{margin:0;font-family:monospace}
.images{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}
figure{margin:0}figcaption{color:#666;font-size:.9em}
img{max-width:100%;image-rendering:pixelated;border:1px solid #ccc;display:block}
.images figure{flex:1 1 0;min-width:120px;max-width:33%}
.flip{margin-top:1em}.stack{position:relative;display:block;width:fit-content;max-width:100%;margin-top:.5em;line-height:0}
.stack img{border:0}.stack img.over{position:absolute;left:0;top:0;width:100%;height:100%}
.flip label{margin-left:1em}
nav a{margin-right:1em}
)";

// flip: the button shows one image or the other, the slider blends (0 expected … 100 actual)
const char* kScript = R"(
function show(flip, v) {
  const over = flip.querySelector('img.over'), slider = flip.querySelector('input.blend');
  slider.value = v;
  over.style.opacity = v / 100;
  flip.dataset.showing = v == 0 ? 'expected' : v == 100 ? 'actual' : 'blend';
  flip.querySelector('button.toggle').textContent = v == 100 ? 'show expected' : 'show actual';
  flip.querySelector('.showing').textContent = flip.dataset.showing;
}
for (const flip of document.querySelectorAll('.flip')) {
  flip.querySelector('button.toggle').addEventListener('click', () => show(flip, flip.dataset.showing == 'actual' ? 0 : 100));
  flip.querySelector('input.blend').addEventListener('input', e => show(flip, Number(e.target.value)));
}
)";

std::string dataUri(const std::vector<uint8_t>& png) {
  return "data:image/png;base64," + image::base64(png.data(), png.size());
}

std::string figure(const char* role, const std::vector<uint8_t>& png) {
  return std::string("<figure><figcaption>") + role + "</figcaption><img class=\"" + role + "\" alt=\"" + role +
         "\" src=\"" + dataUri(png) + "\"></figure>";
}

// the case's scene, time, size, overrides and tolerance
void describeCase(std::ostringstream& h, const SnapshotOutcome& o) {
  const SnapshotCase& c = o.c;
  auto row = [&](const char* k, const std::string& v) { h << "<dt>" << k << "</dt><dd>" << escapeMarkup(v) << "</dd>"; };
  h << "<dl>";
  row("scene", c.scene_as_written);
  if (c.at) {
    std::ostringstream s;
    s << *c.at << " s";
    row("at", s.str());
  }
  if (c.width || c.height)
    row("size", (c.width ? std::to_string(*c.width) : "auto") + " x " + (c.height ? std::to_string(*c.height) : "auto") + " px");
  std::string sets;
  for (const std::string& s : c.sets) sets += (sets.empty() ? "" : "  ") + ("--set " + s);
  if (!sets.empty()) row("overrides", sets);
  std::ostringstream tol;
  tol << "max_abs " << c.tolerance.max_abs << ", max_fraction " << c.tolerance.max_fraction;
  if (!c.reason.empty()) tol << " (" << c.reason << ")";
  row("tolerance", tol.str());
  row("golden", o.golden);
  h << "</dl>";
}

// expected | actual | diff, and the flip between the first two
void images(std::ostringstream& h, const SnapshotOutcome& o) {
  if (o.status == SnapshotStatus::Pass) {
    if (!o.actual_png.empty())
      h << "<details><summary>picture</summary><div class=\"images\">" << figure("actual", o.actual_png)
        << "</div></details>";
    return;
  }
  h << "<div class=\"images\">";
  if (!o.expected_png.empty()) h << figure("expected", o.expected_png);
  if (!o.actual_png.empty()) h << figure("actual", o.actual_png);
  if (!o.diff_png.empty()) h << figure("diff", o.diff_png);
  h << "</div>";
  if (o.expected_png.empty() || o.actual_png.empty()) return;
  h << "<div class=\"flip\" data-showing=\"expected\"><button class=\"toggle\" type=\"button\">show actual</button>"
    << "<label>expected <input class=\"blend\" type=\"range\" min=\"0\" max=\"100\" value=\"0\"> actual</label>"
    << " showing: <span class=\"showing\">expected</span><div class=\"stack\">"
    << "<img class=\"under\" alt=\"expected\" src=\"" << dataUri(o.expected_png) << "\">"
    << "<img class=\"over\" alt=\"actual\" style=\"opacity:0\" src=\"" << dataUri(o.actual_png) << "\"></div></div>";
}

void section(std::ostringstream& h, const SnapshotOutcome& o) {
  const char* word = statusWord(o.status);
  h << "<section class=\"case " << (o.status == SnapshotStatus::Pass ? "PASS" : word) << "\" id=\"case-"
    << escapeMarkup(o.c.name) << "\" data-status=\"" << word << "\"><h2><span class=\"status\">" << word
    << "</span>" << escapeMarkup(o.c.name) << "</h2><p class=\"numbers\">" << escapeMarkup(o.message) << "</p>";
  describeCase(h, o);
  images(h, o);
  h << "</section>\n";
}

// failures first (FAIL, ERROR, MISSING), then the passing cases, each in manifest order
int rank(SnapshotStatus s) {
  switch (s) {
    case SnapshotStatus::Fail: return 0;
    case SnapshotStatus::Error: return 1;
    case SnapshotStatus::Missing: return 2;
    case SnapshotStatus::Pass: return 3;
  }
  return 4;
}

}  // namespace

std::string escapeMarkup(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string writeHtmlReport(const std::string& dir, const SnapshotManifest& m,
                            const std::vector<SnapshotOutcome>& outcomes, const std::string& summary) {
  std::vector<const SnapshotOutcome*> order;
  for (const SnapshotOutcome& o : outcomes) order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [](auto* a, auto* b) { return rank(a->status) < rank(b->status); });
  std::ostringstream h;
  h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ambient snapshots: "
    << escapeMarkup(summary) << "</title><style>" << kStyle << "</style></head><body>\n"
    << "<h1>ambient snapshot check</h1><p class=\"summary\">" << escapeMarkup(m.path) << ": " << escapeMarkup(summary)
    << "</p><nav>";
  for (const SnapshotOutcome* o : order)
    h << "<a href=\"#case-" << escapeMarkup(o->c.name) << "\">" << statusWord(o->status) << " " << escapeMarkup(o->c.name) << "</a>";
  h << "</nav>\n";
  for (const SnapshotOutcome* o : order) section(h, *o);
  h << "<script>" << kScript << "</script></body></html>\n";
  const std::string index = dir + "/index.html";
  writeFileAtomically(index, h.str());
  return index;
}

}  // namespace ambient::app
