#pragma once
// The reports of `ambient snapshot check`: one self-contained HTML page (images embedded as
// data: URIs, so it opens from the file system or a CI artifact) and JUnit XML.
#include <string>
#include <vector>

#include "app/snapshot_outcome.h"

namespace ambient::app {

// Writes DIR/index.html: a summary, then per case (failures first) the expected, actual and diff
// images side by side, the numbers, the scene and overrides, and a toggle and a slider that flip
// one picture between expected and actual. Returns the page's path. Throws OutputError.
std::string writeHtmlReport(const std::string& dir, const SnapshotManifest& m,
                            const std::vector<SnapshotOutcome>& outcomes, const std::string& summary);

// Writes JUnit XML to `path`: <testsuites> holding one <testsuite> named after the manifest with
// one <testcase> per case; a Fail or Missing case holds a <failure> (message: the numbers), an
// Error case an <error>. `seconds`: wall time of the whole check. Throws OutputError.
void writeJunit(const std::string& path, const SnapshotManifest& m,
                const std::vector<SnapshotOutcome>& outcomes, double seconds);

// `text` with & < > " ' as character references (HTML and XML alike).
std::string escapeMarkup(const std::string& text);

}  // namespace ambient::app
