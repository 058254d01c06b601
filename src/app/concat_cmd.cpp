// `ambient concat PARTS… -o video.mp4`: MP4 parts joined by stream copy (output/mp4_concat.h).
#include <filesystem>

#include "app/cluster_cli.h"
#include "app/errors.h"
#include "app/progress.h"
#include "output/mp4_concat.h"
#include "study/output_path.h"

namespace ambient::app {

CLI::App* addConcat(CLI::App& app, ConcatArgs& a) {
  auto* c = app.add_subcommand("concat", "Join MP4 parts (ambient render --frames A:B) into one video, without re-encoding");
  c->add_option("parts", a.parts, "The parts, in order (.mp4)")->required();
  c->add_option("-o,--output", a.output, "The joined video (.mp4)")->required();
  c->add_flag("-q,--quiet", a.quiet, "No notes");
  return c;
}

int runConcat(const ConcatArgs& a) {
  const auto ends_mp4 = [](const std::string& p) { return p.size() > 4 && p.compare(p.size() - 4, 4, ".mp4") == 0; };
  if (!ends_mp4(a.output)) throw UsageError("concat writes an .mp4 (got -o '" + a.output + "')");
  for (const std::string& p : a.parts) {
    if (!std::filesystem::is_regular_file(p)) throw UsageError("concat: no part '" + p + "'");
    if (std::filesystem::weakly_canonical(p) == std::filesystem::weakly_canonical(a.output))
      throw UsageError("concat: -o " + a.output + " is also a part; write the joined video elsewhere");
  }
  study::makeParentDirectories(a.output);
  try {
    const output::ConcatResult r = output::concatMp4(a.parts, a.output);
    note(a.quiet, a.output + ": " + std::to_string(r.frames) + " frames from " + std::to_string(a.parts.size()) + " parts");
  } catch (const output::ConcatInputError& e) {
    throw UsageError(std::string("concat: ") + e.what());  // the parts are the user's input
  }
  return kOk;
}

}  // namespace ambient::app
