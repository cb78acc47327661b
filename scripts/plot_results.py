#!/usr/bin/env python3
"""Figures of vbi_monitor results, after Dong et al. (2023), Figures 3, 5 and 13-15.

Subcommands (run with Debian's python: /usr/bin/python3 scripts/plot_results.py ...):

  verification CSV --scenario YAML --out PNG
      midpoint displacement and velocity of vbi_simulate's CSV against the first-mode
      (modal, RK4) solution computed here for the scenario's beam and vehicles (Figures 3, 5)
  passage CSV --sensor NAME [--highpass HZ] [--lowpass HZ] [--order N] [--t-split S] --out PNG
      a sensor's velocity with its zero-phase high-pass and low-pass filtered versions, during
      the passage and in free decay (Figures 13, 14)
  spectrum CSV --sensor NAME --start S --duration S [--modes F1,F2 | --scenario YAML] --out PNG
      amplitude spectrum (Hann window, zero-padded FFT) of a window with the model's
      eigenfrequencies marked (Figure 15)
  bag BAG --out-dir DIR [--namespace /bridge] [--sensor midspan]
      the same figures from a bag recorded by the monitoring launch files

Each subcommand prints the paths of the PNG files it wrote, one per line. Bad input (a missing
file or column, a malformed CSV or scenario, inconsistent options) ends with a message naming
the file, column or option and exit status 2.
"""

import argparse
import math
import os
import subprocess
import sys
import textwrap
import warnings

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as _e:  # e.g. a python without Debian's python3-numpy / python3-matplotlib
    sys.stderr.write("plot_results.py: error: %s; this script needs Debian's python3-numpy, "
                     "python3-scipy and python3-matplotlib: run it with /usr/bin/python3\n" % _e)
    sys.exit(2)

PROG = "plot_results.py"
REPO_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SIMULATOR = os.path.join(REPO_ROOT, ".build", "devel", "lib", "vbi_monitor", "vbi_simulate")
DPI = 150

# Units shown on the plots: SI values are scaled for readability.
QUANTITY_UNITS = {
    "displacement": ("mm", 1e3),
    "velocity": ("mm/s", 1e3),
    "acceleration": ("m/s²", 1.0),
}


class InputError(Exception):
    """Bad input: reported as 'plot_results.py: error: ...', exit status 2."""


# --------------------------------------------------------------------------------------------
# CSV of vbi_simulate
# --------------------------------------------------------------------------------------------


class SimulationCsv:
    """The CSV of vbi_simulate --output: t, <sensor>.<quantity>..., wheel<j>.contact_force."""

    def __init__(self, path):
        self.path = path
        try:
            with open(path, "r", encoding="utf-8") as f:
                header = f.readline()
        except OSError as e:
            raise InputError("cannot read CSV '%s': %s" % (path, e.strerror or e))
        except UnicodeDecodeError:
            raise InputError("CSV '%s' is not a text file" % path)
        self.columns = [c.strip() for c in header.strip().split(",")]
        if not header.strip():
            raise InputError("CSV '%s' is empty (expected a header row starting with 't')" % path)
        if self.columns[0] != "t":
            raise InputError("CSV '%s': the first column is '%s', expected 't' (time, s); is it "
                             "a vbi_simulate --output file?" % (path, self.columns[0]))
        if len(set(self.columns)) != len(self.columns):
            dup = sorted({c for c in self.columns if self.columns.count(c) > 1})
            raise InputError("CSV '%s': duplicate column(s) %s" % (path, ", ".join(dup)))
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # "input contained no data": reported below
                data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        except ValueError as e:
            raise InputError("CSV '%s': %s" % (path, self._locate_bad_value(path) or
                                              "malformed data (%s)" % e))
        if data.shape[0] < 2:
            raise InputError("CSV '%s' has %d data row(s), at least 2 are needed"
                             % (path, data.shape[0]))
        if data.shape[1] != len(self.columns):
            raise InputError("CSV '%s': %d values per row but %d columns in the header"
                             % (path, data.shape[1], len(self.columns)))
        for k, name in enumerate(self.columns):
            bad = np.flatnonzero(~np.isfinite(data[:, k]))
            if bad.size:
                raise InputError("CSV '%s': column '%s' has a non-finite value (NaN/Inf) on "
                                 "line %d" % (path, name, bad[0] + 2))
        self.data = data
        self.t = data[:, 0]
        dt = np.diff(self.t)
        if np.any(dt <= 0.0):
            k = int(np.flatnonzero(dt <= 0.0)[0])
            raise InputError("CSV '%s': column 't' does not increase on line %d (t = %g s)"
                             % (path, k + 3, self.t[k + 1]))
        self.dt = float(np.median(dt))
        self.uniform = bool(np.all(np.abs(dt - self.dt) <= 1e-6 * self.dt + 1e-12))

    def _locate_bad_value(self, path):
        """File line and column name of the first value that is not a number."""
        with open(path, "r", encoding="utf-8", errors="replace") as f:
            f.readline()
            for lineno, line in enumerate(f, start=2):
                if not line.strip():
                    continue
                fields = line.rstrip("\r\n").split(",")
                if len(fields) != len(self.columns):
                    return ("line %d has %d values, the header has %d columns"
                            % (lineno, len(fields), len(self.columns)))
                for name, text in zip(self.columns, fields):
                    try:
                        float(text)
                    except ValueError:
                        return "line %d, column '%s': '%s' is not a number" % (lineno, name, text)
        return None

    def sensors(self):
        out = []
        for c in self.columns[1:]:
            if "." in c and not c.startswith("wheel"):
                s = c.rsplit(".", 1)[0]
                if s not in out:
                    out.append(s)
        return out

    def wheel_columns(self):
        return [c for c in self.columns if c.startswith("wheel") and c.endswith(".contact_force")]

    def column(self, name, option_hint=""):
        if name not in self.columns:
            sensors = self.sensors()
            hint = (" (sensors in the file: %s)" % ", ".join(sensors)) if sensors else ""
            raise InputError("CSV '%s' has no column '%s'%s%s"
                             % (self.path, name, hint, option_hint))
        return self.data[:, self.columns.index(name)]

    def sensor_signal(self, sensor, quantity):
        return self.column("%s.%s" % (sensor, quantity), "; check --sensor")

    def require_uniform(self, what):
        if not self.uniform:
            raise InputError("CSV '%s': the time step is not uniform, which %s needs"
                             % (self.path, what))


# --------------------------------------------------------------------------------------------
# Scenario files (the subset the first-mode reference and the passage timing need)
# --------------------------------------------------------------------------------------------


