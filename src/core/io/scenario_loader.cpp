#include "vbi_monitor/core/io/scenario_loader.h"

#include "vbi_monitor/core/io/train_library.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace vbi {

namespace {

const Range kPositive = Range::positive();
const Range kNonNegative = Range::nonNegative();

double stiffnessOrRigid(const YamlMap& m, const std::string& key) {
  double v = 0.0;
  Range r = kPositive;
  r.allow_infinite = true;  // '.inf' is accepted as rigid, too
  const std::string w = m.numberOrWord(key, {"rigid", "infinite"}, r, v, "N/m");
  return w.empty() ? v : VehicleModel::kRigid;
}

LineSpec parseLine(const YamlMap& m) {
  m.requireOnly({"name", "x_start", "length", "elements", "element_length", "E", "I",
                 "mass_per_length", "density", "area"});
  LineSpec l;
  l.name = m.string("name");
  l.x_start = m.number("x_start", 0.0, Range::any(), "m");
  l.length = m.number("length", kPositive, "m");
  if (m.has("elements") == m.has("element_length")) {
    m.fail("elements", "give exactly one of 'elements' or 'element_length'");
  }
  if (m.has("elements")) {
    l.elements = m.integer("elements", 1, 1000000);
  } else {
    const double le = m.number("element_length", kPositive, "m");
    l.elements = std::max(1, static_cast<int>(std::lround(l.length / le)));
    if (std::abs(l.elements * le - l.length) > 1e-6 * l.length) {
      m.fail("element_length", "length " + std::to_string(l.length) +
                                   " m is not a whole number of elements of this length");
    }
  }
  l.section.youngs_modulus = m.number("E", kPositive, "Pa");
  l.section.second_moment = m.number("I", kPositive, "m^4");
  if (m.has("mass_per_length")) {
    if (m.has("density") || m.has("area")) {
      m.fail("mass_per_length", "give either 'mass_per_length' or 'density' and 'area'");
    }
    l.section.mass_per_length = m.number("mass_per_length", kPositive, "kg/m");
  } else {
    if (!m.has("density") || !m.has("area")) {
      m.fail("", "needs 'mass_per_length' (kg/m) or both 'density' (kg/m^3) and 'area' (m^2)");
    }
    l.section.mass_per_length =
        m.number("density", kPositive, "kg/m^3") * m.number("area", kPositive, "m^2");
  }
  return l;
}

const LineSpec* findLine(const std::vector<LineSpec>& lines, const std::string& name) {
  for (const auto& l : lines)
    if (l.name == name) return &l;
  return nullptr;
}

const LineSpec& lineRef(const YamlMap& m, const std::string& key,
                        const std::vector<LineSpec>& lines) {
  const std::string name = m.string(key);
  const LineSpec* l = findLine(lines, name);
  if (!l) {
    std::string list;
    for (const auto& x : lines) list += (list.empty() ? "" : ", ") + x.name;
    m.fail(key, "no line named '" + name + "' (lines: " + list + ")");
  }
  return *l;
}

double pointOnLine(const YamlMap& m, const std::string& key, const LineSpec& l) {
  const double x = m.number(key, Range::any(), "m");
  const double tol = 1e-9 * std::max(1.0, l.length);
  if (x < l.x_start - tol || x > l.x_start + l.length + tol) {
    std::ostringstream os;
    os << "x = " << x << " m is off line '" << l.name << "': accepted [" << l.x_start << ", "
       << l.x_start + l.length << "] m";
    m.fail(key, os.str());
  }
  return x;
}

}  // namespace

