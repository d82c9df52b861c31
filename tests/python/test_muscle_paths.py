"""Muscle path geometry of exo_cosim.osim (the exo-osim crate) against live OpenSim 4.6.

For Rajagopal2016, gait2392_thelen2003muscle and gait10dof18musc: every muscle's path length
(``GeometryPath.getLength``), lengthening speed (``getLengtheningSpeed``) and moment arm about
every coordinate it spans (``Muscle.computeMomentArm``), along the model's shipped gait motion
and on 1,000 seeded random poses across each coordinate's range (random speeds as well).
Tolerances: 1e-6 m, 1e-6 m/s, 1e-5 m. Lengths and speeds are checked on every frame and all
1,000 random poses; moment arms (OpenSim's MomentArmSolver costs about 0.3 ms per muscle and
coordinate here, 700 pairs for Rajagopal) on every GAIT_ARM_STRIDE-th frame of the motion and
the first MOMENT_ARM_POSES random poses, about every coordinate where exo_cosim's moment arm
is non-zero at any pose of the set (elsewhere it is exactly 0: the muscle does not span the
coordinate).
"""
import math
import pathlib
import time

import numpy as np
import opensim
import pytest

from exo_cosim.osim import Model

OSIM = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data" / "osim"
MODELS = {
    "rajagopal": ("Rajagopal2016.osim", "subject01_walk1_ik_for_rajagopal.mot"),
    "gait2392": ("gait2392_thelen2003muscle.osim", "subject01_walk1_ik.mot"),
    "gait10dof": ("gait10dof18musc.osim", "subject01_walk_IK_gait10dof.mot"),
}
RANDOM_POSES = 1000
MOMENT_ARM_POSES = 20
GAIT_ARM_STRIDE = 10
TOL_LENGTH, TOL_SPEED, TOL_ARM = 1e-6, 1e-6, 1e-5


class OpenSimPaths:
    """The same quantities from OpenSim, every coordinate unlocked (so that any value can be
    set; the moment-arm solver unlocks the coordinate of interest itself)."""

    def __init__(self, path):
        self.model = opensim.Model(str(path))
        cs = self.model.getCoordinateSet()
        for i in range(cs.getSize()):
            cs.get(i).set_locked(False)
        self.state = self.model.initSystem()
        cs = self.model.getCoordinateSet()
        self.coords = {cs.get(i).getName(): cs.get(i) for i in range(cs.getSize())}
        ms = self.model.getMuscles()
        self.muscles = {ms.get(i).getName(): ms.get(i) for i in range(ms.getSize())}

    def set(self, q, qd):
        for name, c in self.coords.items():
            c.setValue(self.state, q[name], False)
            c.setSpeedValue(self.state, qd[name])
        self.model.realizeVelocity(self.state)

    def lengths_speeds(self, muscles):
        return (np.array([self.muscles[m].getLength(self.state) for m in muscles]),
                np.array([self.muscles[m].getLengtheningSpeed(self.state) for m in muscles]))

    def moment_arm(self, muscle, coord):
        return self.muscles[muscle].computeMomentArm(self.state, self.coords[coord])


def motion(path, ours, osim):
    """The .mot's frames as (q, qd) in rad and m (degrees converted for every coordinate that
    is not a translation), speeds by central differences; coordinates the file lacks (and
    the coupled ones) left to exo_cosim's defaults and couplers."""
    lines = path.read_text().splitlines()
    end = next(i for i, l in enumerate(lines) if l.strip().lower() == "endheader")
    in_degrees = any(l.strip().lower() == "indegrees=yes" for l in lines[:end])
    header = lines[end + 1].split()
    data = np.array([[float(x) for x in l.split()] for l in lines[end + 2:] if l.strip()])
    t = data[:, 0]
    q, qd = {}, {}
    for name in ours.coordinate_names():
        if name in header and not name.endswith("_beta"):
            x = data[:, header.index(name)]
            translation = osim.coords[name].getMotionType() == opensim.Coordinate.Translational
            q[name] = np.radians(x) if in_degrees and not translation else x
            qd[name] = np.gradient(q[name], t)
    return [({n: float(v[k]) for n, v in q.items()}, {n: float(v[k]) for n, v in qd.items()})
            for k in range(len(t))]


def random_poses(ours, n, seed):
    """n poses uniform in every independent coordinate's range, speeds uniform in ±2 (rad/s
    or m/s); coupled coordinates follow their independent ones."""
    rng = np.random.default_rng(seed)
    ranges = ours.coordinate_ranges()
    free = [c for c in ours.coordinate_names() if not c.endswith("_beta")]
    poses = []
    for _ in range(n):
        q = {c: float(rng.uniform(*ranges[c])) for c in free}
        qd = {c: float(rng.uniform(-2.0, 2.0)) for c in free}
        poses.append((q, qd))
    return poses


