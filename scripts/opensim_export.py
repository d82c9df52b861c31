"""A cosim-master result CSV as OpenSim files, against the model the human FMU loaded.

    .venv/bin/python scripts/opensim_export.py results.csv --out DIR [--model model.osim]

writes into DIR (NAME defaults to the CSV's stem):

- NAME.mot — every coordinate of the model in CoordinateSet order: the six mapped ones from the
  human FMU's inputs (model coordinate = sign_<j> * human.q_<j>), coordinates coupled to them by
  a CoordinateCouplerConstraint (Rajagopal's knee_angle_<s>_beta) from their coupler function,
  every other coordinate at its default value. `inDegrees=yes`: rotational coordinates in
  degrees, translational and coupled ones in their own units (metres, radians), as OpenSim
  reads them.
- NAME_speeds.sto, NAME_accelerations.sto — the same coordinates' speeds and accelerations
  (human.qd_<j>, human.qdd_<j>; coupled ones by the chain rule), same convention.
- NAME_tau_int.sto — the human FMU's tau_int_<j> as generalized forces, `<coordinate>_moment`
  (`_force` for a translational coordinate), in N·m, converted by sign_<j>; every other
  human.tau_<kind>_<j> output recorded in the CSV (e.g. tau_cns) goes to NAME_tau_<kind>.sto.
  For a coordinate with a coupled one (the knee), the moment includes the coupled coordinate's
  share by virtual work, as the human FMU computes it.
- NAME_grf.mot and NAME_external_loads.xml — the exoskeleton's ground reaction force on each
  foot as an OpenSim ExternalLoads on the body the ankle coordinate moves, force and point
  expressed in ground. Approximations (the exo reports only the vertical force per foot and the
  heel/toe switches): no horizontal force and no free torque; the point of application is the
  bottom of the exo's heel contact sphere when only the heel switch is on, of the toe sphere
  when only the toe is on, midway between them otherwise; it is placed on the model's foot
  relative to the model's ankle joint centre, with the foot's axes as at q = 0, and moved to
  ground by the model's own kinematics (pelvis at its default pose, as in the .mot).
- the model file itself, so that the folder opens in OpenSim's viewer as it is; without its
  geometry references (the `Mesh` elements naming .vtp files, which the repository does not
  carry, so OpenSim would warn "Couldn't find file" for each), unless --keep-geometry: OpenSim's
  GUI then looks the meshes up in its own Geometry folder.

The model: `--model`, else the run's `human.model_file` column (empty = the built-in model,
shipped as fmu-human/resources/builtin_75kg_175cm.osim; a relative path is looked up in
fmu-human/resources/ like the FMU's resources folder). Joint mapping and signs: the run's
`human.coord_<j>` and `human.sign_<j>` columns, else the human FMU's defaults. The exo's
geometry: its `exo.<parameter>` columns, else the exo FMU's defaults. RECORD lists the
`--record` patterns a run needs.
"""
import argparse
import csv
import math
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from study import JOINTS, ROOT  # noqa: E402

BUILTIN = ROOT / "fmu-human" / "resources" / "builtin_75kg_175cm.osim"
BUILTIN_SIZE = {"body_mass": 75.0, "body_height": 1.75}
EXO_GEOMETRY = ["heel_offset", "toe_offset", "ankle_height", "contact_radius"]
# What cosim-master must record for a full export (`--record` patterns).
RECORD = ["human.q_*", "human.qd_*", "human.qdd_*", "human.tau_*", "human.model_file",
          "human.coord_*", "human.sign_*", "human.body_*", "exo.grf_*", "exo.heel_*",
          "exo.toe_*"] + [f"exo.{p}" for p in EXO_GEOMETRY]


class ExportError(Exception):
    """Bad input to the export: names the file and the column, coordinate or parameter."""


# ---------------------------------------------------------------- the run's results