VehicleSpec parseVehicleSpec(const YamlMap& m) {
  VehicleSpec v;
  const std::string type = m.choice("type", {"moving_force", "moving_mass", "sprung_mass",
                                             "rigid_bar", "suspended_car", "railway_car"});
  const std::vector<std::string> common{"type", "name", "gap", "repeat"};
  auto only = [&](std::vector<std::string> keys) {
    keys.insert(keys.end(), common.begin(), common.end());
    m.requireOnly(keys);
  };
  v.name = m.string("name", type);
  v.gap = m.number("gap", 0.0, kNonNegative, "m");
  if (type == "moving_force") {
    only({"load"});
    v.type = VehicleType::kMovingForce;
    v.load = m.number("load", kPositive, "N");
  } else if (type == "moving_mass") {
    only({"mass"});
    v.type = VehicleType::kMovingMass;
    v.mass = m.number("mass", kPositive, "kg");
  } else if (type == "sprung_mass") {
    only({"body_mass", "wheel_mass", "suspension_stiffness", "suspension_damping"});
    v.type = VehicleType::kSprungMass;
    v.body_mass = m.number("body_mass", kPositive, "kg");
    v.wheel_mass = m.number("wheel_mass", 0.0, kNonNegative, "kg");
    v.suspension_stiffness = stiffnessOrRigid(m, "suspension_stiffness");
    v.suspension_damping = m.number("suspension_damping", 0.0, kNonNegative, "N s/m");
  } else if (type == "rigid_bar" || type == "suspended_car") {
    const bool bar = type == "rigid_bar";
    only({"body_mass", "pitch_inertia", "wheel_mass", bar ? "axle_spacing" : "axle_offsets",
          "suspension_stiffness", "suspension_damping"});
    v.type = bar ? VehicleType::kRigidBar : VehicleType::kSuspendedCar;
    v.body_mass = m.number("body_mass", kPositive, "kg");
    v.body_pitch_inertia = m.number("pitch_inertia", kPositive, "kg m^2");
    v.wheel_mass = m.number("wheel_mass", 0.0, kNonNegative, "kg");
    if (bar) {
      v.axle_spacing = m.number("axle_spacing", kPositive, "m");
    } else {
      v.axle_offsets = m.numbers("axle_offsets", kNonNegative);
      if (v.axle_offsets.empty()) m.fail("axle_offsets", "a vehicle needs at least one wheel");
      if (v.axle_offsets.front() != 0.0) {
        m.fail("axle_offsets", "the first offset is the leading axle and must be 0");
      }
      for (size_t i = 1; i < v.axle_offsets.size(); ++i) {
        if (!(v.axle_offsets[i] > v.axle_offsets[i - 1])) {
          m.fail("axle_offsets", "offsets must increase (m behind the leading axle)");
        }
      }
    }
    v.suspension_stiffness = stiffnessOrRigid(m, "suspension_stiffness");
    v.suspension_damping = m.number("suspension_damping", 0.0, kNonNegative, "N s/m");
  } else {
    only({"car_body_mass", "car_body_pitch_inertia", "bogie_mass", "bogie_pitch_inertia",
          "wheelset_mass", "bogie_spacing", "axle_spacing", "primary_stiffness",
          "primary_damping", "secondary_stiffness", "secondary_damping"});
    v.type = VehicleType::kRailwayCar;
    auto& c = v.car;
    c.car_body_mass = m.number("car_body_mass", kPositive, "kg");
    c.car_body_pitch_inertia = m.number("car_body_pitch_inertia", kPositive, "kg m^2");
    c.bogie_mass = m.number("bogie_mass", kPositive, "kg");
    c.bogie_pitch_inertia = m.number("bogie_pitch_inertia", kPositive, "kg m^2");
    c.wheelset_mass = m.number("wheelset_mass", kNonNegative, "kg");
    c.axle_spacing = m.number("axle_spacing", kPositive, "m");
    c.bogie_spacing = m.number("bogie_spacing", kPositive, "m");
    if (!(c.bogie_spacing > c.axle_spacing)) {
      m.fail("bogie_spacing", "must exceed axle_spacing (bogies would overlap)");
    }
    c.primary_stiffness = stiffnessOrRigid(m, "primary_stiffness");
    c.primary_damping = m.number("primary_damping", 0.0, kNonNegative, "N s/m");
    c.secondary_stiffness = stiffnessOrRigid(m, "secondary_stiffness");
    c.secondary_damping = m.number("secondary_damping", 0.0, kNonNegative, "N s/m");
  }
  // Construct once so inconsistent combinations surface here, with the key path.
  try {
    buildVehicle(v);
  } catch (const std::invalid_argument& e) {
    m.fail("", e.what());
  }
  return v;
}

