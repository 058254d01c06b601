// The session core's sweep: which overrides the response curve depends on, the swept value,
// and loading one value's run.
#include "viewer/parameters.h"
#include "viewer/session_core.h"

namespace ambient::viewer {
void SessionCore::updateSweep() {
  // the curve depends on every override of the simulation and of [sweep], but not on the swept
  // parameter itself (each point sets it) nor on the view
  if (!spec_.sweep.present) {
    sweep_.reset();
    return;
  }
  std::vector<std::string> sets;
  for (const std::string& o : edits_.overrides()) {
    const std::string key = o.substr(0, o.find('='));
    if (key != spec_.sweep.parameter && (Edits::affectsSimulation(key) || key.rfind("sweep.", 0) == 0))
      sets.push_back(o);
  }
  if (!sweep_) sweep_ = std::make_unique<SweepCurve>();
  sweep_->start(doc_, sets, spec_.sweep);
}

void SessionCore::restartSweep() {
  if (!sweep_) return;
  sweep_->cancel();
  updateSweep();
}

std::optional<double> SessionCore::sweptValue() const {
  for (const Parameter& p : sceneParameters(spec_))
    if (p.key == spec_.sweep.parameter) return p.value;
  return std::nullopt;
}

std::optional<std::string> SessionCore::loadSweepValue(size_t i) {
  if (!spec_.sweep.present || i >= spec_.sweep.values.size()) return std::string("no such sweep value");
  return edit(spec_.sweep.parameter, formatNumber(spec_.sweep.values[i]));
}

}  // namespace ambient::viewer