class Results:
    """A cosim-master CSV: numeric columns as arrays, the rest (String parameters) as text."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        with open(self.path, newline="") as f:
            rows = list(csv.reader(f))
        if not rows or not rows[0] or rows[0][0] != "time":
            raise ExportError(f"{self.path}: not a cosim-master results file (no 'time' column)")
        if len(rows) < 2:
            raise ExportError(f"{self.path}: no rows of results")
        self.names = rows[0]
        self.text = {n: rows[1][i] for i, n in enumerate(self.names)}
        self.num = {}
        for i, n in enumerate(self.names):
            try:
                self.num[n] = np.array([float(r[i]) for r in rows[1:]])
            except (ValueError, IndexError):
                pass
        self.time = self.num["time"]
        self.defaulted = []  # parameters not recorded, taken at the FMU's default

    def has(self, name):
        return name in self.num

    def column(self, name, why):
        if name not in self.num:
            raise ExportError(f"{self.path}: no column '{name}' ({why}); record it with "
                              f"cosim-master run ... --record '{name}'")
        return self.num[name]


def fmu_defaults(crate):
    """Start values of a model's parameters from its committed modelDescription.xml."""
    root = ET.parse(ROOT / crate / "modelDescription.xml").getroot()
    out = {}
    for sv in root.iter("ScalarVariable"):
        for typed in sv:
            if typed.get("start") is not None:
                out[sv.get("name")] = typed.get("start")
    return out


def parameter(res, comp, crate, name, kind=float):
    """A parameter as the run recorded it, else the FMU's default (with a warning)."""
    col = f"{comp}.{name}"
    if col in res.text:
        return kind(res.text[col])
    value = fmu_defaults(crate)[name]
    res.defaulted.append(f"{col}={value}")
    return kind(value)


def resolve_model(res, model, human="human"):
    """The .osim the human FMU loaded (see the module documentation)."""
    if model:
        path = pathlib.Path(model)
        if not path.exists():
            raise ExportError(f"--model {path}: no such file")
        return path
    col = f"{human}.model_file"
    if col not in res.text:
        raise ExportError(f"{res.path}: no column '{col}': pass --model, or record the human "
                          f"FMU's model with --record '{col}'")
    text = res.text[col]
    if text == "":
        for name, want in BUILTIN_SIZE.items():
            got = float(res.text.get(f"{human}.{name}", want))
            if got != want:
                raise ExportError(f"{res.path}: the run used the built-in model with {name} = "
                                  f"{got:g} (the shipped {BUILTIN.name} has {want:g}): pass "
                                  "--model with that model's .osim")
        return BUILTIN
    path = pathlib.Path(text)
    if not path.is_absolute():
        path = ROOT / "fmu-human" / "resources" / path
    if not path.exists():
        raise ExportError(f"{res.path}: {col} = '{text}' names no file ({path}); pass --model")
    return path


# ---------------------------------------------------------------- the model

