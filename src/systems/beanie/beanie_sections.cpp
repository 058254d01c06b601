// [platform] and [[beanie]]: the beanie-on-a-platform system (thesis Ch. 3, 4).
#include "scene/limits.h"
#include "scene/sections.h"
#include "scene/system_sections.h"
#include "systems/beanie/beanie_parts.h"

namespace ambient::scene {
namespace {

sim::PlatformDrive driveFrom(const std::string& name) {
  if (name == "servo") return sim::PlatformDrive::Servo;
  if (name == "holonomic") return sim::PlatformDrive::Holonomic;
  if (name == "accel") return sim::PlatformDrive::Accel;
  if (name == "tethered") return sim::PlatformDrive::Tethered;
  return sim::PlatformDrive::Free;
}

void readBeanie(Section& s, sim::BeanieParams& p, sim::BeanieStart& q) {
  // masses and inertias must be positive, the spring non-negative
  p.m = s.number("m", p.m, Range::Positive, kMaxMagnitude);
  p.B = s.number("B", p.B, Range::Positive, kMaxMagnitude);
  p.C = s.number("C", p.C, Range::Positive, kMaxMagnitude);
  p.a = s.number("a", p.a, Range::NonNegative, kMaxMagnitude);
  p.k = s.number("k", p.k, Range::NonNegative, kMaxMagnitude);
  // initial state relative to the platform
  q.x = s.number("x", q.x, Range::Any, kMaxMagnitude);
  q.y = s.number("y", q.y, Range::Any, kMaxMagnitude);
  q.theta = s.number("theta", q.theta, Range::Any, kMaxMagnitude);
  q.phi = s.number("phi", q.phi, Range::Any, kMaxMagnitude);
  q.xd = s.number("xd", q.xd, Range::Any, kMaxMagnitude);
  q.yd = s.number("yd", q.yd, Range::Any, kMaxMagnitude);
  q.thetad = s.number("thetad", q.thetad, Range::Any, kMaxMagnitude);
  q.phid = s.number("phid", q.phid, Range::Any, kMaxMagnitude);
}

}  // namespace

void readBeanieSystem(Section& top, SceneSpec& spec) {
  sim::BeanieSystemSpec& bs = spec.beanie();

  // [[beanie]]: at least one
  std::vector<Section> beanies = top.tables("beanie");
  if (beanies.empty())
    throw SceneError(top.where("beanie") + ": a beanie scene needs at least one [[beanie]] section");
  for (Section& b : beanies) {
    sim::BeanieParams p;
    sim::BeanieStart q;
    readBeanie(b, p, q);
    bs.beanies.push_back(p);
    bs.starts.push_back(q);
    spec.view.palette.push_back(b.color("color", Rgba{-1, -1, -1, -1}));
    spec.view.labels.push_back(b.text("label", ""));
    b.finish();
  }

  // [platform]
  Section s = top.table("platform");
  sim::PlatformParams& p = bs.platform;
  p.M = s.number("M", p.M, Range::Positive, kMaxMagnitude);
  p.drive = driveFrom(
      s.choice("drive", "free", {"free", "servo", "holonomic", "accel", "tethered"}));
  p.amplitude = s.number("amplitude", p.amplitude, Range::NonNegative, kMaxMagnitude);
  p.omega = s.number("omega", p.omega, Range::Positive, kMaxMagnitude);
  const int n = static_cast<int>(bs.beanies.size());
  p.target = s.integer("target", 1, 1, n) - 1;
  p.K = s.number("K", p.K, Range::NonNegative, kMaxMagnitude);
  p.c = s.number("c", p.c, Range::NonNegative, kMaxMagnitude);
  p.x = s.number("x", p.x, Range::Any, kMaxMagnitude);
  p.y = s.number("y", p.y, Range::Any, kMaxMagnitude);
  p.xd = s.number("xd", p.xd, Range::Any, kMaxMagnitude);
  p.yd = s.number("yd", p.yd, Range::Any, kMaxMagnitude);
  // the drawn plate (the dynamics treat the platform as a rigid body of mass M, of any shape)
  if (s.has("size")) {
    const std::vector<double> size = s.numbers("size", 2, 2, Range::Positive, kMaxMagnitude);
    spec.view.plate_w = size[0];
    spec.view.plate_h = size[1];
  }
  s.finish();
}

}  // namespace ambient::scene

namespace ambient::scene {

// [view] follow of beanie scenes: "beanies", "centroid", "platform" or "beanie N"
std::optional<FollowSpec> readBeanieFollow(Section& s, const std::string& name, const SceneSpec& spec) {
  FollowSpec f;
  if (name == "beanies" || name == "centroid" || name == "platform") {
    f.target = name;
    return f;
  }
  if (name.rfind("beanie ", 0) != 0) return std::nullopt;
  const std::string number = name.substr(7);
  const int n = static_cast<int>(spec.beanie().beanies.size());
  const bool digits = !number.empty() && number.size() < 6 &&
                      number.find_first_not_of("0123456789") == std::string::npos;
  const int i = digits ? std::stoi(number) : 0;
  if (i < 1 || i > n)
    s.fail("follow", "follow = \"" + name + "\" in [view] names no beanie (the scene has " +
                         std::to_string(n) + ": \"beanie 1\" … \"beanie " + std::to_string(n) + "\")");
  f.target = "beanie";
  f.index = i - 1;
  return f;
}

}  // namespace ambient::scene

namespace ambient::scene {

// [[event]] kind = "force": a constant force on the platform or a beanie over [t, t + duration)
std::vector<EventKind> beanieEvents() {
  EventKind force;
  force.name = "force";
  force.keys = {"t", "duration", "target", "beanie", "fx", "fy"};
  force.read = [](Section& e, double t, SceneSpec& spec) {
    sim::BeanieSystemSpec& bs = spec.beanie();
    sim::ForceEvent f;
    f.t = t;
    f.duration = requiredEventNumber(e, "duration", Range::Positive, "force");
    if (f.t + f.duration > spec.simulate.t_end)
      e.fail("duration", e.label() + ": the force lasts until " + eventSeconds(f.t + f.duration) +
                             ", after the end of the run ([simulate] t_end = " + eventSeconds(spec.simulate.t_end) + ")");
    const std::string target = e.choice("target", "platform", {"platform", "beanie"});
    const int n = static_cast<int>(bs.beanies.size());
    if (target == "beanie") {
      f.beanie = e.integer("beanie", 1, 1, n) - 1;
    } else {
      if (e.has("beanie")) e.fail("beanie", e.label() + ": 'beanie' is for target = \"beanie\"");
      const sim::PlatformDrive d = bs.platform.drive;
      if (d != sim::PlatformDrive::Free && d != sim::PlatformDrive::Tethered)
        e.fail("target", e.label() + ": a force on the platform needs [platform] drive = \"free\" or \"tethered\" "
                                     "(a driven platform's motion is prescribed)");
    }
    f.fx = e.number("fx", 0, Range::Any, kMaxMagnitude);
    f.fy = e.number("fy", 0, Range::Any, kMaxMagnitude);
    bs.forces.push_back(f);
  };
  return {force};
}

}  // namespace ambient::scene