def _load_yaml(path):
    try:
        import yaml  # Debian: python3-yaml
    except ImportError:
        raise InputError("reading scenario '%s' needs the yaml module (Debian: python3-yaml); "
                         "run with /usr/bin/python3" % path)
    try:
        with open(path, "r", encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise InputError("cannot read scenario '%s': %s" % (path, e.strerror or e))
    except yaml.YAMLError as e:
        raise InputError("scenario '%s' is not valid YAML: %s" % (path, e))
    if not isinstance(doc, dict):
        raise InputError("scenario '%s': expected a YAML map at the top level" % path)
    return doc


class Scenario:
    """Beam, train and sensors of a scenario file, read for the modal reference."""

    RIGID_WORDS = ("rigid", "infinite", "inf", ".inf")

    def __init__(self, path):
        self.path = path
        self.doc = _load_yaml(path)
        self.name = str(self.doc.get("name", os.path.splitext(os.path.basename(path))[0]))
        self.description = str(self.doc.get("description", "") or "")
        self.gravity = self._num(self.doc, "gravity", "gravity", default=9.81, minimum=0.0)

    # -- small validated getters --
    def fail(self, key, what):
        raise InputError("scenario '%s': %s: %s" % (self.path, key, what))

    def _num(self, m, key, path, default=None, minimum=None, positive=False):
        if not isinstance(m, dict):
            self.fail(path.rsplit(".", 1)[0], "expected a map")
        if key not in m or m[key] is None:
            if default is None:
                self.fail(path, "required key missing")
            return default
        v = m[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            try:
                v = float(str(v))
            except ValueError:
                self.fail(path, "'%s' is not a number" % (m[key],))
        v = float(v)
        if not math.isfinite(v):
            self.fail(path, "value %s is not finite" % v)
        if positive and not v > 0.0:
            self.fail(path, "value %g must be > 0" % v)
        if minimum is not None and v < minimum:
            self.fail(path, "value %g must be >= %g" % (v, minimum))
        return v

    def _stiffness(self, m, key, path):
        v = m.get(key)
        if isinstance(v, str) and v.strip().lower() in self.RIGID_WORDS:
            return math.inf
        if isinstance(v, float) and math.isinf(v) and v > 0:
            return math.inf
        return self._num(m, key, path, positive=True)

    # -- structure --
    def beam(self):
        """The single simply supported line the first-mode solution applies to."""
        st = self.doc.get("structure")
        if not isinstance(st, dict):
            self.fail("structure", "required map missing")
        lines = st.get("lines")
        if not isinstance(lines, list) or not lines:
            self.fail("structure.lines", "required non-empty list missing")
        if len(lines) != 1:
            self.fail("structure.lines", "%d lines; the first-mode reference needs a single "
                      "simply supported beam" % len(lines))
        ln = lines[0]
        if not isinstance(ln, dict):
            self.fail("structure.lines[0]", "expected a map")
        for key in ("springs", "point_masses"):
            if st.get(key):
                self.fail("structure.%s" % key, "present; the first-mode reference covers a bare "
                          "simply supported beam only")
        b = {"name": str(ln.get("name", "beam"))}
        b["x_start"] = self._num(ln, "x_start", "structure.lines[0].x_start", default=0.0)
        b["length"] = self._num(ln, "length", "structure.lines[0].length", positive=True)
        b["E"] = self._num(ln, "E", "structure.lines[0].E", positive=True)
        b["I"] = self._num(ln, "I", "structure.lines[0].I", positive=True)
        if "mass_per_length" in ln:
            b["m"] = self._num(ln, "mass_per_length", "structure.lines[0].mass_per_length",
                               positive=True)
        else:
            b["m"] = (self._num(ln, "density", "structure.lines[0].density", positive=True)
                      * self._num(ln, "area", "structure.lines[0].area", positive=True))
        x0, x1 = b["x_start"], b["x_start"] + b["length"]
        sup = st.get("supports") or []
        ends = set()
        for k, s in enumerate(sup):
            if not isinstance(s, dict):
                self.fail("structure.supports[%d]" % k, "expected a map")
            kind = str(s.get("type", "pinned"))
            x = self._num(s, "x", "structure.supports[%d].x" % k)
            tol = 1e-9 * b["length"]
            at = "start" if abs(x - x0) <= tol else "end" if abs(x - x1) <= tol else None
            if kind not in ("pinned", "roller") or at is None:
                self.fail("structure.supports[%d]" % k, "%s support at x = %g m; the first-mode "
                          "reference needs pinned/roller supports at both ends only" % (kind, x))
            ends.add(at)
        if ends != {"start", "end"}:
            self.fail("structure.supports", "the beam is not supported at both ends")
        b["zeta"] = None
        rd = st.get("rayleigh_damping")
        if rd:
            zeta = self._num(rd, "zeta", "structure.rayleigh_damping.zeta", minimum=0.0)
            f1 = self._num(rd, "f1", "structure.rayleigh_damping.f1", positive=True)
            f2 = self._num(rd, "f2", "structure.rayleigh_damping.f2", positive=True)
            w1, w2 = 2 * math.pi * f1, 2 * math.pi * f2
            b["rayleigh"] = (2 * zeta * w1 * w2 / (w1 + w2), 2 * zeta / (w1 + w2))
        else:
            b["rayleigh"] = (0.0, 0.0)
        tr = self.doc.get("track") or {}
        if tr.get("rail_line") not in (None, b["name"]):
            self.fail("track.rail_line", "'%s' is not the beam '%s'" % (tr.get("rail_line"),
                                                                       b["name"]))
        irr = tr.get("irregularity")
        if isinstance(irr, dict) and str(irr.get("type", "none")) != "none":
            self.fail("track.irregularity", "type '%s'; the first-mode reference assumes a smooth "
                      "rail (type none)" % irr.get("type"))
        return b

    def rail_extent(self):
        """[x_start, x_end] of the rail line (where wheels enter and leave)."""
        st = self.doc.get("structure") or {}
        lines = st.get("lines") or []
        rail = (self.doc.get("track") or {}).get("rail_line")
        for k, ln in enumerate(lines):
            if isinstance(ln, dict) and (rail is None or ln.get("name") == rail):
                x0 = self._num(ln, "x_start", "structure.lines[%d].x_start" % k, default=0.0)
                return x0, x0 + self._num(ln, "length", "structure.lines[%d].length" % k,
                                          positive=True)
        self.fail("track.rail_line", "no line named '%s'" % rail)

    def sensor_x(self, name):
        for k, s in enumerate(self.doc.get("sensors") or []):
            if isinstance(s, dict) and str(s.get("name")) == name:
                return self._num(s, "x", "sensors[%d].x" % k)
        names = [str(s.get("name")) for s in self.doc.get("sensors") or [] if isinstance(s, dict)]
        raise InputError("scenario '%s' has no sensor '%s' (sensors: %s)"
                         % (self.path, name, ", ".join(names) or "none"))

    def sensor_names(self):
        return [str(s.get("name")) for s in self.doc.get("sensors") or [] if isinstance(s, dict)]

    # -- train --
    def train(self):
        tr = self.doc.get("train")
        if not isinstance(tr, dict):
            self.fail("train", "required map missing (no vehicles to compare with)")
        speed = self._num(tr, "speed", "train.speed", positive=True)
        x0 = self._num(tr, "first_axle_x", "train.first_axle_x", default=0.0)
        vehicles = tr.get("vehicles")
        if not isinstance(vehicles, list) or not vehicles:
            self.fail("train.vehicles", "required non-empty list missing")
        blocks = []
        for k, v in enumerate(vehicles):
            if not isinstance(v, dict):
                self.fail("train.vehicles[%d]" % k, "expected a map")
            block = self._vehicle(v, "train.vehicles[%d]" % k)
            gap = self._num(v, "gap", "train.vehicles[%d].gap" % k, default=0.0, minimum=0.0)
            rep = int(self._num(v, "repeat", "train.vehicles[%d].repeat" % k, default=1,
                                minimum=1))
            for _ in range(rep):
                blocks.append((block, gap))
        return Train(blocks, self.gravity), speed, x0

    def _vehicle(self, v, path):
        g = self.gravity
        kind = str(v.get("type"))
        if kind == "moving_force":
            p = self._num(v, "load", path + ".load", positive=True)
            return VehicleBlock(kind, 0, np.zeros((1, 1)), np.zeros((1, 1)), np.zeros((1, 1)),
                                np.array([p]), [0.0])
        if kind == "moving_mass":
            m = self._num(v, "mass", path + ".mass", positive=True)
            return VehicleBlock(kind, 0, np.array([[m]]), np.zeros((1, 1)), np.zeros((1, 1)),
                                np.array([m * g]), [0.0])
        if kind == "sprung_mass":
            mv = self._num(v, "body_mass", path + ".body_mass", positive=True)
            mw = self._num(v, "wheel_mass", path + ".wheel_mass", default=0.0, minimum=0.0)
            kv = self._stiffness(v, "suspension_stiffness", path + ".suspension_stiffness")
            cv = self._num(v, "suspension_damping", path + ".suspension_damping", default=0.0,
                           minimum=0.0)
            if math.isinf(kv):  # rigid suspension: a moving mass Mv + Mw
                return VehicleBlock(kind, 0, np.array([[mv + mw]]), np.zeros((1, 1)),
                                    np.zeros((1, 1)), np.array([(mv + mw) * g]), [0.0])
            link = np.array([[1.0, -1.0], [-1.0, 1.0]])
            return VehicleBlock(kind, 1, np.diag([mv, mw]), cv * link, kv * link,
                                np.array([mv * g, mw * g]), [0.0])
        if kind in ("rigid_bar", "suspended_car"):
            mv = self._num(v, "body_mass", path + ".body_mass", positive=True)
            iv = self._num(v, "pitch_inertia", path + ".pitch_inertia", positive=True)
            mw = self._num(v, "wheel_mass", path + ".wheel_mass", default=0.0, minimum=0.0)
            kv = self._stiffness(v, "suspension_stiffness", path + ".suspension_stiffness")
            cv = self._num(v, "suspension_damping", path + ".suspension_damping", default=0.0,
                           minimum=0.0)
            if kind == "rigid_bar":
                offsets = [0.0, self._num(v, "axle_spacing", path + ".axle_spacing",
                                          positive=True)]
            else:
                offs = v.get("axle_offsets")
                if not isinstance(offs, list) or len(offs) < 2:
                    self.fail(path + ".axle_offsets", "expected a list of at least 2 offsets")
                offsets = [float(o) for o in offs]
            return rigid_body_vehicle(kind, mv, iv, mw, offsets, kv, cv, g, self, path)
        if kind == "railway_car":
            self.fail(path + ".type", "railway_car is not covered by the first-mode reference "
                      "(supported: moving_force, moving_mass, sprung_mass, rigid_bar, "
                      "suspended_car)")
        self.fail(path + ".type", "unknown vehicle type '%s'" % kind)

    def last_wheel_leaves(self):
        """Time at which the last wheel of the train passes the end of the rail line."""
        train, speed, x0 = self.train_geometry()
        _, x_end = self.rail_extent()
        return (x_end - x0 + train) / speed

    def train_geometry(self):
        """(offset of the last axle behind the leading one, speed, first_axle_x): no dynamics."""
        tr = self.doc.get("train")
        if not isinstance(tr, dict):
            self.fail("train", "required map missing")
        speed = self._num(tr, "speed", "train.speed", positive=True)
        x0 = self._num(tr, "first_axle_x", "train.first_axle_x", default=0.0)
        behind = 0.0
        for k, v in enumerate(tr.get("vehicles") or []):
            path = "train.vehicles[%d]" % k
            kind = str(v.get("type"))
            if kind == "rigid_bar":
                length = self._num(v, "axle_spacing", path + ".axle_spacing", positive=True)
            elif kind == "suspended_car":
                length = max(float(o) for o in v.get("axle_offsets") or [0.0])
            elif kind == "railway_car":
                length = (self._num(v, "bogie_spacing", path + ".bogie_spacing", positive=True)
                          + self._num(v, "axle_spacing", path + ".axle_spacing", positive=True))
            else:
                length = 0.0
            gap = self._num(v, "gap", path + ".gap", default=0.0, minimum=0.0)
            rep = int(self._num(v, "repeat", path + ".repeat", default=1, minimum=1))
            for r in range(rep):
                if k > 0 or r > 0:
                    behind += gap
                behind += length
        return behind, speed, x0


class VehicleBlock:
    """One vehicle for the modal reference: DOFs [bodies (nb); wheels], M y'' + C y' + K y + G
    = [0; f_c] (G: gravity load, positive down; f_c: contact forces, compression > 0)."""

    def __init__(self, kind, nb, m, c, k, g, offsets):
        self.kind, self.nb = kind, nb
        self.m, self.c, self.k, self.g = m, c, k, g
        self.offsets = list(offsets)


def rigid_body_vehicle(kind, mv, iv, mw, offsets, kv, cv, g, scn, path):
    """Body (bounce z, pitch theta) over wheels at `offsets` behind the leading axle, centre
    midway between the first and last axle; a body point `a` behind the centre moves
    z + a theta (theta about +y, as in vehicle_library.cpp). Rigid suspensions (2 wheels):
    the body follows the wheels, z = (u0 + u1)/2, theta = (u1 - u0)/s."""
    if any(b <= a for a, b in zip(offsets, offsets[1:])) or offsets[0] != 0.0:
        scn.fail(path + ".axle_offsets", "must start at 0 and increase")
    centre = 0.5 * offsets[-1]
    rows = np.array([[1.0, o - centre] for o in offsets])  # body point above each wheel
    nw = len(offsets)
    if math.isinf(kv):
        if nw != 2:
            scn.fail(path + ".suspension_stiffness", "rigid suspensions on %d axles are "
                     "statically indeterminate; the reference handles 2" % nw)
        t = np.linalg.inv(rows)  # [z, theta] = T u
        m = t.T @ np.diag([mv, iv]) @ t + mw * np.eye(2)
        weight = t.T @ np.array([mv * g, 0.0]) + mw * g
        return VehicleBlock(kind, 0, m, np.zeros((2, 2)), np.zeros((2, 2)), weight, offsets)
    a = np.hstack([rows, -np.eye(nw)])  # relative displacement body point - wheel
    k = kv * a.T @ a
    c = cv * a.T @ a
    m = np.diag([mv, iv] + [mw] * nw)
    weight = np.array([mv * g, 0.0] + [mw * g] * nw)
    return VehicleBlock(kind, 2, m, c, k, weight, offsets)


class Train:
    """All vehicles assembled: y = [all body DOFs; all wheels], offsets behind the leading axle."""

    def __init__(self, blocks_with_gaps, gravity):
        self.kinds = [b.kind for b, _ in blocks_with_gaps]
        nb = sum(b.nb for b, _ in blocks_with_gaps)
        nw = sum(len(b.offsets) for b, _ in blocks_with_gaps)
        n = nb + nw
        self.nb, self.nw = nb, nw
        self.m, self.c, self.k = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        self.g = np.zeros(n)
        self.offsets = []
        ib, iw, behind = 0, nb, 0.0
        for idx, (b, gap) in enumerate(blocks_with_gaps):
            if idx > 0:
                behind += gap
            nwb = len(b.offsets)
            sel = list(range(ib, ib + b.nb)) + list(range(iw, iw + nwb))
            self.m[np.ix_(sel, sel)] += b.m
            self.c[np.ix_(sel, sel)] += b.c
            self.k[np.ix_(sel, sel)] += b.k
            self.g[sel] += b.g
            self.offsets += [behind + o for o in b.offsets]
            behind += b.offsets[-1]
            ib += b.nb
            iw += nwb


class ModalReference:
    """Simply supported beam in `modes` sine modes under the train, rigid contact, RK4.

    w(x,t) = sum_i q_i(t) sin(i pi x/L), modal mass m L/2, omega_i = (i pi/L)^2 sqrt(EI/m).
    Wheel j at x_j(t) = x0 - offset_j + v t; on the beam u_j = sum_i phi_ij q_i and
    u_j'' = sum_i phi_ij q_i'' + 2 v phi'_ij q_i' + v^2 phi''_ij q_i; off the beam u_j = 0.
    Beam: (m L/2)(q'' + 2 zeta w q' + w^2 q) = -Phi^T f_c; vehicle: M y'' + C y' + K y + G =
    [0; f_c]. Eliminating f_c gives one linear system for [q''; z''] per evaluation. When a wheel
    enters or leaves the beam, phi' jumps: the imposed jump of its velocity is an impulse, and
    [q'; z'] jump so that momentum is conserved (same matrix, right-hand side -[Phi^T; I_b]
    M_w. du). Vehicles start in static equilibrium, the beam at rest and undeflected."""

    def __init__(self, beam, train, speed, x0, modes=1):
        self.length = beam["length"]
        self.xs = beam["x_start"]
        self.train, self.v, self.x0, self.n = train, speed, x0, modes
        i = np.arange(1, modes + 1)
        self.kappa = i * math.pi / self.length
        self.omega = self.kappa ** 2 * math.sqrt(beam["E"] * beam["I"] / beam["m"])
        a, b = beam["rayleigh"]
        self.cdamp = a + b * self.omega ** 2  # 2 zeta_i omega_i
        self.mm = 0.5 * beam["m"] * self.length
        nb = train.nb
        self.mbb = train.m[:nb, :nb]
        self.mbw = train.m[:nb, nb:]
        self.mwb = train.m[nb:, :nb]
        self.mww = train.m[nb:, nb:]
        self.offsets = np.array(train.offsets)

    def positions(self, t):
        return self.x0 - self.offsets + self.v * t - self.xs  # relative to the beam start

    def mask(self, t):
        x = self.positions(t)
        return (x > 0.0) & (x < self.length)

    def shapes(self, t, on):
        x = self.positions(t)[:, None]
        s, c = np.sin(self.kappa * x), np.cos(self.kappa * x)
        onf = on[:, None].astype(float)
        return s * onf, self.kappa * c * onf, -self.kappa ** 2 * s * onf

    def system(self, p):
        n, nb = self.n, self.train.nb
        a = np.empty((n + nb, n + nb))
        a[:n, :n] = self.mm * np.eye(n) + p.T @ self.mww @ p
        a[:n, n:] = p.T @ self.mwb
        a[n:, :n] = self.mbw @ p
        a[n:, n:] = self.mbb
        return a

    def deriv(self, t, on, q, qd, z, zd):
        tr, v, n = self.train, self.v, self.n
        p, dp, ddp = self.shapes(t, on)
        y = np.concatenate([z, p @ q])
        yd = np.concatenate([zd, p @ qd + v * (dp @ q)])
        conv = 2.0 * v * (dp @ qd) + v * v * (ddp @ q)
        f = tr.k @ y + tr.c @ yd + tr.g
        rhs = np.empty(n + tr.nb)
        rhs[:n] = (-self.mm * (self.omega ** 2 * q + self.cdamp * qd)
                   - p.T @ (self.mww @ conv + f[tr.nb:]))
        rhs[n:] = -(self.mbw @ conv + f[:tr.nb])
        acc = np.linalg.solve(self.system(p), rhs)
        return acc[:n], acc[n:]

    def jump(self, t, before, after, q, qd, zd):
        _, dp0, _ = self.shapes(t, before)
        p1, dp1, _ = self.shapes(t, after)
        du = self.v * ((dp1 - dp0) @ q)
        rhs = np.concatenate([-p1.T @ (self.mww @ du), -(self.mbw @ du)])
        d = np.linalg.solve(self.system(p1), rhs)
        return qd + d[:self.n], zd + d[self.n:]

    def edge_times(self):
        out = []
        for o in self.offsets:
            for edge in (0.0, self.length):
                out.append((edge + self.xs - self.x0 + o) / self.v)
        return out

    def solve(self, t_out, x_sensor, h_max):
        """Sensor displacement and velocity at the times t_out (ascending, t_out[0] >= 0)."""
        tr, n = self.train, self.n
        q, qd = np.zeros(n), np.zeros(n)
        z, zd = np.zeros(tr.nb), np.zeros(tr.nb)
        if tr.nb:
            z = -np.linalg.solve(tr.k[:tr.nb, :tr.nb], tr.g[:tr.nb])  # wheels at 0
        t_end = float(t_out[-1])
        marks = sorted(set([float(x) for x in t_out if x > 0.0]
                           + [te for te in self.edge_times() if 0.0 < te < t_end]))
        bp = []
        for x in marks:
            if not bp or x - bp[-1] > 1e-12:
                bp.append(x)
        shape_s = np.sin(self.kappa * (x_sensor - self.xs))
        results = {}
        t = 0.0
        if t_out[0] <= 0.0:
            results[0.0] = (0.0, 0.0)
        prev = self.mask(-1e-9)
        for tb in bp:
            on = self.mask(0.5 * (t + tb))
            if not np.array_equal(on, prev):
                qd, zd = self.jump(t, prev, on, q, qd, zd)
            prev = on
            nsub = max(1, int(math.ceil((tb - t) / h_max - 1e-9)))
            h = (tb - t) / nsub
            for s in range(nsub):
                ts = t + s * h
                a1, b1 = self.deriv(ts, on, q, qd, z, zd)
                q2, qd2 = q + 0.5 * h * qd, qd + 0.5 * h * a1
                z2, zd2 = z + 0.5 * h * zd, zd + 0.5 * h * b1
                a2, b2 = self.deriv(ts + 0.5 * h, on, q2, qd2, z2, zd2)
                q3, qd3 = q + 0.5 * h * qd2, qd + 0.5 * h * a2
                z3, zd3 = z + 0.5 * h * zd2, zd + 0.5 * h * b2
                a3, b3 = self.deriv(ts + 0.5 * h, on, q3, qd3, z3, zd3)
                q4, qd4, z4, zd4 = q + h * qd3, qd + h * a3, z + h * zd3, zd + h * b3
                a4, b4 = self.deriv(ts + h, on, q4, qd4, z4, zd4)
                q = q + h / 6.0 * (qd + 2 * qd2 + 2 * qd3 + qd4)
                qd = qd + h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4)
                z = z + h / 6.0 * (zd + 2 * zd2 + 2 * zd3 + zd4)
                zd = zd + h / 6.0 * (b1 + 2 * b2 + 2 * b3 + b4)
            t = tb
            results[tb] = (float(shape_s @ q), float(shape_s @ qd))
        keys = np.array(sorted(results))
        w = np.empty(len(t_out))
        wd = np.empty(len(t_out))
        for k, x in enumerate(t_out):
            j = int(np.argmin(np.abs(keys - x)))
            w[k], wd[k] = results[keys[j]]
        return w, wd


# --------------------------------------------------------------------------------------------
# Signal processing
# --------------------------------------------------------------------------------------------


def check_filter_options(highpass, lowpass, order, fs, where):
    if not highpass > 0.0:
        raise InputError("--highpass %g Hz must be > 0" % highpass)
    if not lowpass > highpass:
        raise InputError("--lowpass %g Hz must be above --highpass %g Hz" % (lowpass, highpass))
    if not lowpass < 0.5 * fs:
        raise InputError("--lowpass %g Hz must be below the Nyquist frequency %g Hz of %s"
                         % (lowpass, 0.5 * fs, where))
    if not 1 <= order <= 16:
        raise InputError("--order %d must be in 1..16" % order)


def zero_phase(x, fs, cutoff, btype, order, what):
    """Butterworth second-order sections run forwards and backwards (scipy's sosfiltfilt)."""
    from scipy import signal
    sos = signal.butter(order, cutoff, btype=btype, fs=fs, output="sos")
    padlen = 3 * (2 * len(sos) + 1 - min(int((sos[:, 2] == 0).sum()), int((sos[:, 5] == 0).sum())))
    if len(x) <= padlen:
        raise InputError("%s has %d samples; the order-%d filter needs more than %d"
                         % (what, len(x), order, padlen))
    return signal.sosfiltfilt(sos, x)


def amplitude_spectrum(x, fs, pad_factor=4):
    """Single-sided amplitude spectrum as in src/core/signal/spectrum.cpp: mean removed, Hann window,
    zero padded to the next power of two >= pad_factor x length, scaled by 2/sum(window) so a
    sinusoid of amplitude A peaks near A."""
    n = len(x)
    nfft = 1
    while nfft < pad_factor * n:
        nfft *= 2
    w = 0.5 * (1.0 - np.cos(2.0 * np.pi * np.arange(n) / (n - 1)))
    spec = np.fft.rfft(w * (x - np.mean(x)), nfft)
    amp = 2.0 * np.abs(spec) / w.sum()
    amp[0] *= 0.5
    if nfft % 2 == 0:
        amp[-1] *= 0.5
    return np.arange(len(amp)) * fs / nfft, amp


def dominant_peak(freq, amp, fmin, fmax):
    """Largest local maximum in [fmin, fmax], frequency refined by a parabola on log amplitudes."""
    band = np.flatnonzero((freq >= fmin) & (freq <= fmax))
    band = band[(band > 0) & (band < len(amp) - 1)]
    if band.size == 0:
        return None
    local = band[(amp[band] >= amp[band - 1]) & (amp[band] >= amp[band + 1])]
    if local.size == 0:
        return None
    k = int(local[np.argmax(amp[local])])
    a, b, g = np.log(np.maximum(amp[k - 1:k + 2], 1e-300))
    den = a - 2.0 * b + g
    p = float(np.clip(0.5 * (a - g) / den, -0.5, 0.5)) if den != 0.0 else 0.0
    return (k + p) * (freq[1] - freq[0]), float(amp[k])


# --------------------------------------------------------------------------------------------
# Plot helpers
# --------------------------------------------------------------------------------------------


def save(fig, path):
    d = os.path.dirname(os.path.abspath(path))
    try:
        os.makedirs(d, exist_ok=True)
        fig.savefig(path, dpi=DPI)
    except OSError as e:
        raise InputError("cannot write '%s': %s" % (path, e.strerror or e))
    finally:
        plt.close(fig)
    print(path)


def draw_modes(ax, modes, fmax):
    """Model eigenfrequencies as labelled vertical dashed lines (those up to fmax)."""
    first = True
    for i, f in enumerate(modes):
        if f > fmax:
            continue
        ax.axvline(f, color="tab:red", ls="--", lw=1.0,
                   label="model eigenfrequencies" if first else None)
        first = False
        label = "f%d = %.3f Hz" % (i + 1, f)
        ax.annotate(label, xy=(f, 0.0), xycoords=("data", "axes fraction"),
                    xytext=(3, 4), textcoords="offset points", rotation=90, va="bottom",
                    ha="left", fontsize=8, color="tab:red",
                    bbox=dict(fc="white", ec="none", alpha=0.75, pad=1.0))


def parse_modes(text):
    try:
        modes = [float(s) for s in text.replace(" ", "").split(",") if s]
    except ValueError:
        raise InputError("--modes '%s': expected comma-separated frequencies in Hz, e.g. "
                         "4.78,19.1" % text)
    if not modes or any(not (m > 0.0 and math.isfinite(m)) for m in modes):
        raise InputError("--modes '%s': the frequencies must be positive numbers" % text)
    return modes


def modes_from_simulator(simulator, scenario):
    """Run vbi_simulate SCENARIO --modes and parse its 'modes f1 f2 ... Hz' line."""
    if not os.path.isfile(scenario):
        raise InputError("scenario '%s' does not exist" % scenario)
    if not (os.path.isfile(simulator) and os.access(simulator, os.X_OK)):
        raise InputError("simulator '%s' not found or not executable (build with "
                         "bash scripts/build.sh, or give --simulator)" % simulator)
    cmd = [simulator, scenario, "--modes", "--duration", "0.001", "--quiet"]
    try:
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=600)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise InputError("running %s failed: %s" % (" ".join(cmd), e))
    if r.returncode != 0:
        raise InputError("%s failed (exit %d): %s" % (" ".join(cmd), r.returncode,
                                                      (r.stderr or r.stdout).strip()))
    for line in r.stdout.splitlines():
        tok = line.split()
        if tok and tok[0] == "modes":
            vals = []
            for s in tok[1:]:
                if s == "Hz":
                    break
                vals.append(float(s))
            if vals:
                return vals
    raise InputError("no 'modes' line in the output of %s" % " ".join(cmd))