class HumanModel:
    """The OpenSim model's coordinates, couplers and feet, as the export needs them."""

    def __init__(self, path):
        import opensim
        opensim.Logger.setLevelString("error")
        self.osim = opensim
        self.path = pathlib.Path(path)
        try:
            self.model = opensim.Model(str(self.path))
        except RuntimeError as e:
            raise ExportError(f"{self.path}: OpenSim cannot load the model: {e}") from e
        self.model.updForceSet().clearAndDestroy()  # kinematics only: no muscle paths to realize
        self.state = self.model.initSystem()
        cs = self.model.getCoordinateSet()
        self.coords = [cs.get(i) for i in range(cs.getSize())]
        self.names = [c.getName() for c in self.coords]
        self.by_name = dict(zip(self.names, self.coords))
        rot = opensim.Coordinate.Rotational
        self.rotational = {c.getName(): c.getMotionType() == rot for c in self.coords}
        self.translational = {c.getName(): c.getMotionType() == opensim.Coordinate.Translational
                              for c in self.coords}
        self.couplers = []
        cons = self.model.getConstraintSet()
        for i in range(cons.getSize()):
            cc = opensim.CoordinateCouplerConstraint.safeDownCast(cons.get(i))
            if cc is None or not cc.get_isEnforced():
                continue
            ind = cc.getIndependentCoordinateNames()
            if ind.getSize() != 1:
                continue  # the human FMU refuses these; nothing maps them here either
            scale = opensim.PropertyHelper.getValueDouble(cc.getPropertyByName("scale_factor"))
            self.couplers.append((cc.getDependentCoordinateName(), ind.get(0),
                                  cc.getFunction(), scale))

    def check(self, coords, source):
        """Every joint's coordinate must be in the model; remembers them as the mapped ones."""
        for j, name in zip(JOINTS, coords):
            if name not in self.by_name:
                raise ExportError(
                    f"{self.path}: the model has no coordinate '{name}' (coord_{j} of {source}); "
                    f"its coordinates are {', '.join(self.names)}")
        self.mapped = list(coords)

    def function(self, fn, x, order):
        arg = self.osim.Vector(1, float(x))
        if order == 0:
            return fn.calcValue(arg)
        d = self.osim.StdVectorInt()
        for _ in range(order):
            d.push_back(0)
        return fn.calcDerivative(d, arg)

    def kinematics(self, mapped):
        """{coordinate: (value, speed, acceleration) arrays} for every coordinate, from
        mapped = {coordinate: (q, qd, qdd)} in model units."""
        n = len(next(iter(mapped.values()))[0])
        out = {}
        for c in self.coords:
            name = c.getName()
            out[name] = mapped.get(name) or (np.full(n, c.getDefaultValue()), np.zeros(n),
                                             np.zeros(n))
        for dep, ind, fn, scale in self.couplers:
            x, xd, xdd = out[ind]
            f = np.array([[scale * self.function(fn, v, k) for k in range(3)] for v in x])
            out[dep] = (f[:, 0], f[:, 1] * xd, f[:, 2] * xd * xd + f[:, 1] * xdd)
        return out

    def foot(self, ankle_coord):
        """The body the ankle coordinate moves and the ankle joint centre in it."""
        joint = self.by_name[ankle_coord].getJoint()
        frame = joint.getChildFrame()
        body = frame.findBaseFrame()
        p = frame.findTransformInBaseFrame().p()
        return body, np.array([p.get(i) for i in range(3)])


# ---------------------------------------------------------------- OpenSim's file formats

def write_table(path, title, time, columns, in_degrees):
    """An OpenSim Storage file (.mot / .sto, version 1): header, tab-separated columns.
    Values in shortest round-trip form, so that nothing is lost on the way."""
    names = list(columns)
    lines = [title, "version=1", f"nRows={len(time)}", f"nColumns={len(names) + 1}",
             f"inDegrees={'yes' if in_degrees else 'no'}", "endheader",
             "\t".join(["time"] + names)]
    data = [time] + [np.asarray(columns[n], dtype=float) for n in names]
    for row in zip(*data):
        lines.append("\t".join(repr(float(v)) for v in row))
    path.write_text("\n".join(lines) + "\n")
    return path


def in_file_units(model, kin, which):
    """One of value/speed/acceleration of every coordinate as inDegrees=yes writes it:
    rotational coordinates in degrees, the others as they are."""
    return {name: np.degrees(kin[name][which]) if model.rotational[name] else kin[name][which]
            for name in model.names}


def joint_map(res, human):
    coords = [parameter(res, human, "fmu-human", f"coord_{j}", str) for j in JOINTS]
    signs = [parameter(res, human, "fmu-human", f"sign_{j}", float) for j in JOINTS]
    return coords, signs


def mapped_kinematics(res, human, coords, signs):
    why = "the human FMU's coordinates"
    out = {}
    for j, name, s in zip(JOINTS, coords, signs):
        out[name] = tuple(s * res.column(f"{human}.{p}_{j}", why) for p in ("q", "qd", "qdd"))
    return out


def generalized_forces(res, human, model, coords, signs):
    """{kind: {column: values}} for every human.tau_<kind>_<j> output in the CSV."""
    kinds = sorted({n[len(human) + 5:-len(j) - 1] for n in res.num for j in JOINTS
                    if n.startswith(f"{human}.tau_") and n.endswith("_" + j)})
    out = {}
    for kind in kinds:
        cols = {}
        for j, name, s in zip(JOINTS, coords, signs):
            suffix = "_force" if model.translational[name] else "_moment"
            cols[name + suffix] = s * res.column(f"{human}.tau_{kind}_{j}", f"tau_{kind}")
        out[kind] = cols
    return out


