#!/usr/bin/python3
"""End-to-end tests of `thicket sweep` (docs/sweeps.md), run as a user would run it.

  sweep_tests.py CASE --thicket BIN --source DIR --workdir DIR
"""
import os
import re
import shutil
import signal
import subprocess
import time

import case_runner
import h5py
import numpy as np
import yaml

BASE = """\
seed: 4
particles: {count: 100, diameters: [1.0, 1.4]}
volume_fraction: 0.3
flow: {shear_rate: 1.0, stokes_number: 0.1}
forces:
  contact: {stiffness: 1.0e4}
  drag: {}
run: {strain: 0.1}
observers:
  - {type: rheology, every: {strain: 0.02}}
"""

SWEEP = """\
base: base.yaml
output: points
grid:
  forces.contact.friction: [0.0, 0.5]
  volume_fraction: [0.2, 0.3]
set: {run.strain: 0.1}
"""


class Context:
    def __init__(self, thicket, source, workdir):
        self.thicket = thicket
        self.source = source
        self.workdir = workdir

    def path(self, *names):
        return os.path.join(self.workdir, *names)

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def run(self, *args, expect=0, launcher=()):
        result = subprocess.run([*launcher, self.thicket, *args], cwd=self.workdir, capture_output=True, text=True,
                                timeout=280)
        if expect is not None and result.returncode != expect:
            raise AssertionError(f"{' '.join(result.args)} exited {result.returncode}, expected {expect}\n"
                                 f"stdout:\n{result.stdout}\nstderr:\n{result.stderr}")
        return result

    def index(self):
        with open(self.path("points", "index.yaml")) as f:
            return yaml.safe_load(f)


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def statuses(ctx):
    return {p["name"]: p["status"] for p in ctx.index()["points"]}


def sweep_runs_resumes_and_redoes_half_written(ctx):
    """Four points, two at a time; each is exactly `thicket run base --set ...`; a second call runs
    nothing; a point whose file says it is not complete, is missing, or ran another scene (the
    sweep file was edited) is run again."""
    ctx.write("base.yaml", BASE)
    sweep = ctx.write("sweep.yaml", SWEEP)
    first = ctx.run("sweep", sweep, "--jobs", "2")
    print(first.stdout)
    index = ctx.index()
    check(index["keys"] == ["forces.contact.friction", "volume_fraction"], index["keys"])
    check(len(index["points"]) == 4, index)
    check(all(p["status"] == "complete" for p in index["points"]), index)
    # The grid in order, the last key fastest, and each point's file holds its own scene.
    expected = [(0.0, 0.2), (0.0, 0.3), (0.5, 0.2), (0.5, 0.3)]
    for point, (mu, phi) in zip(index["points"], expected):
        check(point["set"]["forces.contact.friction"] == mu and point["set"]["volume_fraction"] == phi, point)
        with h5py.File(ctx.path("points", point["output"]), "r") as f:
            scene = yaml.safe_load(f["scene"][()].decode())
        check(scene["forces"]["contact"]["friction"] == mu and scene["volume_fraction"] == phi, scene)
    # A point is the same run as `thicket run` with the same overrides (same seed, same bits).
    ctx.run("run", "base.yaml", "-o", "direct.h5", "--quiet", "--set", "forces.contact.friction=0.5",
            "--set", "volume_fraction=0.2", "--set", "run.strain=0.1")
    with h5py.File(ctx.path("direct.h5"), "r") as a, h5py.File(ctx.path("points", "point-0002.h5"), "r") as b:
        check(np.array_equal(a["final/position"][()], b["final/position"][()]), "point-0002 differs from thicket run")

    # The fits read the sweep's index directly: one row per complete point.
    fit = ctx.run("fit", "viscosity", "points/index.yaml", "--columns", "volume_fraction,rheology.eta_s")
    check(yaml.safe_load(fit.stdout)["rows"] == 4, fit.stdout)

    # Resume: nothing to do, nothing touched.
    stamps = {name: os.path.getmtime(ctx.path("points", f"{name}.h5")) for name in statuses(ctx)}
    second = ctx.run("sweep", sweep)
    check("4 already complete, 0 to run" in second.stdout, second.stdout)
    check(stamps == {name: os.path.getmtime(ctx.path("points", f"{name}.h5")) for name in stamps}, "a file was rewritten")

    # A file that does not say complete (a run killed mid-way leaves status "running") is redone,
    # and so is a missing one; the others are kept.
    with h5py.File(ctx.path("points", "point-0001.h5"), "a") as f:
        f.attrs["status"] = "running"
    os.remove(ctx.path("points", "point-0003.h5"))
    third = ctx.run("sweep", sweep, "--jobs", "2")
    check("2 already complete, 2 to run" in third.stdout, third.stdout)
    check(all(s == "complete" for s in statuses(ctx).values()), statuses(ctx))
    check(os.path.getmtime(ctx.path("points", "point-0000.h5")) == stamps["point-0000"], "a complete point was redone")

    # An edited sweep file: the point whose scene changed is stale and redone, the rest kept.
    edited = ctx.write("sweep.yaml", SWEEP.replace("volume_fraction: [0.2, 0.3]", "volume_fraction: [0.2, 0.25]"))
    listing = ctx.run("sweep", edited, "--check")
    fourth = ctx.run("sweep", edited)
    check("2 already complete, 2 to run" in fourth.stdout, fourth.stdout)
    with h5py.File(ctx.path("points", "point-0003.h5"), "r") as f:
        check(yaml.safe_load(f["scene"][()].decode())["volume_fraction"] == 0.25, "point-0003 was not rerun")
    check(os.path.getmtime(ctx.path("points", "point-0000.h5")) == stamps["point-0000"], "an unchanged point was redone")
    check("4 points" in listing.stdout, listing.stdout)