Scenario parseScenario(const std::string& text, const std::string& source) {
  const YamlMap top(parseYamlText(text, source), source, "");
  top.requireOnly({"name", "description", "gravity", "time", "integrator", "solver",
                   "eigen_analysis", "structure", "track", "train", "sensors"});
  Scenario s;
  s.source = source;
  s.name = top.string("name");
  s.description = top.string("description", "");
  s.gravity = top.number("gravity", 9.81, Range::closed(0.0, 100.0), "m/s^2");

  const YamlMap time = top.map("time");
  time.requireOnly({"dt", "duration", "free_decay"});
  s.dt = time.number("dt", Range{0.0, 1.0, false, true}, "s");
  if (time.has("duration")) {
    double d = 0.0;
    if (time.numberOrWord("duration", {"auto"}, kPositive, d, "s").empty()) s.duration = d;
  }
  s.free_decay = time.number("free_decay", 0.0, kNonNegative, "s");

  if (top.has("integrator")) {
    const YamlMap in = top.map("integrator");
    s.integrator = in.choice("type", {"newmark", "hht_alpha"}, "hht_alpha");
    if (s.integrator == "newmark") {
      in.requireOnly({"type", "beta", "gamma"});
      s.newmark_gamma = in.number("gamma", 0.5, Range::closed(0.5, 1.0));
      s.newmark_beta = in.number("beta", 0.25, Range{0.25 * s.newmark_gamma, 1.0, true, true});
    } else {
      in.requireOnly({"type", "alpha"});
      s.hht_alpha = in.number("alpha", -0.05, Range::closed(-1.0 / 3.0, 0.0));
    }
  }
  const std::string solver =
      top.choice("solver", {"factor_once", "refactor_every_step"}, "factor_once");
  s.solver = solver == "factor_once" ? CouplingSolver::kFactorOnce
                                     : CouplingSolver::kRefactorEveryStep;
  if (top.has("eigen_analysis")) {
    const YamlMap ea = top.map("eigen_analysis");
    ea.requireOnly({"modes"});
    s.num_modes = ea.integer("modes", 10, 1, 500);
  }

  const YamlMap st = top.map("structure");
  st.requireOnly({"lines", "supports", "springs", "point_masses", "rayleigh_damping"});
  for (const auto& lm : st.maps("lines")) {
    s.lines.push_back(parseLine(lm));
    for (size_t i = 0; i + 1 < s.lines.size(); ++i) {
      if (s.lines[i].name == s.lines.back().name) lm.fail("name", "line name used twice");
    }
  }
  if (st.has("supports")) {
    for (const auto& sm : st.maps("supports", true)) {
      sm.requireOnly({"line", "x", "type"});
      SupportSpec sp;
      const LineSpec& l = lineRef(sm, "line", s.lines);
      sp.line = l.name;
      sp.x = pointOnLine(sm, "x", l);
      const double u = (sp.x - l.x_start) / l.length * l.elements;
      if (std::abs(u - std::round(u)) > 1e-6) {
        sm.fail("x", "a support must sit on a node of line '" + l.name + "' (node spacing " +
                         std::to_string(l.length / l.elements) + " m)");
      }
      const std::string type = sm.choice("type", {"pinned", "roller", "clamped"}, "pinned");
      sp.type = type == "clamped" ? SupportType::kClamped
                                  : (type == "roller" ? SupportType::kRoller
                                                      : SupportType::kPinned);
      s.supports.push_back(sp);
    }
  }
  if (st.has("springs")) {
    for (const auto& sm : st.maps("springs", true)) {
      sm.requireOnly({"line", "x", "to_line", "to_offset", "stiffness", "damping", "spacing",
                      "x_end"});
      SpringSpec sp;
      const LineSpec& l = lineRef(sm, "line", s.lines);
      sp.line = l.name;
      sp.x = pointOnLine(sm, "x", l);
      if (sm.has("to_line")) sp.to_line = lineRef(sm, "to_line", s.lines).name;
      sp.to_offset = sm.number("to_offset", 0.0, Range::any(), "m");
      sp.stiffness = sm.number("stiffness", kPositive, "N/m");
      sp.damping = sm.number("damping", 0.0, kNonNegative, "N s/m");
      sp.spacing = sm.number("spacing", 0.0, kNonNegative, "m");
      if (sp.spacing > 0.0) {
        sp.x_end = pointOnLine(sm, "x_end", l);
        if (sp.x_end < sp.x) sm.fail("x_end", "must be >= x");
      } else if (sm.has("x_end")) {
        sm.fail("x_end", "x_end needs spacing > 0");
      }
      if (!sp.to_line.empty()) {
        const LineSpec& lb = *findLine(s.lines, sp.to_line);
        const double last = (sp.spacing > 0.0 ? sp.x_end : sp.x) + sp.to_offset;
        const double first = sp.x + sp.to_offset;
        for (double xb : {first, last}) {
          if (xb < lb.x_start - 1e-9 || xb > lb.x_start + lb.length + 1e-9) {
            sm.fail("to_offset", "the other end (x = " + std::to_string(xb) +
                                     " m) is off line '" + lb.name + "'");
          }
        }
      }
      s.springs.push_back(sp);
    }
  }
  if (st.has("point_masses")) {
    for (const auto& pm : st.maps("point_masses", true)) {
      pm.requireOnly({"line", "x", "mass"});
      PointMassSpec p;
      const LineSpec& l = lineRef(pm, "line", s.lines);
      p.line = l.name;
      p.x = pointOnLine(pm, "x", l);
      p.mass = pm.number("mass", kPositive, "kg");
      s.point_masses.push_back(p);
    }
  }
  if (st.has("rayleigh_damping")) {
    const YamlMap rd = st.map("rayleigh_damping");
    rd.requireOnly({"zeta", "f1", "f2"});
    RayleighSpec r;
    r.zeta = rd.number("zeta", Range::closed(0.0, 1.0));
    r.f1_hz = rd.number("f1", kPositive, "Hz");
    r.f2_hz = rd.number("f2", kPositive, "Hz");
    if (r.f1_hz == r.f2_hz) rd.fail("f2", "must differ from f1");
    s.rayleigh = r;
  }

  const YamlMap tr = top.map("track");
  tr.requireOnly({"rail_line", "bridge_start", "bridge_end", "irregularity"});
  const LineSpec& rail = lineRef(tr, "rail_line", s.lines);
  s.rail_line = rail.name;
  if (tr.has("bridge_start")) s.bridge_start = pointOnLine(tr, "bridge_start", rail);
  if (tr.has("bridge_end")) {
    s.bridge_end = pointOnLine(tr, "bridge_end", rail);
    if (!(*s.bridge_end > s.bridge_start.value_or(rail.x_start))) {
      tr.fail("bridge_end", "must exceed bridge_start");
    }
  }
  if (tr.has("irregularity")) {
    const YamlMap ir = tr.map("irregularity");
    ir.requireOnly({"type", "fra_class", "seed", "scale", "min_wavelength", "max_wavelength",
                    "components", "x_start", "x_end", "dx"});
    s.irregularity.type = ir.choice("type", {"none", "fra", "german_low", "german_high"});
    auto& o = s.irregularity.options;
    o.spectrum = s.irregularity.type == "fra"
                     ? IrregularitySpectrum::kFra
                     : (s.irregularity.type == "german_high"
                            ? IrregularitySpectrum::kGermanHighInterference
                            : IrregularitySpectrum::kGermanLowInterference);
    o.fra_class = ir.integer("fra_class", 6, 1, 6);
    o.seed = static_cast<std::uint64_t>(ir.integer("seed", 1, 0, 2147483647));
    o.scale = ir.number("scale", 1.0, kNonNegative);
    o.min_wavelength = ir.number("min_wavelength", 1.0, kPositive, "m");
    o.max_wavelength = ir.number("max_wavelength", 100.0, kPositive, "m");
    if (!(o.max_wavelength > o.min_wavelength)) {
      ir.fail("max_wavelength", "must exceed min_wavelength");
    }
    o.components = ir.integer("components", 2000, 1, 100000);
    const LineSpec& rl = *findLine(s.lines, s.rail_line);
    o.x_start = ir.number("x_start", rl.x_start - 200.0, Range::any(), "m");
    o.x_end = ir.number("x_end", rl.x_start + rl.length + 200.0, Range::any(), "m");
    if (!(o.x_end > o.x_start)) ir.fail("x_end", "must exceed x_start");
    o.dx = ir.number("dx", 0.02, kPositive, "m");
  }

  if (top.has("train")) {
    const YamlMap tm = top.map("train");
    tm.requireOnly({"speed", "first_axle_x", "static_start", "vehicles", "vehicles_file"});
    TrainSpec t;
    t.speed = tm.number("speed", Range{0.0, 200.0, false, true}, "m/s");
    t.first_axle_x = tm.number("first_axle_x", 0.0, Range::any(), "m");
    if (tm.has("static_start")) {
      const std::string v = tm.choice("static_start", {"true", "false"});
      t.static_start = v == "true";
    }
    if (tm.has("vehicles") == tm.has("vehicles_file")) {
      tm.fail("vehicles", "give exactly one of 'vehicles' (a list) or 'vehicles_file' (a train "
                          "definition, relative to this file)");
    }
    if (tm.has("vehicles_file")) {
      std::string path = tm.string("vehicles_file");
      const auto slash = source.find_last_of('/');
      if (!path.empty() && path[0] != '/' && slash != std::string::npos) {
        path = source.substr(0, slash + 1) + path;
      }
      if (!std::ifstream(path)) {
        tm.fail("vehicles_file", "cannot open '" + path + "' (paths are relative to this file)");
      }
      t.vehicles = loadTrainDefinition(path).vehicles;
    } else {
      t.vehicles = parseVehicleList(tm, "vehicles");
    }
    s.train = t;
  }

  if (top.has("sensors")) {
    for (const auto& sm : top.maps("sensors", true)) {
      sm.requireOnly({"name", "line", "x"});
      SensorSpec sp;
      sp.name = sm.string("name");
      for (const auto& other : s.sensors)
        if (other.name == sp.name) sm.fail("name", "sensor name '" + sp.name + "' used twice");
      const LineSpec& l = lineRef(sm, "line", s.lines);
      sp.line = l.name;
      sp.x = pointOnLine(sm, "x", l);
      s.sensors.push_back(sp);
    }
  }
  return s;
}

Scenario loadScenario(const std::string& path) {
  return parseScenario(readTextFile(path, "scenario file"), path);
}

std::vector<VehicleSpec> parseVehicleList(const YamlMap& m, const std::string& key) {
  std::vector<VehicleSpec> out;
  for (const auto& vm : m.maps(key)) {
    const VehicleSpec v = parseVehicleSpec(vm);
    const int repeat = vm.integer("repeat", 1, 1, 1000);
    for (int k = 0; k < repeat; ++k) out.push_back(v);
  }
  return out;
}

}  // namespace vbi
