// The scene key table (see scene_keys.h). Units: beanie scenes kg, m, s, rad; vortex scenes
// the same with fluid density ρ = 1 kg/m³ in two dimensions (masses per metre of cylinder).
#include "scene/scene_keys.h"

namespace ambient::scene {

const std::vector<SectionInfo>& sceneSections() {
  static const std::vector<SectionInfo> sections = {
      {"scene", "[scene]", "all", "Which system the file describes, and its title."},
      {"simulate", "[simulate]", "all",
       "The simulated span and the adaptive Dormand–Prince 5(4) integrator's tolerances."},
      {"render", "[render]", "all", "Size, frame rate and encoding of videos and stills."},
      {"view", "[view]", "all", "What is drawn and how the camera moves."},
      {"platform", "[platform]", "beanie", "The platform the beanies ride on, and how it moves."},
      {"beanie", "[[beanie]]", "beanie",
       "One beanie each (at least one): parameters and the start relative to the platform."},
      {"body", "[body]", "vortex", "The circular cylinder."},
      {"vortex", "[[vortex]]", "vortex", "Initial point vortices (world frame), at most 2000."},
      {"ejection", "[ejection]", "vortex",
       "The cylinder's control: vortex pairs ejected at set times, their strength and angle."},
      {"schedule", "[[ejection.schedule]]", "vortex",
       "One ejection each, for controller = \"schedule\" (also written schedule = [{t, gamma, "
       "alpha}, …]); times must increase."},
      {"neighbour", "[neighbour]", "vortex",
       "A virtual neighbour (not simulated) that sheds one pair towards the cylinder."},
      {"sweep", "[sweep]", "beanie",
       "One parameter stepped over values, one metric per value (`ambient sweep`, `render "
       "--sweep`, sweep panels). Give exactly one of linspace, logspace, values."},
      {"event", "[[event]]", "beanie, vortex",
       "Timed perturbations, honoured by `simulate`, `render`, figures and sweeps (what `ambient view` "
       "records): kind = \"force\" (beanie scenes) pushes the platform or a beanie with a constant "
       "force over [t, t + duration); kind = \"vortex\" puts a point vortex into the fluid at t; kind = "
       "\"ejection\" ejects a pair at t (vortex scenes). A key of another kind is refused. Model: "
       "docs/model/beanie.md, docs/model/vortex.md."},
      {"figure", "[figure]", "all", "A still of plot panels (`ambient render … -o fig.png`)."},
      {"panel", "[[figure.panel]]", "all", "One plot or picture of a [figure] each."},
  };
  return sections;
}

const std::vector<KeyInfo>& sceneKeys() {
  using T = KeyType;
  static const std::vector<KeyInfo> keys = {
      // [scene]
      {"scene", "title", T::Text, "", "", "", "shown in the overlay and figure titles"},
      {"scene", "description", T::Text, "", "", "", "free text, not used"},
      // (the built-in systems; a registered one adds its name, scene/system_sections.h)
      {"scene", "system", T::Choice, "beanie", "", "beanie, vortex", "the system simulated", kFreeLimits},
      // [simulate]
      {"simulate", "t_end", T::Number, "60", "s", "> 0, ≤ 1e6", "simulated span [0, t_end]"},
      {"simulate", "rtol", T::Number, "1e-8", "", "> 0, < 1", "relative tolerance per component"},
      {"simulate", "atol", T::Number, "1e-10", "", "> 0, ≤ 1", "absolute tolerance per component"},
      {"simulate", "max_steps", T::Integer, "5000000", "", "100 … 2000000000",
       "a run needing more steps stops with a message"},
      // [render]
      {"render", "width", T::Integer, "1280", "px", "16 … 8192", "videos round odd sizes up"},
      {"render", "height", T::Integer, "720", "px", "16 … 8192", ""},
      {"render", "fps", T::Number, "30", "1/s", "> 0, ≤ 240", "frames per second of video"},
      {"render", "duration", T::Number, "0", "s", "0 … 1e6, at most 100000 frames (duration or t_end, times fps)",
       "seconds of video onto which [0, t_end] is mapped; 0 = t_end (real time)"},
      {"render", "at", T::Number, "t_end", "s", "0 … 1e6", "simulated time of a still",
       kFreeDefault},
      {"render", "crf", T::Integer, "20", "", "0 … 51", "libx264 quality (lower is better)"},
      {"render", "preset", T::Choice, "veryfast", "",
       "ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, veryslow",
       "libx264 preset (medium for final renders)"},
      {"render", "msaa", T::Integer, "0", "samples", "0 … 16", "0 = analytic anti-aliasing"},
      {"render", "png", T::Choice, "fast", "", "fast, small", "PNG compression of sequences"},
      {"render", "scale", T::Number, "1", "", "> 0, ≤ 20", "line width and text scale (1 = 1080p)"},
      {"render", "sweep_seconds", T::Number, "2", "s", "> 0, ≤ 1e6, at most 100000 frames in all (sweep_seconds · fps · values)",
       "video per sweep value of `render --sweep`"},
      // [view]
      {"view", "frame", T::Choice, "world", "", "world, platform, body",
       "frame of the picture and its trails (platform: beanie scenes only, the frame moving with "
       "the platform; body: vortex scenes only, the frame moving with the cylinder; "
       "any other pairing is refused)"},
      {"view", "camera", T::Choice, "group", "", "group, fit, follow, fixed",
       "group: keeps the followed subject in view at every time, zooming smoothly; fit: the "
       "whole run, still; follow: centred on the subject at a constant zoom (span, or the "
       "largest the subject needs); fixed: center and span"},
      {"view", "follow", T::Text, "all", "", "all, beanies, centroid, beanie N, platform; cylinder",
       "whom group and follow keep in view: all = every beanie, and a free or tethered "
       "platform's origin while it is near them (beanie scenes); the cylinder and the vortices "
       "within 5 R of it (vortex scenes)", kFreeLimits},
      {"view", "smoothing", T::Number, "0.5", "s", "0 … 1e6",
       "time over which group and follow smooth the camera, seconds of video"},
      {"view", "center", T::Numbers, "[0, 0]", "m", "2 numbers, -1e6 … 1e6", "centre of a fixed camera"},
      {"view", "span", T::Number, "0", "m", "0 … 1e6",
       "height of the view; 0 = automatic; group: the least height"},
      {"view", "layers", T::Texts, "the system's", "",
       "beanie: platform, trail, ghosts, beanie, overlay; vortex: flow, streamlines, trails, "
       "vortices, body, path, colorbar, overlay",
       "what is drawn; empty or absent: every layer, with ghosts, streamlines and colorbar "
       "only when ghosts, streamlines or arrow_speed_color turn them on"},
      {"view", "trail", T::Number, "0", "s", "0 … 1e6", "trail behind each agent; 0 = whole run"},
      {"view", "ghosts", T::Integer, "0", "", "0 … 1000", "faint past poses"},
      {"view", "ghost_interval", T::Number, "1", "s", "> 0, ≤ 1e6", "time between ghosts"},
      {"view", "overlay", T::Boolean, "true", "", "", "title, time and diagnostics box"},
      {"view", "background", T::Color, "#ffffff", "", "", "a name (CSS/X11 \"red\", \"steelblue\"; matplotlib \"tab:blue\" … \"tab:cyan\"), \"#rrggbb\", \"#rrggbbaa\" or [r, g, b(, a)] in 0 … 1"},
      {"view", "platform", T::Color, "#edebe0", "", "", "colour of the platform (beanie scenes)"},
      {"view", "arrows_x", T::Integer, "40", "", "0 … 400", "flow arrows across (vortex scenes)"},
      {"view", "arrows_y", T::Integer, "0", "", "0 … 400", "flow arrows down; 0 = from the aspect"},
      {"view", "arrow_speed_color", T::Boolean, "false", "", "", "colour arrows by speed"},
      {"view", "streamlines", T::Boolean, "false", "", "", "draw streamlines (vortex scenes)"},
      // [platform]
      {"platform", "M", T::Number, "1", "kg", "> 0, ≤ 1e6", "platform mass"},
      {"platform", "drive", T::Choice, "free", "", "free, servo, holonomic, accel, tethered",
       "how the platform moves (docs/model/beanie.md)"},
      {"platform", "amplitude", T::Number, "1", "m", "0 … 1e6", "drive amplitude A"},
      {"platform", "omega", T::Number, "1", "rad/s", "> 0, ≤ 1e6", "drive frequency ω"},
      {"platform", "target", T::Integer, "1", "", "1 … number of beanies",
       "the beanie whose heading steers the drive", kFreeLimits},
      {"platform", "K", T::Number, "1", "N/m", "0 … 1e6", "tether spring (tethered)"},
      {"platform", "c", T::Number, "0", "N·s/m", "0 … 1e6", "tether damper (tethered)"},
      {"platform", "x", T::Number, "0", "m", "-1e6 … 1e6", "initial position, world (free, tethered)"},
      {"platform", "y", T::Number, "0", "m", "-1e6 … 1e6", ""},
      {"platform", "xd", T::Number, "0", "m/s", "-1e6 … 1e6", "initial velocity, world (free, tethered)"},
      {"platform", "yd", T::Number, "0", "m/s", "-1e6 … 1e6", ""},
      {"platform", "size", T::Numbers, "unbounded", "m", "2 numbers, > 0, ≤ 1e6",
       "drawn plate: width and height, centred on the platform's origin (the dynamics do not "
       "use it); unbounded: the plate fills the view", kFreeDefault},
      // [[beanie]]
      {"beanie", "m", T::Number, "1", "kg", "> 0, ≤ 1e6", "mass of body and rotor"},
      {"beanie", "B", T::Number, "1", "kg·m²", "> 0, ≤ 1e6", "rotor moment of inertia"},
      {"beanie", "C", T::Number, "1", "kg·m²", "> 0, ≤ 1e6", "body moment of inertia about the CoM"},
      {"beanie", "a", T::Number, "1", "m", "0 … 1e6", "wheel distance behind the CoM"},
      {"beanie", "k", T::Number, "1", "N·m/rad", "0 … 1e6", "torsional spring rotor–body"},
      {"beanie", "x", T::Number, "0", "m", "-1e6 … 1e6", "initial CoM, relative to the platform"},
      {"beanie", "y", T::Number, "0", "m", "-1e6 … 1e6", ""},
      {"beanie", "theta", T::Number, "0", "rad", "-1e6 … 1e6", "initial heading"},
      {"beanie", "phi", T::Number, "0", "rad", "-1e6 … 1e6", "initial rotor angle relative to the body"},
      {"beanie", "xd", T::Number, "0", "m/s", "-1e6 … 1e6", "initial CoM velocity relative to the platform"},
      {"beanie", "yd", T::Number, "0", "m/s", "-1e6 … 1e6", ""},
      {"beanie", "thetad", T::Number, "0", "rad/s", "-1e6 … 1e6", "initial turning rate"},
      {"beanie", "phid", T::Number, "0", "rad/s", "-1e6 … 1e6", "initial rotor rate relative to the body"},
      {"beanie", "color", T::Color, "palette", "", "", "colour (default: the built-in palette)"},
      {"beanie", "label", T::Text, "", "", "", "legend label"},
      // [body]
      {"body", "R", T::Number, "1", "m", "> 0, ≤ 1000", "radius"},
      {"body", "m", T::Number, "π R²", "kg/m", "> 0, ≤ 1e7", "mass (default: neutrally buoyant)",
       kFreeDefault},
      {"body", "x", T::Number, "0", "m", "-1e6 … 1e6", "initial centre, world"},
      {"body", "y", T::Number, "0", "m", "-1e6 … 1e6", ""},
      {"body", "u", T::Number, "0", "m/s", "-1e6 … 1e6", "initial velocity, world"},
      {"body", "v", T::Number, "0", "m/s", "-1e6 … 1e6", ""},
      {"body", "theta", T::Number, "0", "rad", "-1e6 … 1e6", "initial heading (ejection angles are relative to it)"},
      {"body", "spin", T::Number, "0", "rad/s", "-1e6 … 1e6", "constant rotation rate"},
      // [[vortex]]
      {"vortex", "x", T::Number, "0", "m", "-1e6 … 1e6", "position, world (outside the body)"},
      {"vortex", "y", T::Number, "0", "m", "-1e6 … 1e6", ""},
      {"vortex", "kappa", T::Number, "1", "m²/s", "-1e6 … 1e6", "circulation, > 0 counter-clockwise"},
      // [ejection]
      {"ejection", "controller", T::Choice, "fixed", "", "none, fixed, schedule, pd, vector_pd",
       "how strength and angle are chosen"},
      {"ejection", "interval", T::Number, "1", "s", "> 0, ≤ 1e6", "time between ejections Δt"},
      {"ejection", "first", T::Number, "= interval", "s", "0 … 1e6", "time of the first ejection",
       kFreeDefault},
      {"ejection", "count", T::Integer, "1", "", "0 … 2000", "number of ejections (not schedule)"},
      {"ejection", "delta_alpha", T::Number, "0.1", "rad", "> 0, < π/2", "half-angle δα of a pair"},
      {"ejection", "d", T::Number, "0.1", "m", "> 0, ≤ 1e6", "stand-off of new vortices from the wall"},
      {"ejection", "gamma", T::Number, "1", "m²/s", "-1e6 … 1e6", "fixed: strength Γ (< 0 ejects |Γ| at α + π)"},
      {"ejection", "alpha", T::Number, "0", "rad", "-1e6 … 1e6", "fixed: ejection angle, body frame"},
      {"ejection", "kp", T::Number, "0.25", "m/s", "0 … 1e6", "pd, vector_pd: proportional gain"},
      {"ejection", "kd", T::Number, "1.15", "m", "0 … 1e6", "pd, vector_pd: derivative gain"},
      {"ejection", "target", T::Numbers, "[1, 1]", "m", "2 numbers, -1e6 … 1e6", "pd, vector_pd: set-point, world"},
      {"ejection", "schedule", T::Tables, "", "", "at most 2000 entries", "schedule: the ejections (below)"},
      // [[ejection.schedule]]
      {"schedule", "t", T::Number, "0", "s", "0 … 1e6, increasing", "time"},
      {"schedule", "gamma", T::Number, "0", "m²/s", "-1e6 … 1e6", "strength Γ (< 0 ejects |Γ| at α + π)"},
      {"schedule", "alpha", T::Number, "0", "rad", "-1e6 … 1e6", "ejection angle, body frame"},
      // [neighbour]
      {"neighbour", "x", T::Number, "-5", "m", "-1e6 … 1e6", "neighbour centre, world (≥ 2R + d away)"},
      {"neighbour", "y", T::Number, "0", "m", "-1e6 … 1e6", ""},
      {"neighbour", "impact_angle", T::Number, "0", "rad", "-1e6 … 1e6", "turns the pair off the line to the cylinder"},
      {"neighbour", "kappa", T::Number, "1", "m²/s", "-1e6 … 1e6", "pair strength κ"},
      {"neighbour", "delta_alpha", T::Number, "0.1", "rad", "> 0, ≤ 1e6", "half-angle of the pair"},
      {"neighbour", "d", T::Number, "0.1", "m", "> 0, ≤ 1e6", "stand-off from the neighbour's wall"},
      {"neighbour", "start", T::Choice, "free_space", "", "free_space, rest",
       "free_space: the cylinder starts as if the pair came from far away; rest: at rest"},
      // [[event]]
      {"event", "kind", T::Choice, "(required)", "", "force, vortex, ejection",
       "force: beanie scenes; vortex, ejection: vortex scenes", kFreeDefault},
      {"event", "t", T::Number, "(required)", "s", "≥ 0, ≤ t_end", "when it happens (a force: when it starts)",
       kFreeDefault},
      {"event", "duration", T::Number, "(required)", "s", "> 0, t + duration ≤ t_end",
       "force: how long it acts", kFreeDefault},
      {"event", "target", T::Choice, "platform", "", "platform, beanie",
       "force: on the platform (drive = free or tethered) or on a beanie's centre of mass"},
      {"event", "beanie", T::Integer, "1", "", "1 … number of beanies", "force: which beanie (target = beanie)",
       kFreeLimits},
      {"event", "fx", T::Number, "0", "N", "-1e6 … 1e6", "force: x component, world frame"},
      {"event", "fy", T::Number, "0", "N", "-1e6 … 1e6", "force: y component, world frame"},
      {"event", "x", T::Number, "0", "m", "-1e6 … 1e6", "vortex: position, world (outside the body at t)"},
      {"event", "y", T::Number, "0", "m", "-1e6 … 1e6", ""},
      {"event", "gamma", T::Number, "vortex: 1; ejection: [ejection] gamma", "m²/s", "-1e6 … 1e6",
       "vortex: circulation Γ (> 0 counter-clockwise); ejection: strength Γ (< 0 ejects |Γ| at α + π)",
       kFreeDefault},
      {"event", "alpha", T::Number, "[ejection] alpha", "rad", "-1e6 … 1e6", "ejection: angle, body frame", kFreeDefault},
      // [sweep]
      {"sweep", "parameter", T::Text, "(required)", "", "",
       "any scene key: \"platform.omega\", \"beanie.2.phi\"", kFreeDefault},
      {"sweep", "linspace", T::Numbers, "", "", "3 numbers: a, b, n (n ≤ 10000)", "n values from a to b"},
      {"sweep", "logspace", T::Numbers, "", "", "3 numbers: a, b, n (n ≤ 10000)",
       "n values from 10^a to 10^b (numpy's logspace)"},
      {"sweep", "values", T::Numbers, "", "", "1 … 10000 numbers", "the values themselves"},
      {"sweep", "metric", T::Choice, "mean_forward_speed", "",
       "mean_forward_speed, asymptotic_headings", "what each run reports"},
      {"sweep", "T", T::Number, "400", "s", "> 0, ≤ 1e6", "mean_forward_speed: end of the mean"},
      {"sweep", "periods", T::Integer, "3", "", "1 … 100000",
       "mean_forward_speed: drive periods averaged before T"},
      {"sweep", "frame", T::Choice, "platform", "", "platform, world",
       "mean_forward_speed: velocity relative to"},
      {"sweep", "beanie", T::Integer, "1", "", "1 … number of beanies",
       "mean_forward_speed: whose speed", kFreeLimits},
      {"sweep", "tol", T::Number, "1e-6", "", "> 0, ≤ 1e6", "asymptotic_headings: convergence tolerance"},
      {"sweep", "t_max", T::Number, "5000", "s", "> 0, ≤ 1e6", "asymptotic_headings: give up after"},
      // [figure]
      {"figure", "width_in", T::Number, "6.4", "in", "> 0, ≤ 100", "width"},
      {"figure", "height_in", T::Number, "4.8", "in", "> 0, ≤ 100", "height"},
      {"figure", "dpi", T::Number, "150", "px/in", "> 0, ≤ 8192, size ≤ 8192 px", "resolution"},
      {"figure", "title", T::Text, "", "", "", "title above the panels"},
      {"figure", "columns", T::Integer, "0", "", "0 … 16", "panels per row; 0 = one row"},
      {"figure", "panel", T::Tables, "", "", "at least one", "the panels (below)"},
      // [[figure.panel]]
      {"panel", "kind", T::Choice, "timeseries (snapshot in vortex scenes)", "",
       "timeseries, sweep, paths, snapshot", "what the panel shows", kFreeDefault},
      {"panel", "title", T::Text, "", "", "", "labels take _x, _{..}, ^{..} and Greek names"},
      {"panel", "xlabel", T::Text, "", "", "", ""},
      {"panel", "ylabel", T::Text, "", "", "", ""},
      {"panel", "xlog", T::Boolean, "false", "", "", "logarithmic x axis"},
      {"panel", "ylog", T::Boolean, "false", "", "", "logarithmic y axis"},
      {"panel", "xlim", T::Numbers, "automatic", "", "2 numbers, -1e30 … 1e30", "x range"},
      {"panel", "ylim", T::Numbers, "automatic", "", "2 numbers, -1e30 … 1e30", "y range"},
      {"panel", "series", T::Texts, "", "", "", "timeseries: `simulate` columns (\"J_RW1\")"},
      {"panel", "labels", T::Texts, "", "", "", "legend entries"},
      {"panel", "set", T::Texts, "", "", "", "overrides for this panel's runs (\"beanie.1.C=0.5\")"},
      {"panel", "family", T::Text, "", "", "", "one run per value of this key"},
      {"panel", "values", T::Numbers, "", "", "at most 1000 numbers", "the family's values"},
      {"panel", "marks", T::Texts, "", "", "omega_nat, omega_mod",
       "sweep: vertical lines at ω_nat, ω_mod (both: the band shaded)"},
      {"panel", "t", T::Numbers, "[0, t_end]", "s", "2 numbers, 0 … 1e6", "time window of the runs"},
      {"panel", "at", T::Number, "-1", "s", "-1e6 … 1e6", "snapshot: time; < 0 = t_end"},
      {"panel", "y", T::Choice, "theta_inf (asymptotic_headings), else xi_mean", "",
       "xi_mean, theta_inf, dtheta", "sweep: the metric column plotted", kFreeDefault},
      {"panel", "x", T::Choice, "the parameter", "", "M/m", "sweep: M/m plots platform.M / m",
       kFreeDefault},
  };
  return keys;
}

}  // namespace ambient::scene