def pick_sensor(csv, requested, scenario=None, beam=None):
    if requested:
        return requested
    sensors = csv.sensors()
    if not sensors:
        raise InputError("CSV '%s' has no sensor columns" % csv.path)
    if len(sensors) == 1 or scenario is None:
        return sensors[0]
    mid = beam["x_start"] + 0.5 * beam["length"]
    known = [s for s in sensors if s in scenario.sensor_names()]
    if not known:
        return sensors[0]
    return min(known, key=lambda s: abs(scenario.sensor_x(s) - mid))


# --------------------------------------------------------------------------------------------
# Subcommands
# --------------------------------------------------------------------------------------------


def cmd_verification(args):
    csv = SimulationCsv(args.csv)
    scn = Scenario(args.scenario)
    beam = scn.beam()
    train, speed, x0 = scn.train()
    wheels = csv.wheel_columns()
    if len(wheels) != train.nw:
        raise InputError("CSV '%s' has %d wheel column(s) but scenario '%s' has %d wheel(s): "
                         "are they from the same run?" % (csv.path, len(wheels), scn.path,
                                                           train.nw))
    sensor = pick_sensor(csv, args.sensor, scn, beam)
    w_fe = csv.sensor_signal(sensor, "displacement")
    v_fe = csv.sensor_signal(sensor, "velocity")
    xs = scn.sensor_x(sensor)
    if not beam["x_start"] <= xs <= beam["x_start"] + beam["length"]:
        raise InputError("sensor '%s' at x = %g m is not on the beam" % (sensor, xs))
    if args.modes < 1 or args.modes > 200:
        raise InputError("--reference-modes %d must be in 1..200" % args.modes)
    ref = ModalReference(beam, train, speed, x0, args.modes)
    h = args.rk4_step if args.rk4_step else min(csv.dt / 4.0, 0.02 / float(ref.omega[-1]))
    if not h > 0.0:
        raise InputError("--rk4-step must be > 0")
    if csv.t[0] < 0.0:
        raise InputError("CSV '%s': column 't' starts at %g s < 0" % (csv.path, csv.t[0]))
    w_ref, v_ref = ref.solve(csv.t, xs, h)

    ref_label = ("first-mode analytical" if args.modes == 1
                 else "%d-mode modal solution" % args.modes)
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    uw, sw = QUANTITY_UNITS["displacement"]
    uv, sv = QUANTITY_UNITS["velocity"]
    for ax, fe, rf, q, unit, scale in ((axes[0], w_fe, w_ref, "displacement", uw, sw),
                                       (axes[1], v_fe, v_ref, "velocity", uv, sv)):
        ax.plot(csv.t, fe * scale, color="tab:blue", lw=1.3, label="VBI element (vbi_simulate)")
        ax.plot(csv.t, rf * scale, color="k", ls="--", lw=1.3, label=ref_label)
        ax.set_ylabel("%s %s (%s)" % ("midpoint" if abs(xs - beam["x_start"] - 0.5 * beam["length"])
                                      < 1e-6 * beam["length"] else "sensor", q, unit))
        ax.grid(True, alpha=0.3)
        i_fe, i_rf = int(np.argmax(np.abs(fe))), int(np.argmax(np.abs(rf)))
        ax.set_title("peak: %.4g %s at %.3f s (VBI element), %.4g %s at %.3f s (%s)"
                     % (fe[i_fe] * scale, unit, csv.t[i_fe], rf[i_rf] * scale, unit,
                        csv.t[i_rf], "first mode" if args.modes == 1 else "modal"),
                     loc="left", fontsize=8)
    # wheels entering / leaving the beam
    labelled = False
    for te in sorted(ref.edge_times()):
        if csv.t[0] < te < csv.t[-1]:
            for ax in axes:
                ax.axvline(te, color="0.6", ls=":", lw=0.9,
                           label=None if labelled or ax is not axes[0]
                           else "a wheel enters / leaves the beam")
            labelled = True
    axes[0].legend(loc="best", fontsize=8)
    axes[1].set_xlabel("time (s)")
    kinds = ", ".join(sorted(set(train.kinds)))
    fig.suptitle("%s: %s of beam '%s' at x = %g m\n%s at %.2f m/s, L = %g m, f1 = %.3f Hz"
                 % (scn.name, sensor, beam["name"], xs, kinds, speed, beam["length"],
                    ref.omega[0] / (2 * math.pi)), fontsize=10)
    fig.tight_layout()
    save(fig, args.out)