def sweep_killed_mid_point_is_resumed(ctx):
    """SIGKILL of the sweep and its running point: the next call redoes that point, never trusts it.
    The first call's points are far too long to finish (strain 1e4), so the kill always lands
    mid-point; the second call, with the strain cut to 0.1, must run both points."""
    ctx.write("base.yaml", BASE)
    long_sweep = SWEEP.replace("volume_fraction: [0.2, 0.3]", "volume_fraction: [0.3]")
    sweep = ctx.write("sweep.yaml", long_sweep.replace("set: {run.strain: 0.1}", "set: {run.strain: 10000}"))
    process = subprocess.Popen([ctx.thicket, "sweep", sweep], cwd=ctx.workdir, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, start_new_session=True)
    first = ctx.path("points", "point-0000.h5")
    deadline = time.time() + 60
    while not os.path.exists(first) and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)  # well into the run: the file holds its header and status
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    check(os.path.exists(first), "the first point never started")
    # The killed child lets go of its HDF5 file lock only once the kernel has reaped it.
    for _ in range(200):
        try:
            with h5py.File(first, "r") as f:
                status = f.attrs["status"]
            break
        except (BlockingIOError, OSError):
            time.sleep(0.05)
    else:
        raise AssertionError(f"{first} stayed locked 10 s after the kill")
    check(status == "running", f"the killed point says {status!r}")
    check(not os.path.exists(ctx.path("points", "point-0001.h5")), "the second point started with --jobs 1")
    ctx.write("sweep.yaml", long_sweep)
    result = ctx.run("sweep", sweep)
    check("0 already complete, 2 to run" in result.stdout, result.stdout)
    check(all(s == "complete" for s in statuses(ctx).values()), statuses(ctx))


def sweep_with_a_bad_point_runs_nothing(ctx):
    """A value of the grid the scene schema refuses stops the sweep before any point runs, and the
    message points at the value in the sweep file."""
    ctx.write("base.yaml", BASE)
    sweep = ctx.write("sweep.yaml", SWEEP.replace("[0.0, 0.5]", "[0.0, -1]"))
    result = ctx.run("sweep", sweep, expect=1)
    line = result.stderr.strip().splitlines()[-1]
    match = re.match(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<column>\d+): (?P<key>[^:]+): expected (?P<rest>.+)$", line)
    check(match is not None, result.stderr)
    check(match["file"].endswith("sweep.yaml") and match["line"] == "4" and match["column"] == "34", line)
    check(match["key"] == "grid.forces.contact.friction", line)
    check("point-0002" in line, line)
    check(not os.path.exists(ctx.path("points")), "points were written before the mistake was reported")


