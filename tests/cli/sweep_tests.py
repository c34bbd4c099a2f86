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
    check("4 already done, 0 to run" in second.stdout, second.stdout)
    check(stamps == {name: os.path.getmtime(ctx.path("points", f"{name}.h5")) for name in stamps}, "a file was rewritten")

    # A file that does not say complete (a run killed mid-way leaves status "running") is redone,
    # and so is a missing one; the others are kept.
    with h5py.File(ctx.path("points", "point-0001.h5"), "a") as f:
        f.attrs["status"] = "running"
    os.remove(ctx.path("points", "point-0003.h5"))
    third = ctx.run("sweep", sweep, "--jobs", "2")
    check("2 already done, 2 to run" in third.stdout, third.stdout)
    check(all(s == "complete" for s in statuses(ctx).values()), statuses(ctx))
    check(os.path.getmtime(ctx.path("points", "point-0000.h5")) == stamps["point-0000"], "a complete point was redone")

    # An edited sweep file: the point whose scene changed is stale and redone, the rest kept.
    edited = ctx.write("sweep.yaml", SWEEP.replace("volume_fraction: [0.2, 0.3]", "volume_fraction: [0.2, 0.25]"))
    listing = ctx.run("sweep", edited, "--check")
    fourth = ctx.run("sweep", edited)
    check("2 already done, 2 to run" in fourth.stdout, fourth.stdout)
    with h5py.File(ctx.path("points", "point-0003.h5"), "r") as f:
        check(yaml.safe_load(f["scene"][()].decode())["volume_fraction"] == 0.25, "point-0003 was not rerun")
    check(os.path.getmtime(ctx.path("points", "point-0000.h5")) == stamps["point-0000"], "an unchanged point was redone")
    check("4 points" in listing.stdout, listing.stdout)


def point_lock_is_free(ctx, name):
    """True once no process holds the point's lock (its `thicket run` has exited)."""
    import fcntl
    with open(ctx.path("points", name + ".lock"), "a") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return False
        fcntl.flock(lock, fcntl.LOCK_UN)
        return True


def wait_until(condition, seconds, what):
    deadline = time.time() + seconds
    while not condition():
        check(time.time() < deadline, f"{what} after {seconds} s")
        time.sleep(0.05)


def sweep_killed_mid_point_is_resumed(ctx):
    """SIGKILL of the sweep alone: its running point stops by itself (parent-death signal), keeps
    a checkpoint and says interrupted; the next call continues it from the checkpoint, and the
    point's file is then bitwise that of `thicket run` of the point. The whole process group
    killed (no time for a checkpoint): the next call redoes the point, never trusts it."""
    ctx.write("base.yaml", BASE)
    long_sweep = SWEEP.replace("volume_fraction: [0.2, 0.3]", "volume_fraction: [0.3]")
    sweep = ctx.write("sweep.yaml", long_sweep.replace("set: {run.strain: 0.1}", "set: {run.strain: 20}"))
    process = subprocess.Popen([ctx.thicket, "sweep", sweep], cwd=ctx.workdir, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, start_new_session=True)
    first = ctx.path("points", "point-0000.h5")
    wait_until(lambda: os.path.exists(first), 60, "the first point never started")
    time.sleep(1.0)  # well into the run
    process.kill()
    process.wait()
    wait_until(lambda: point_lock_is_free(ctx, "point-0000"), 20, "the point's run outlived its sweep")
    with h5py.File(first, "r") as f:
        status = f.attrs["status"]
    check(status.startswith("interrupted: SIGTERM"), f"the orphaned point says {status!r}")
    check(os.path.exists(ctx.path("points", "point-0000.checkpoint.h5")), "the orphaned point kept no checkpoint")
    check(not os.path.exists(ctx.path("points", "point-0001.h5")), "the second point started with --jobs 1")
    result = ctx.run("sweep", sweep)
    check("0 already done, 2 to run" in result.stdout, result.stdout)
    check(all(s == "complete" for s in statuses(ctx).values()), statuses(ctx))
    with open(ctx.path("points", "point-0000.log")) as f:
        log = f.read()
    check("--resume" in log, "the point's log does not show the stop and the continuation:\n" + log)
    ctx.run("run", "base.yaml", "-o", "direct.h5", "--quiet", "--set", "forces.contact.friction=0.0",
            "--set", "volume_fraction=0.3", "--set", "run.strain=20")
    with h5py.File(ctx.path("direct.h5"), "r") as a, h5py.File(first, "r") as b:
        for name in ("final/position", "final/velocity", "observers/rheology/eta_s", "observers/rheology/strain"):
            check(np.array_equal(a[name][()], b[name][()]), f"the continued point differs from thicket run in {name}")

    # Everything killed at once: no checkpoint of this run, so the point starts again.
    sweep = ctx.write("sweep.yaml", long_sweep.replace("set: {run.strain: 0.1}", "set: {run.strain: 10000}"))
    process = subprocess.Popen([ctx.thicket, "sweep", sweep], cwd=ctx.workdir, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, start_new_session=True)
    wait_until(lambda: not point_lock_is_free(ctx, "point-0000"), 60, "the point never restarted")
    time.sleep(1.0)
    for pid in [process.pid] + [int(p) for p in os.listdir("/proc") if p.isdigit() and _child_of(int(p), process.pid)]:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    process.wait()
    wait_until(lambda: point_lock_is_free(ctx, "point-0000"), 20, "the killed point's lock stayed held")
    ctx.write("sweep.yaml", long_sweep)
    result = ctx.run("sweep", sweep)
    check("0 already done, 2 to run" in result.stdout, result.stdout)
    check(all(s == "complete" for s in statuses(ctx).values()), statuses(ctx))