def cmd_passage(args):
    csv = SimulationCsv(args.csv)
    csv.require_uniform("filtering")
    fs = 1.0 / csv.dt
    check_filter_options(args.highpass, args.lowpass, args.order, fs,
                         "'%s' (sampled at %g Hz)" % (csv.path, fs))
    sensor = pick_sensor(csv, args.sensor)
    x = csv.sensor_signal(sensor, args.quantity)
    if args.t_split is not None:
        t_split, how = args.t_split, "given by --t-split"
    elif args.scenario:
        t_split, how = (Scenario(args.scenario).last_wheel_leaves(),
                        "when the last wheel leaves the rail line of %s" % args.scenario)
    else:
        raise InputError("give --t-split S, or --scenario YAML to compute when the last wheel "
                         "leaves (it cannot be read reliably from '%s': the contact force of a "
                         "wheel that has left keeps ringing for a while)" % csv.path)
    before = csv.t < t_split
    if not before.any() or before.all():
        raise InputError("t_split = %g s (%s) leaves no samples %s in '%s' (t from %g to %g s); "
                         "for a free decay simulate longer (vbi_simulate --duration or "
                         "time.free_decay)" % (t_split, how, "before it" if not before.any()
                                               else "after it", csv.path, csv.t[0], csv.t[-1]))
    parts = [("During the passage", before), ("Free decay", ~before)]
    if args.separate:
        filt = []
        for title, sel in parts:
            what = "the %s part of '%s'" % (title.lower(), csv.path)
            filt.append((zero_phase(x[sel], fs, args.highpass, "highpass", args.order, what),
                         zero_phase(x[sel], fs, args.lowpass, "lowpass", args.order, what)))
    else:
        hp = zero_phase(x, fs, args.highpass, "highpass", args.order, "'%s'" % csv.path)
        lp = zero_phase(x, fs, args.lowpass, "lowpass", args.order, "'%s'" % csv.path)
        filt = [(hp[sel], lp[sel]) for _, sel in parts]

    unit, scale = QUANTITY_UNITS[args.quantity]
    fig, axes = plt.subplots(3, 2, figsize=(12, 8), sharex="col")
    rows = [("time history", "tab:blue"),
            ("high-pass %g Hz" % args.highpass, "tab:green"),
            ("low-pass %g Hz" % args.lowpass, "tab:orange")]
    for col, ((title, sel), (hp_part, lp_part)) in enumerate(zip(parts, filt)):
        t = csv.t[sel]
        for row, (y, (label, color)) in enumerate(zip((x[sel], hp_part, lp_part), rows)):
            ax = axes[row, col]
            ax.plot(t, y * scale, color=color, lw=0.9)
            ax.grid(True, alpha=0.3)
            ax.set_ylabel("%s\n%s (%s)" % (label, args.quantity, unit) if col == 0
                          else "%s (%s)" % (args.quantity, unit))
        axes[0, col].set_title("%s (%s %.3f s)" % (title, "t <" if col == 0 else "t ≥", t_split),
                               fontsize=10)
        axes[2, col].set_xlabel("time (s)")
    fig.suptitle("%s: %s %s, zero-phase Butterworth order %d%s\nt_split %s"
                 % (os.path.basename(csv.path), sensor, args.quantity, args.order,
                    ", each part filtered on its own" if args.separate else "", how), fontsize=10)
    fig.tight_layout()
    save(fig, args.out)