def sweep_point_the_physics_refuses_is_failed_with_its_message(ctx):
    """A point whose scene only the physics refuses (two spheres: a cube smaller than two of them,
    which the packing cannot fill) exits before its output exists: the index says `failed: ` with
    the run's message, not `pending`, and the sweep goes on to the next point. Run again, the
    point is tried again and still says why."""
    ctx.write("base.yaml", BASE)
    sweep = ctx.write("sweep.yaml", "base: base.yaml\noutput: points\ngrid: {particles.count: [2, 100]}\n")
    check("every scene valid" in ctx.run("sweep", sweep, "--check").stdout, "the refused point is not a scene mistake")
    for attempt in range(2):
        result = ctx.run("sweep", sweep, expect=2)
        status = statuses(ctx)
        refused = status["point-0000"]
        check(refused.startswith("failed: ") and "volume_fraction" in refused and "packing" in refused,
              f"attempt {attempt}: {status}\n{result.stdout}")
        check(status["point-0001"] == "complete", f"attempt {attempt}: the sweep did not go on: {status}")
        check(f"point-0000: {refused}" in result.stdout, result.stdout)
        check(not os.path.exists(ctx.path("points", "point-0000.h5")), "the refused point made an output")
    check("1 already complete, 1 to run" in result.stdout, result.stdout)


def sweep_check_validates_without_running(ctx):
    """`--check` loads every point's scene and stops: nothing is run or written. A mistake in the
    second block of a list of grids (keys other than the first block's) is reported at its value.
    The sweeps the project ships (configs/paper-small, configs/paper) pass the check."""
    ctx.write("base.yaml", BASE)
    sweep = ctx.write("sweep.yaml", SWEEP)
    result = ctx.run("sweep", sweep, "--check")
    check("4 points, every scene valid" in result.stdout, result.stdout)
    check(not os.path.exists(ctx.path("points")), "--check wrote the output folder")
    listed = ctx.write("listed.yaml", "base: base.yaml\noutput: listed\ngrid:\n"
                       "  - {forces.contact.friction: [0.5], volume_fraction: [0.2]}\n"
                       "  - {volume_fraction: [0.25, 0.9]}\n")
    result = ctx.run("sweep", listed, "--check", expect=1)
    line = result.stderr.strip().splitlines()[-1]
    check(line.startswith(listed + ":5:30: grid.volume_fraction: expected") and "point-0002" in line, line)
    for shipped in ["configs/paper-small/sweep.yaml", "configs/paper/sweep.yaml"]:
        result = ctx.run("sweep", os.path.join(ctx.source, shipped), "--check")
        check("every scene valid" in result.stdout, shipped + ": " + result.stdout)

def sweep_under_mpirun_splits_the_points(ctx):
    """`mpirun -np 2 thicket sweep` with no other change: each rank runs the points of its parity."""
    mpirun = shutil.which("mpirun")
    check(mpirun is not None, "mpirun is not installed (scripts/ensure_dependencies.sh installs openmpi-bin)")
    ctx.write("base.yaml", BASE)
    sweep = ctx.write("sweep.yaml", SWEEP)
    launcher = [mpirun, "-np", "2", "--oversubscribe"]
    if os.geteuid() == 0:
        launcher.append("--allow-run-as-root")
    result = ctx.run("sweep", sweep, launcher=launcher)
    print(result.stdout)
    check(result.stdout.count("rank 0 of 2") == 1 and result.stdout.count("rank 1 of 2") == 1, result.stdout)
    check(all(s == "complete" for s in statuses(ctx).values()), statuses(ctx))
    # Each point ran once: four completion lines in all, from the two ranks together.
    done = re.findall(r"point-(\d{4}): complete", result.stdout)
    check(sorted(done) == ["0000", "0001", "0002", "0003"], result.stdout)


if __name__ == "__main__":
    case_runner.main(globals(), Context)