def _child_of(pid, parent):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return int(f.read().rsplit(")", 1)[1].split()[1]) == parent
    except (OSError, ValueError, IndexError):
        return False


def a_stopped_sweep_stops_its_points_and_continues_them(ctx):
    """SIGTERM to a sweep running two points at once: it stops them (each keeps a checkpoint),
    writes the index and exits 143, leaving no run behind; the next call continues them."""
    ctx.write("base.yaml", BASE)
    sweep = ctx.write("sweep.yaml", SWEEP.replace("set: {run.strain: 0.1}", "set: {run.strain: 20}"))
    process = subprocess.Popen([ctx.thicket, "sweep", sweep, "--jobs", "2"], cwd=ctx.workdir,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_until(lambda: os.path.exists(ctx.path("points", "point-0001.h5")), 60, "the second point never started")
    time.sleep(1.0)
    process.send_signal(signal.SIGTERM)
    stdout, stderr = process.communicate(timeout=60)
    check(process.returncode == 128 + signal.SIGTERM, f"the sweep exited {process.returncode}\n{stdout}\n{stderr}")
    for name in ("point-0000", "point-0001"):
        check(point_lock_is_free(ctx, name), f"{name} is still running after its sweep ended")
        check(statuses(ctx)[name].startswith("incomplete (interrupted"), statuses(ctx))
    result = ctx.run("sweep", sweep, "--jobs", "2")
    check(all(s == "complete" for s in statuses(ctx).values()), statuses(ctx))


def two_sweeps_on_one_folder_never_run_a_point_twice(ctx):
    """Two `thicket sweep` at once on one folder share the points (each point's lock is held by
    the run of it): every point is run once, and every file is whole and complete."""
    ctx.write("base.yaml", BASE)
    sweep = ctx.write("sweep.yaml", SWEEP.replace("set: {run.strain: 0.1}", "set: {run.strain: 5}"))
    one = subprocess.Popen([ctx.thicket, "sweep", sweep], cwd=ctx.workdir, stdout=subprocess.PIPE, text=True)
    two = subprocess.Popen([ctx.thicket, "sweep", sweep], cwd=ctx.workdir, stdout=subprocess.PIPE, text=True)
    out_one, _ = one.communicate(timeout=280)
    out_two, _ = two.communicate(timeout=280)
    check(one.returncode == 0 and two.returncode == 0, out_one + out_two)
    check(all(s == "complete" for s in statuses(ctx).values()), statuses(ctx))
    ran = [line.split(":")[1].strip() for line in (out_one + out_two).splitlines()
           if line.startswith("thicket sweep: point-") and line.endswith(": complete")]
    check(sorted(ran) == sorted(set(ran)), f"a point was run by both sweeps: {ran}")
    for point in ctx.index()["points"]:
        with h5py.File(ctx.path("points", point["output"]), "r") as f:
            check(f.attrs["status"] == "complete" and len(f["observers/rheology/eta_s"]) > 0, point["name"])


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
    check("1 already done, 1 to run" in result.stdout, result.stdout)


def a_point_its_scene_stops_is_final_and_not_a_failure(ctx):
    """A point whose stiffness rule ends the warm-up at its bound off target, with off_target: stop,
    ends there: the index says `stopped: ` with the reason, the sweep exits 0 (it did what the scene
    asked), and a second call keeps it (the same scene would stop there again) but redoes it once the
    scene changes."""
    rule = ("contact: {stiffness: auto, auto_stiffness: {overlap: 2.0e-3, window: 0.05, initial: 1.0e4, "
            "smallest: 1.0e2, largest: 1.0e6, off_target: stop}}")
    base = BASE.replace("contact: {stiffness: 1.0e4}", rule).replace(
        "{type: rheology, every: {strain: 0.02}}", "{type: rheology, every: {strain: 0.02}, after: {strain: 0.2}}")
    ctx.write("base.yaml", base)
    # At phi 0.3 the rule wants k_n near 1e3; a smallest of 1e6 holds it far too stiff.
    sweep = ctx.write("sweep.yaml", "base: base.yaml\noutput: points\ngrid:\n"
                      "  - {forces.contact.auto_stiffness.smallest: [1.0e2]}\n"
                      "  - {forces.contact.auto_stiffness.smallest: [1.0e6], forces.contact.auto_stiffness.initial: [1.0e6]}\n"
                      "set: {run.strain: 0.3}\n")
    result = ctx.run("sweep", sweep)
    status = statuses(ctx)
    check(status["point-0000"] == "complete", status)
    stopped = status["point-0001"]
    check(stopped.startswith("stopped: the contact stiffness rule") and "at its bound 1e+06" in stopped, stopped)
    check("1 ended by their scene's rule" in result.stdout and "0 of 2 run by this process did not complete"
          in result.stdout, result.stdout)
    again = ctx.run("sweep", sweep)
    check("2 already done, 0 to run" in again.stdout, again.stdout)
    with open(sweep) as f:
        text = f.read()
    ctx.write("sweep.yaml", text.replace("run.strain: 0.3", "run.strain: 0.25"))
    changed = ctx.run("sweep", sweep)
    check("0 already done, 2 to run" in changed.stdout, changed.stdout)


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