def cmd_spectrum(args):
    csv = SimulationCsv(args.csv)
    csv.require_uniform("the FFT")
    fs = 1.0 / csv.dt
    sensor = pick_sensor(csv, args.sensor)
    x = csv.sensor_signal(sensor, args.quantity)
    if not args.duration > 0.0:
        raise InputError("--duration %g s must be > 0" % args.duration)
    t0, t1 = args.start, args.start + args.duration
    tol = 0.5 * csv.dt
    if t0 < csv.t[0] - tol or t1 > csv.t[-1] + tol:
        raise InputError("window [%g, %g] s is outside '%s' (t from %g to %g s)"
                         % (t0, t1, csv.path, csv.t[0], csv.t[-1]))
    sel = (csv.t >= t0 - tol) & (csv.t <= t1 + tol)
    if sel.sum() < 16:
        raise InputError("window [%g, %g] s holds %d samples of '%s'; at least 16 are needed"
                         % (t0, t1, int(sel.sum()), csv.path))
    if args.pad_factor < 1:
        raise InputError("--pad-factor must be >= 1")
    freq, amp = amplitude_spectrum(x[sel], fs, args.pad_factor)
    if args.modes:
        modes, src = parse_modes(args.modes), "--modes"
    elif args.scenario:
        modes, src = modes_from_simulator(args.simulator, args.scenario), "vbi_simulate --modes"
    else:
        modes, src = [], None
    fmax = min(args.max_frequency, 0.5 * fs) if args.max_frequency else min(30.0, 0.5 * fs)
    if not fmax > args.min_frequency:
        raise InputError("--max-frequency %g Hz must be above --min-frequency %g Hz"
                         % (fmax, args.min_frequency))
    unit, scale = QUANTITY_UNITS[args.quantity]
    show = freq <= fmax
    fig, ax = plt.subplots(figsize=(8, 4.8))
    ax.plot(freq[show], amp[show] * scale, color="tab:blue", lw=1.2,
            label="FFT of the %s (Hann, zero-padded x%d)" % (args.quantity, args.pad_factor))
    draw_modes(ax, modes, fmax)
    peak = dominant_peak(freq, amp, args.min_frequency, fmax)
    extra = ""
    if peak:
        fp, ap = peak
        ax.plot([fp], [ap * scale], "v", color="k", ms=7,
                label="dominant peak %.3f Hz" % fp)
        if modes:
            near = min(modes, key=lambda m: abs(m - fp))
            extra = ("\npeak %.4f Hz vs model %.4f Hz: %+.3f %%"
                     % (fp, near, 100 * (fp - near) / near))
    if args.log:
        ax.set_yscale("log")
    ax.set_xlim(0.0, fmax)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("amplitude (%s)" % unit)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    name = os.path.basename(args.scenario) if args.scenario else os.path.basename(csv.path)
    ax.set_title("%s: %s %s, window %.3f-%.3f s%s%s"
                 % (name, sensor, args.quantity, t0, t1,
                    " (modes from %s)" % src if src else "", extra), fontsize=10)
    fig.tight_layout()
    save(fig, args.out)