# ---------------------------------------------------------------- ground reaction forces

def exo_contact_points(res, exo, human, side):
    """Per frame, the point of application in the exo's foot frame (x anterior, y up, from
    the ankle axis; the foot's angle from the joint angles the human FMU received): the bottom
    of the heel or toe contact sphere, midway when both or neither switch is on (the exo does
    not report how the force splits)."""
    g = {p: parameter(res, exo, "fmu-exo", p) for p in EXO_GEOMETRY}
    q = {j: res.column(f"{human}.q_{side}_{j}", "the human FMU's coordinates")
         for j in ("hip", "knee", "ankle")}
    heel = res.column(f"{exo}.heel_{side}", "the heel switch") > 0.5
    toe = res.column(f"{exo}.toe_{side}", "the toe switch") > 0.5
    phi = q["hip"] - q["knee"] + q["ankle"]  # the foot's angle about the lateral axis
    r = g["contact_radius"]
    down = np.column_stack([-np.sin(phi), -np.cos(phi)])  # ground's down in the foot frame
    centre_y = -g["ankle_height"] + r
    heel_p = np.array([-g["heel_offset"], centre_y]) + r * down
    toe_p = np.array([g["toe_offset"], centre_y]) + r * down
    w = np.where(heel & ~toe, 0.0, np.where(toe & ~heel, 1.0, 0.5))[:, None]
    return (1 - w) * heel_p + w * toe_p


def ground_points(model, kin, ankle_coord, local_xy):
    """The exo's contact points placed on the model's foot (its axes as in the pose q = 0 of
    the mapped coordinates) and moved to ground."""
    osim = model.osim
    body, ankle = model.foot(ankle_coord)
    s = model.state
    zero = np.zeros(1)
    at_zero = model.kinematics({c: (zero, zero, zero) for c in model.mapped})  # the exo's q = 0
    for name, c in model.by_name.items():
        c.setValue(s, at_zero[name][0][0], False)
        c.setSpeedValue(s, 0.0)
    model.model.realizePosition(s)
    ground = model.model.getGround()
    axes = [ground.expressVectorInAnotherFrame(s, osim.Vec3(*e), body)
            for e in ((1, 0, 0), (0, 1, 0))]
    axes = np.array([[a.get(i) for i in range(3)] for a in axes])  # ground x, y in the body
    points = ankle + local_xy @ axes
    varying = [model.by_name[n] for n in model.names if np.ptp(kin[n][0]) > 0]
    values = [kin[c.getName()][0] for c in varying]
    out = np.zeros((len(points), 3))
    for k, p in enumerate(points):
        for c, v in zip(varying, values):
            c.setValue(s, v[k], False)
        model.model.realizePosition(s)
        g = body.findStationLocationInGround(s, osim.Vec3(*p))
        out[k] = [g.get(0), g.get(1), g.get(2)]
    return body.getName(), out


def write_external_loads(model, res, exo, human, kin, coords, out, name):
    """NAME_grf.mot and NAME_external_loads.xml (see the module documentation)."""
    osim = model.osim
    columns, forces = {}, []
    for side, ankle in (("r", coords[2]), ("l", coords[5])):
        fy = res.column(f"{exo}.grf_{side}", "the exoskeleton's ground reaction force")
        body, p = ground_points(model, kin, ankle, exo_contact_points(res, exo, human, side))
        zero = np.zeros_like(fy)
        for axis, v in zip("xyz", (zero, fy, zero)):
            columns[f"{side}_ground_force_v{axis}"] = v
        for i, axis in enumerate("xyz"):
            columns[f"{side}_ground_force_p{axis}"] = p[:, i]
        for axis in "xyz":
            columns[f"{side}_ground_torque_{axis}"] = zero
        ef = osim.ExternalForce()
        ef.setName(f"{side}_foot_ground")
        ef.set_applied_to_body(body)
        ef.set_force_expressed_in_body("ground")
        ef.set_point_expressed_in_body("ground")
        ef.set_force_identifier(f"{side}_ground_force_v")
        ef.set_point_identifier(f"{side}_ground_force_p")
        ef.set_torque_identifier(f"{side}_ground_torque_")
        forces.append(ef)
    mot = write_table(out / f"{name}_grf.mot", f"{name} ground reaction forces", res.time,
                      columns, in_degrees=False)
    loads = osim.ExternalLoads()
    loads.setName(f"{name}_external_loads")
    for ef in forces:
        loads.cloneAndAppend(ef)
    loads.setDataFileName(mot.name)
    xml = out / f"{name}_external_loads.xml"
    loads.printToXML(str(xml))
    return mot, xml


