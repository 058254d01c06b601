// JUnit XML of `ambient snapshot check` (snapshot_report.h), the structure CI servers read:
// testsuites > testsuite > testcase > failure | error.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/snapshot_files.h"
#include "app/snapshot_report.h"

namespace ambient::app {
namespace {

std::string seconds3(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

// one <testcase>; its failure or error carries the console line
void testcase(std::ostringstream& x, const std::string& suite, const SnapshotOutcome& o) {
  x << "    <testcase name=\"" << escapeMarkup(o.c.name) << "\" classname=\"" << escapeMarkup(suite)
    << "\" time=\"" << seconds3(o.seconds) << "\"";
  if (o.status == SnapshotStatus::Pass) {
    x << "/>\n";
    return;
  }
  const bool error = o.status == SnapshotStatus::Error;
  const char* tag = error ? "error" : "failure";
  const char* type = error ? "render" : o.status == SnapshotStatus::Missing ? "missing-golden" : "mismatch";
  x << ">\n      <" << tag << " message=\"" << escapeMarkup(o.message) << "\" type=\"" << type << "\">"
    << escapeMarkup("scene " + o.c.scene_as_written + "\ngolden " + o.golden +
                    (o.actual.empty() ? "" : "\nactual " + o.actual) + (o.diff.empty() ? "" : "\ndiff " + o.diff))
    << "</" << tag << ">\n    </testcase>\n";
}

}  // namespace

void writeJunit(const std::string& path, const SnapshotManifest& m,
                const std::vector<SnapshotOutcome>& outcomes, double seconds) {
  auto count = [&](auto pred) { return std::count_if(outcomes.begin(), outcomes.end(), pred); };
  const long errors = count([](const SnapshotOutcome& o) { return o.status == SnapshotStatus::Error; });
  const long failures = count([](const SnapshotOutcome& o) {
    return o.status == SnapshotStatus::Fail || o.status == SnapshotStatus::Missing;
  });
  const std::string suite = "snapshot." + std::filesystem::path(m.path).stem().string();
  std::ostringstream x;
  const std::string counts = "tests=\"" + std::to_string(outcomes.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\"";
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"ambient snapshot\" " << counts << " time=\"" << seconds3(seconds) << "\">\n"
    << "  <testsuite name=\"" << escapeMarkup(suite) << "\" " << counts << " skipped=\"0\" time=\""
    << seconds3(seconds) << "\">\n";
  for (const SnapshotOutcome& o : outcomes) testcase(x, suite, o);
  x << "  </testsuite>\n</testsuites>\n";
  writeFileAtomically(path, x.str());
}

}  // namespace ambient::app