# -- bag --

EVENT_NAMES = {0: "SCHEDULED", 1: "ENTERED", 2: "LEFT", 3: "FREE_DECAY_ENDED", 4: "REFUSED",
               5: "INTERRUPTED"}
EVENT_COLORS = {0: "0.5", 1: "tab:green", 2: "tab:red", 3: "tab:purple", 4: "k", 5: "k"}


def read_bag(path, ns, sensor):
    try:
        import rosbag  # Debian: python3-rosbag; imported only for bag input
    except ImportError:
        raise InputError("the bag subcommand needs the rosbag python module (Debian: "
                         "python3-rosbag); run with /usr/bin/python3")
    if not os.path.isfile(path):
        raise InputError("bag '%s' does not exist" % path)
    try:
        bag = rosbag.Bag(path)
    except Exception as e:  # rosbag raises ROSBagException, ROSBagFormatException, OSError
        raise InputError("cannot open bag '%s': %s" % (path, e))
    topics = {
        "velocity": "%s/sensors/%s/velocity" % (ns, sensor),
        "events": ns + "/passage_events",
        "modes": ns + "/modal_frequencies",
        "highpass": ns + "/analysis/highpass",
        "lowpass": ns + "/analysis/lowpass",
        "spectrum": ns + "/analysis/spectrum",
        "comparison": ns + "/analysis/modal_comparison",
    }
    with bag:
        present = set(bag.get_type_and_topic_info().topics.keys())
        if topics["velocity"] not in present:
            raise InputError("bag '%s' has no topic %s (check --namespace and --sensor); its "
                             "topics: %s" % (path, topics["velocity"],
                                             ", ".join(sorted(present)) or "none"))
        out = {k: [] for k in topics}
        rev = {v: k for k, v in topics.items()}
        for topic, msg, _ in bag.read_messages(topics=[t for t in topics.values() if t in present]):
            out[rev[topic]].append(msg)
    return out