def full_state(ours, q, qd):
    """Every coordinate's value and speed as exo_cosim completes them (defaults, couplers)."""
    qv, qdv = ours._native.state(q, qd)
    names = ours.coordinate_names()
    return dict(zip(names, qv)), dict(zip(names, qdv))


def spanned(ours, poses):
    """The (muscle, coordinate) pairs with a non-zero moment arm at any of the poses."""
    nz = np.zeros((len(ours.muscle_names()), len(ours.coordinate_names())), dtype=bool)
    for q, _ in poses:
        nz |= ours.moment_arms(q) != 0.0
    return [tuple(ix) for ix in np.argwhere(nz)]


def compare(name, ours, osim, poses, arm_every, arm_poses):
    muscles = ours.muscle_names()
    coords = ours.coordinate_names()
    worst = {"length": (0.0, ""), "speed": (0.0, ""), "arm": (0.0, "")}
    seconds = {"ours": 0.0, "opensim": 0.0}

    def note(kind, err, where):
        if err > worst[kind][0]:
            worst[kind] = (err, where)

    pairs = spanned(ours, poses)
    for k, (q, qd) in enumerate(poses):
        fq, fqd = full_state(ours, q, qd)
        t0 = time.perf_counter()
        osim.set(fq, fqd)
        ol, os_ = osim.lengths_speeds(muscles)
        t1 = time.perf_counter()
        length, speed, arms = ours.evaluate(fq, fqd)
        seconds["opensim"] += t1 - t0
        seconds["ours"] += time.perf_counter() - t1
        e = np.abs(length - ol)
        note("length", e.max(), f"{muscles[e.argmax()]} pose {k}")
        e = np.abs(speed - os_)
        note("speed", e.max(), f"{muscles[e.argmax()]} pose {k}")
        if k % arm_every == 0 and k // arm_every < arm_poses:
            for m, c in pairs:
                err = abs(arms[m, c] - osim.moment_arm(muscles[m], coords[c]))
                note("arm", err, f"{muscles[m]} about {coords[c]} pose {k}")
    n = len(poses)
    print(f"{name}: per pose, OpenSim's lengths and speeds {1e6 * seconds['opensim'] / n:.0f} µs, "
          f"exo_cosim's lengths, speeds and moment arms {1e6 * seconds['ours'] / n:.0f} µs "
          f"(through Python)")
    return worst, len(pairs)


@pytest.fixture(scope="module", params=list(MODELS))
def model_pair(request):
    osim_file, mot = MODELS[request.param]
    ours = Model(OSIM / osim_file)
    return request.param, ours, OpenSimPaths(OSIM / osim_file), OSIM / mot


def test_muscles_are_the_models(model_pair):
    name, ours, osim, _ = model_pair
    assert sorted(ours.muscle_names()) == sorted(osim.muscles), name
    assert ours.coordinate_names() == sorted(ours.coordinate_names(), key=ours.coordinate_names().index)
    assert set(ours.coordinate_names()) == set(osim.coords)
    assert ours.skipped() == []


def check(name, label, worst, pairs, n, n_arm, seconds):
    print(f"{name} {label}: {n} poses ({n_arm} with moment arms, {pairs} muscle-coordinate pairs), "
          f"max error length {worst['length'][0]:.2e} m ({worst['length'][1]}), "
          f"speed {worst['speed'][0]:.2e} m/s ({worst['speed'][1]}), "
          f"moment arm {worst['arm'][0]:.2e} m ({worst['arm'][1]}); {seconds:.1f} s")
    assert worst["length"][0] <= TOL_LENGTH, worst["length"]
    assert worst["speed"][0] <= TOL_SPEED, worst["speed"]
    assert worst["arm"][0] <= TOL_ARM, worst["arm"]


def test_paths_match_opensim_along_the_gait_motion(model_pair):
    name, ours, osim, mot = model_pair
    frames = motion(mot, ours, osim)
    t0 = time.perf_counter()
    worst, pairs = compare(name, ours, osim, frames, GAIT_ARM_STRIDE, len(frames))
    n_arm = len(range(0, len(frames), GAIT_ARM_STRIDE))
    check(name, "gait motion", worst, pairs, len(frames), n_arm, time.perf_counter() - t0)


def test_paths_match_opensim_on_random_poses(model_pair):
    name, ours, osim, _ = model_pair
    poses = random_poses(ours, RANDOM_POSES, seed=22)
    t0 = time.perf_counter()
    worst, pairs = compare(name, ours, osim, poses, 1, MOMENT_ARM_POSES)
    check(name, "random poses", worst, pairs, len(poses), MOMENT_ARM_POSES,
          time.perf_counter() - t0)


def test_unknown_coordinate_is_refused_by_name():
    ours = Model(OSIM / MODELS["gait10dof"][0])
    with pytest.raises(ValueError, match="no_such_coordinate"):
        ours.path_lengths({"no_such_coordinate": 0.1})
    with pytest.raises(ValueError, match="not a finite number"):
        ours.path_lengths({"hip_flexion_r": math.nan})