# ---------------------------------------------------------------- the export

# A Mesh element (OpenSim 4.x attached geometry) with the line it stands on, and an OpenSim 3.x
# VisibleObject's list of geometry files.
MESH = re.compile(r"[ \t]*<Mesh\b[^>]*?(?:/>|>.*?</Mesh>)[ \t]*(?:\r?\n)?", re.DOTALL)
GEOMETRY_FILES = re.compile(r"(<geometry_files>).*?(</geometry_files>)", re.DOTALL)


def without_geometry(text):
    """The .osim text without its references to geometry files; nothing else changes."""
    return GEOMETRY_FILES.sub(r"\1 \2", MESH.sub("", text))


def copy_model(src, dst, keep_geometry):
    """The model beside the motion, as it is or without its geometry references."""
    if dst.resolve() == src.resolve():
        return dst
    text = src.read_text(encoding="utf-8")
    dst.write_text(text if keep_geometry else without_geometry(text), encoding="utf-8")
    return dst


def export(csv_path, out, model=None, name=None, human="human", exo="exo",
           keep_geometry=False):
    """Writes the OpenSim files of one run into out; returns {what: path}."""
    res = Results(csv_path)
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    name = name or res.path.stem
    coords, signs = joint_map(res, human)
    mapped = mapped_kinematics(res, human, coords, signs)
    osim_path = resolve_model(res, model, human)
    hm = HumanModel(osim_path)
    hm.check(coords, res.path.name)
    kin = hm.kinematics(mapped)
    files = {"model": copy_model(osim_path, out / osim_path.name, keep_geometry)}
    for what, k, suffix in (("motion", 0, ".mot"), ("speeds", 1, "_speeds.sto"),
                            ("accelerations", 2, "_accelerations.sto")):
        files[what] = write_table(out / f"{name}{suffix}", f"{name} {what}", res.time,
                                  in_file_units(hm, kin, k), in_degrees=True)
    for kind, cols in generalized_forces(res, human, hm, coords, signs).items():
        files[f"tau_{kind}"] = write_table(out / f"{name}_tau_{kind}.sto",
                                           f"{name} tau_{kind} generalized forces", res.time,
                                           cols, in_degrees=False)
    if res.has(f"{exo}.grf_r"):
        files["grf"], files["external_loads"] = write_external_loads(hm, res, exo, human, kin,
                                                                     coords, out, name)
    if res.defaulted:
        print(f"opensim_export: {res.path.name} does not record these parameters; the FMUs' "
              f"defaults were used: {' '.join(res.defaulted)}", file=sys.stderr)
    return files


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", help="cosim-master results file")
    ap.add_argument("--out", required=True, help="folder for the OpenSim files")
    ap.add_argument("--model", help=".osim the human FMU loaded (default: from the run)")
    ap.add_argument("--name", help="file name stem (default: the CSV's)")
    ap.add_argument("--human", default="human", help="the human FMU's component name")
    ap.add_argument("--exo", default="exo", help="the exoskeleton's component name")
    ap.add_argument("--keep-geometry", action="store_true",
                    help="keep the model's .vtp geometry references (for OpenSim's GUI, which "
                         "carries the meshes in its Geometry folder)")
    args = ap.parse_args(argv)
    return run_cli("opensim_export", lambda: export(args.csv, args.out, args.model, args.name,
                                                    args.human, args.exo, args.keep_geometry))


def run_cli(prog, produce):
    """Runs produce() (returning {what: path}), lists what it wrote; exit code 2 with the
    message on bad input."""
    try:
        files = produce()
    except ExportError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2
    for what, path in files.items():
        print(f"{what}: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