def window_key(msg_pid, start):
    return (int(msg_pid), round(start, 6))


def cmd_bag(args):
    ns = "/" + args.namespace.strip("/") if args.namespace.strip("/") else ""
    data = read_bag(args.bag, ns, args.sensor)
    vel = data["velocity"]
    t = np.array([m.header.stamp.to_sec() for m in vel])
    v = np.array([m.vector.z for m in vel])
    unit, scale = QUANTITY_UNITS["velocity"]
    base = os.path.basename(args.bag)
    written = []

    comparisons = [c for c in data["comparison"]
                   if c.sensor == args.sensor and not getattr(c, "discarded", False)]
    modes = list(data["modes"][-1].frequencies) if data["modes"] else []

    # Figure 13-like: the whole velocity stream with the passage events.
    fig, ax = plt.subplots(figsize=(11, 4.8))
    ax.plot(t, v * scale, color="tab:blue", lw=0.8, label="%s velocity" % args.sensor)
    seen = set()
    for e in data["events"]:
        te = e.header.stamp.to_sec()
        name = EVENT_NAMES.get(e.event, str(e.event))
        ax.axvline(te, color=EVENT_COLORS.get(e.event, "k"), ls="--", lw=1.0,
                   label=name if name not in seen else None)
        seen.add(name)
        ax.annotate("%s #%d" % (name, e.passage_id), xy=(te, 1.0),
                    xycoords=("data", "axes fraction"), xytext=(3, -4),
                    textcoords="offset points", rotation=90, va="top", fontsize=7,
                    bbox=dict(fc="white", ec="none", alpha=0.75, pad=1.0))
    for k, c in enumerate(comparisons):
        ax.axvspan(c.window_start.to_sec(), c.window_end.to_sec(), color="tab:orange",
                   alpha=0.12, label="analysed free-decay window" if k == 0 else None)
    ax.set_xlabel("simulated time (s)")
    ax.set_ylabel("velocity (%s)" % unit)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_title("%s: %s/sensors/%s/velocity with passage events" % (base, ns, args.sensor),
                 fontsize=10)
    fig.tight_layout()
    path = os.path.join(args.out_dir, "figure13_velocity_passages.png")
    save(fig, path)
    written.append(path)

    # Figure 14: the analysed windows, raw and filtered.
    groups = {}
    for kind in ("highpass", "lowpass"):
        for m in data[kind]:
            if m.sensor != args.sensor:
                continue
            groups.setdefault(window_key(m.passage_id, m.header.stamp.to_sec()), {})[kind] = m
    spectra = {window_key(s.passage_id, s.window_start.to_sec()): s
               for s in data["spectrum"] if s.sensor == args.sensor}
    comp_by_key = {window_key(c.passage_id, c.window_start.to_sec()): c for c in comparisons}
    keys = sorted(set(groups) | set(spectra), key=lambda k: (k[1], k[0]))
    names = {}
    for k in keys:
        n = "passage%d" % k[0]
        names[k] = n if sum(1 for j in keys if j[0] == k[0]) == 1 else "%s_%.1fs" % (n, k[1])
    if not keys:
        sys.stderr.write("%s: note: bag '%s' has no analysis windows for sensor '%s'; only the "
                         "velocity figure was written\n" % (PROG, args.bag, args.sensor))
    for k in keys:
        g = groups.get(k, {})
        comp = comp_by_key.get(k)
        if g:
            fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
            any_msg = g.get("highpass") or g.get("lowpass")
            t0 = any_msg.header.stamp.to_sec()
            t1 = t0 + (len(any_msg.samples) - 1) / any_msg.sample_rate
            sel = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
            axes[0].plot(t[sel], v[sel] * scale, color="tab:blue", lw=0.9)
            for ax, kind, color in ((axes[1], "highpass", "tab:green"),
                                    (axes[2], "lowpass", "tab:orange")):
                m = g.get(kind)
                if m is None:
                    ax.text(0.5, 0.5, "no %s window in the bag" % kind, transform=ax.transAxes,
                            ha="center")
                    continue
                tt = m.header.stamp.to_sec() + np.arange(len(m.samples)) / m.sample_rate
                ax.plot(tt, np.asarray(m.samples) * scale, color=color, lw=0.9)
                ax.set_title("%s/analysis/%s: %s" % (ns, kind, m.quantity), loc="left",
                             fontsize=9)
            axes[0].set_title("%s/sensors/%s/velocity (as recorded)" % (ns, args.sensor),
                              loc="left", fontsize=9)
            for ax in axes:
                ax.set_ylabel("velocity (%s)" % unit)
                ax.grid(True, alpha=0.3)
            axes[2].set_xlabel("simulated time (s)")
            fig.suptitle("%s: %s, passage %d, free-decay window %.2f-%.2f s"
                         % (base, args.sensor, k[0], t0, t1), fontsize=10)
            fig.tight_layout()
            path = os.path.join(args.out_dir, "figure14_free_decay_%s.png" % names[k])
            save(fig, path)
            written.append(path)
        s = spectra.get(k)
        if s is not None:
            freq = np.asarray(s.frequencies)
            amp = np.asarray(s.amplitudes)
            fmax = args.max_frequency if args.max_frequency else (freq[-1] if freq.size else 1.0)
            show = freq <= fmax
            fig, ax = plt.subplots(figsize=(8, 5))
            ax.plot(freq[show], amp[show] * scale, color="tab:blue", lw=1.2,
                    label="FFT of the band-passed window")
            draw_modes(ax, modes, fmax)
            if comp is not None:
                for i, fi in enumerate(comp.identified_frequencies):
                    if fi > fmax or freq.size == 0:
                        continue
                    ai = float(np.interp(fi, freq, amp))
                    ax.plot([fi], [ai * scale], "v", color="k", ms=7,
                            label="identified frequencies" if i == 0 else None)
                    ax.annotate("%.4f Hz" % fi, xy=(fi, ai * scale), xytext=(6, 4),
                                textcoords="offset points", fontsize=8)
            ax.set_xlim(0.0, fmax)
            ax.set_xlabel("frequency (Hz)")
            ax.set_ylabel("amplitude (%s)" % unit)
            ax.grid(True, alpha=0.3)
            ax.legend(loc="best", fontsize=8)
            title = "%s: %s, passage %d, window %.2f-%.2f s" % (
                base, args.sensor, k[0], s.window_start.to_sec(), s.window_end.to_sec())
            if comp is not None:
                title += "\n" + "\n".join(textwrap.wrap(comp.verdict, 90))
            ax.set_title(title, fontsize=9)
            fig.tight_layout()
            path = os.path.join(args.out_dir, "figure15_spectrum_%s.png" % names[k])
            save(fig, path)
            written.append(path)
    return written


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------


