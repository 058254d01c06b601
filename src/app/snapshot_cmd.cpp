// `ambient snapshot check|update MANIFEST`: every case of a manifest rendered by worker
// processes of `ambient render`, compared with its golden as `ambient compare` does (check), or
// written as the new golden (update); the HTML report and JUnit XML for CI.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/errors.h"
#include "app/signals.h"
#include "app/snapshot_files.h"
#include "app/snapshot_outcome.h"
#include "app/snapshot_report.h"
#include "app/snapshot_workers.h"
#include "image/atomic_file.h"
#include "image/png.h"

namespace ambient::app {
namespace {

namespace fs = std::filesystem;

// one case's render: the temporary PNG (removed when this goes) and how the worker ended
struct Rendered {
  std::unique_ptr<image::TempFile> file;
  WorkerResult worker;
};

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// the `ambient render` command line of a case
std::vector<std::string> renderCommand(const SnapshotCase& c, const std::string& out) {
  std::vector<std::string> a = {"render", c.scene, "-o", out, "-q"};
  if (c.at) a.insert(a.end(), {"--at", number(*c.at)});
  if (c.width) a.insert(a.end(), {"--width", std::to_string(*c.width)});
  if (c.height) a.insert(a.end(), {"--height", std::to_string(*c.height)});
  for (const std::string& s : c.sets) a.insert(a.end(), {"--set", s});
  return a;
}

// every case into a temporary PNG under $TMPDIR, `jobs` workers at a time
std::vector<Rendered> renderAll(const std::vector<SnapshotCase>& cases, int jobs) {
  std::vector<Rendered> out(cases.size());
  std::vector<std::vector<std::string>> commands;
  const fs::path tmp = fs::temp_directory_path();
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string final_path = (tmp / ("ambient-snapshot-" + std::to_string(getpid()) + "-" + cases[i].name + ".png")).string();
    out[i].file = std::make_unique<image::TempFile>(final_path, ".png");
    commands.push_back(renderCommand(cases[i], out[i].file->path()));
  }
  const std::vector<WorkerResult> results = runWorkers(commands, jobs, [] { return stopRequested(); });
  for (size_t i = 0; i < cases.size(); ++i) out[i].worker = results[i];
  return out;
}

// the worker's complaint without the "ambient: " prefix, on one line
std::string workerMessage(const WorkerResult& w) {
  std::string m = w.errors;
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  if (m.rfind("ambient: ", 0) == 0) m = m.substr(9);
  for (char& ch : m)
    if (ch == '\n') ch = ' ';
  if (m.size() > 600) m = m.substr(0, 600) + "…";
  return "render failed (exit " + std::to_string(w.exit_code) + "): " + (m.empty() ? "no message" : m);
}

// "12 of 14400 pixels … (160x90)": describe() without its PASS/FAIL word
std::string numbers(const image::CompareResult& r) {
  const std::string d = image::describe(r);
  const size_t colon = d.find(": ");
  return colon == std::string::npos ? d : d.substr(colon + 2);
}

// check one rendered case against its golden; failures keep the actual and diff images in `out`
SnapshotOutcome checkCase(const SnapshotManifest& m, const SnapshotCase& c, const Rendered& r,
                          const std::string& out, bool for_report) {
  SnapshotOutcome o;
  o.c = c;
  o.golden = m.goldenPath(c);
  o.seconds = r.worker.seconds;
  if (r.worker.exit_code != 0) {
    o.message = workerMessage(r.worker);
    return o;
  }
  o.actual_png = readFileBytes(r.file->path());
  const image::Image actual = image::decodePng(o.actual_png.data(), o.actual_png.size(), c.name);
  o.actual = out + "/" + c.name + ".actual.png";
  if (!fs::is_regular_file(o.golden)) {
    o.status = SnapshotStatus::Missing;
    writeFileAtomically(o.actual, o.actual_png);
    o.message = "no golden " + o.golden + "; create it with: ambient snapshot update " + m.path +
                " --only " + c.name + " (the picture it would hold: " + o.actual + ")";
    return o;
  }
  o.expected_png = readFileBytes(o.golden);
  const image::Image expected = image::readPng(o.golden);
  o.compare = image::compareImages(expected, actual, c.tolerance);
  o.status = o.compare.pass ? SnapshotStatus::Pass : SnapshotStatus::Fail;
  o.message = numbers(o.compare);
  if (o.compare.pass) {
    o.actual.clear();
    if (!for_report) {
      o.actual_png.clear();
      o.expected_png.clear();
    }
    return o;
  }
  // a failure: the actual image and the diff beside each other
  writeFileAtomically(o.actual, o.actual_png);
  if (o.compare.same_size) {
    o.diff = out + "/" + c.name + ".diff.png";
    o.diff_png = image::encodePng(image::diffImage(expected, actual, c.tolerance.max_abs));
    writeFileAtomically(o.diff, o.diff_png);
  }
  o.message += "; actual " + o.actual + (o.diff.empty() ? "" : ", diff " + o.diff);
  return o;
}

// 2 when a worker refused its input (a case's scene or override), else 1 for any failure
int exitCodeOf(const std::vector<Rendered>& rendered, bool any_failed) {
  for (const Rendered& r : rendered)
    if (r.worker.exit_code == kBadInput) return kBadInput;
  return any_failed ? kMismatch : kOk;
}

void printLine(const char* word, const std::string& name, const std::string& text) {
  std::printf("%-9s %-24s %s\n", word, name.c_str(), text.c_str());
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int runCheck(const SnapshotArgs& a, const SnapshotManifest& m, const std::vector<SnapshotCase>& cases) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string out = !a.out.empty() ? a.out : !a.report.empty() ? a.report : "snapshot-out";
  std::vector<Rendered> rendered = renderAll(cases, a.jobs);
  if (stopRequested()) return 128 + stopSignal();
  // one line per case, in manifest order
  std::vector<SnapshotOutcome> outcomes;
  int counts[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < cases.size(); ++i) {
    outcomes.push_back(checkCase(m, cases[i], rendered[i], out, !a.report.empty()));
    const SnapshotOutcome& o = outcomes.back();
    ++counts[static_cast<int>(o.status)];
    printLine(statusWord(o.status), o.c.name, o.message);
  }
  const double wall = secondsSince(t0);
  char summary[256];
  std::snprintf(summary, sizeof summary, "%d passed, %d failed, %d missing, %d errors of %zu cases in %.1f s",
                counts[0], counts[1], counts[2], counts[3], cases.size(), wall);
  std::printf("snapshot check: %s\n", summary);
  if (!a.report.empty()) {
    const std::string index = writeHtmlReport(a.report, m, outcomes, summary);
    std::printf("report: %s\n", index.c_str());
  }
  if (!a.junit.empty()) writeJunit(a.junit, m, outcomes, wall);
  std::fflush(stdout);
  return exitCodeOf(rendered, counts[0] != static_cast<int>(cases.size()));
}

// update one case's golden: new, changed (beyond the tolerance) or unchanged (kept as it is)
bool updateCase(const SnapshotManifest& m, const SnapshotCase& c, const Rendered& r, int counts[3]) {
  if (r.worker.exit_code != 0) {
    printLine("ERROR", c.name, workerMessage(r.worker));
    return false;
  }
  const std::string golden = m.goldenPath(c);
  const std::vector<uint8_t> bytes = readFileBytes(r.file->path());
  if (!fs::is_regular_file(golden)) {
    writeFileAtomically(golden, bytes);
    ++counts[0];
    printLine("new", c.name, golden);
    return true;
  }
  const image::Image actual = image::decodePng(bytes.data(), bytes.size(), c.name);
  const image::CompareResult cr = image::compareImages(image::readPng(golden), actual, c.tolerance);
  if (cr.pass) {
    ++counts[2];
    printLine("unchanged", c.name, golden + (readFileBytes(golden) == bytes ? "" : " (within the tolerance: kept; " + numbers(cr) + ")"));
    return true;
  }
  writeFileAtomically(golden, bytes);
  ++counts[1];
  printLine("changed", c.name, golden + " (" + numbers(cr) + ")");
  return true;
}

int runUpdate(const SnapshotArgs& a, const SnapshotManifest& m, const std::vector<SnapshotCase>& cases) {
  std::vector<Rendered> rendered = renderAll(cases, a.jobs);
  if (stopRequested()) return 128 + stopSignal();
  int counts[3] = {0, 0, 0};
  bool ok = true;
  for (size_t i = 0; i < cases.size(); ++i) ok = updateCase(m, cases[i], rendered[i], counts) && ok;
  std::printf("snapshot update: %d new, %d changed, %d unchanged%s\n", counts[0], counts[1], counts[2],
              counts[0] + counts[1] ? ("; look at them, then commit " + m.dir + " (git status " + m.dir + ")").c_str() : "");
  std::fflush(stdout);
  return exitCodeOf(rendered, !ok);
}

}  // namespace

int runSnapshot(const SnapshotArgs& args) {
  const SnapshotManifest m = loadManifest(args.manifest);
  const std::vector<SnapshotCase> cases = selectCases(m, args.only);
  return args.update ? runUpdate(args, m, cases) : runCheck(args, m, cases);
}

}  // namespace ambient::app