def positive_float(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a number" % text)
    if not (v > 0.0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError("%s must be a positive number" % text)
    return v


def finite_float(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a number" % text)
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError("%s must be finite" % text)
    return v


def build_parser():
    p = argparse.ArgumentParser(
        prog=PROG,
        description="Figures of vbi_monitor results after Dong et al. (2023): verification "
                    "against the first-mode solution (Figures 3, 5), passage and free decay with "
                    "filtered signals (Figures 13, 14), amplitude spectrum with the model's "
                    "eigenfrequencies (Figure 15), and the same from a recorded bag. Prints the "
                    "PNG paths written; bad input exits with status 2.",
        epilog="Run with Debian's python: /usr/bin/python3 scripts/plot_results.py ... "
               "See docs/plots.md.")
    sub = p.add_subparsers(dest="command", metavar="SUBCOMMAND")
    sub.required = True

    v = sub.add_parser(
        "verification", help="simulation vs first-mode analytical solution (Figures 3, 5)",
        description="Midpoint displacement and velocity from a vbi_simulate CSV (solid) against "
                    "the first-mode approximation of the simply supported beam (dashed), "
                    "computed here by RK4 for the scenario's beam and vehicles (moving force, "
                    "moving mass, sprung mass, rigid bar / suspended car; rigid or elastic "
                    "suspensions). The velocity jump of a wheel entering or leaving the deflected "
                    "beam is applied as an impulse conserving momentum.")
    v.add_argument("csv", metavar="CSV", help="output of vbi_simulate SCENARIO --output CSV")
    v.add_argument("--scenario", required=True, metavar="YAML",
                   help="the scenario file the CSV was computed from")
    v.add_argument("--sensor", metavar="NAME",
                   help="sensor to compare (default: the scenario's sensor nearest midspan)")
    v.add_argument("--reference-modes", dest="modes", type=int, default=1, metavar="N",
                   help="number of sine modes in the reference (default 1: the paper's "
                        "first-mode approximation)")
    v.add_argument("--rk4-step", type=positive_float, metavar="S",
                   help="largest RK4 step in s (default min(dt/4, 0.02/omega_N))")
    v.add_argument("--out", required=True, metavar="PNG", help="figure to write")
    v.set_defaults(func=cmd_verification)

    a = sub.add_parser(
        "passage", help="time history with high-/low-pass filtered signals (Figures 13, 14)",
        description="A sensor's velocity with its zero-phase Butterworth high-pass and low-pass "
                    "filtered versions (scipy butter(output='sos') + sosfiltfilt over the whole "
                    "record, unless --separate), in two columns: during the passage (t < t_split) "
                    "and free decay (t >= t_split). t_split is --t-split, or with --scenario "
                    "the time the train's last wheel passes the end of the rail line; one of "
                    "the two is required. Simulate a free decay with vbi_simulate --duration S "
                    "or the scenario's time.free_decay.")
    a.add_argument("csv", metavar="CSV", help="output of vbi_simulate --output")
    a.add_argument("--sensor", metavar="NAME", help="sensor name (default: the first in the CSV)")
    a.add_argument("--quantity", choices=("velocity", "acceleration"), default="velocity",
                   help="signal to plot (default velocity, as in the paper)")
    a.add_argument("--highpass", type=positive_float, default=0.5, metavar="HZ",
                   help="high-pass cut-off in Hz (default 0.5)")
    a.add_argument("--lowpass", type=positive_float, default=20.0, metavar="HZ",
                   help="low-pass cut-off in Hz (default 20)")
    a.add_argument("--order", type=int, default=4, metavar="N",
                   help="Butterworth order of each filter, 1..16 (default 4)")
    a.add_argument("--t-split", type=finite_float, metavar="S",
                   help="time in s separating the passage from the free decay (or give --scenario)")
    a.add_argument("--scenario", metavar="YAML",
                   help="scenario file: t_split = when the last wheel leaves the rail line")
    a.add_argument("--separate", action="store_true",
                   help="filter each part on its own (like the analysis node filters its window)")
    a.add_argument("--out", required=True, metavar="PNG", help="figure to write")
    a.set_defaults(func=cmd_passage)

    s = sub.add_parser(
        "spectrum", help="amplitude spectrum with model eigenfrequencies (Figure 15)",
        description="Single-sided amplitude spectrum of a window of a sensor's velocity: mean "
                    "removed, Hann window, FFT zero-padded to the next power of two >= "
                    "pad-factor x window length, scaled so a sinusoid of amplitude A peaks near "
                    "A (as src/core/signal/spectrum.cpp). The model's eigenfrequencies (--modes, or "
                    "--scenario which runs vbi_simulate --modes) are drawn as dashed lines; the "
                    "dominant peak is marked, its frequency refined by a parabola on log "
                    "amplitudes.")
    s.add_argument("csv", metavar="CSV", help="output of vbi_simulate --output")
    s.add_argument("--sensor", metavar="NAME", help="sensor name (default: the first in the CSV)")
    s.add_argument("--quantity", choices=("velocity", "acceleration"), default="velocity",
                   help="signal to analyse (default velocity)")
    s.add_argument("--start", type=finite_float, required=True, metavar="S",
                   help="window start in s")
    s.add_argument("--duration", type=positive_float, required=True, metavar="S",
                   help="window length in s")
    g = s.add_mutually_exclusive_group()
    g.add_argument("--modes", metavar="F1,F2,...", help="model eigenfrequencies in Hz")
    g.add_argument("--scenario", metavar="YAML",
                   help="get the eigenfrequencies from vbi_simulate YAML --modes")
    s.add_argument("--simulator", default=DEFAULT_SIMULATOR, metavar="PATH",
                   help="vbi_simulate executable (default: %(default)s)")
    s.add_argument("--max-frequency", type=positive_float, metavar="HZ",
                   help="upper end of the plot and the peak search (default 30 Hz or Nyquist)")
    s.add_argument("--min-frequency", type=finite_float, default=0.3, metavar="HZ",
                   help="lower end of the peak search (default 0.3 Hz)")
    s.add_argument("--pad-factor", type=int, default=4, metavar="N",
                   help="zero padding: FFT length >= N x window length (default 4)")
    s.add_argument("--log", action="store_true", help="logarithmic amplitude axis")
    s.add_argument("--out", required=True, metavar="PNG", help="figure to write")
    s.set_defaults(func=cmd_spectrum)

    b = sub.add_parser(
        "bag", help="figures from a bag recorded by the monitoring launch files",
        description="From a bag recorded with record:=true: figure13_velocity_passages.png (the "
                    "sensor's velocity stream with the passage events and the analysed window), "
                    "and per analysed window figure14_free_decay_passage<ID>.png (recorded, "
                    "high-pass and low-pass filtered window) and figure15_spectrum_passage<ID>"
                    ".png (spectrum with the model's eigenfrequencies, the identified "
                    "frequencies and the comparison verdict). Needs the rosbag python module.")
    b.add_argument("bag", metavar="BAG", help="recorded bag file")
    b.add_argument("--out-dir", required=True, metavar="DIR", help="folder for the PNG files")
    b.add_argument("--namespace", default="/bridge", metavar="NS",
                   help="namespace of the bridge's topics (default /bridge)")
    b.add_argument("--sensor", default="midspan", metavar="NAME",
                   help="sensor name (default midspan)")
    b.add_argument("--max-frequency", type=positive_float, metavar="HZ",
                   help="upper end of the spectrum plot (default: the whole published spectrum)")
    b.set_defaults(func=cmd_bag)
    return p


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        args.func(args)
    except InputError as e:
        sys.stderr.write("%s: error: %s\n" % (PROG, e))
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
