#!/usr/bin/python3
"""End-to-end tests of stopping, checkpoints, --resume and write failures (docs/reliability.md).

  continuation_tests.py CASE --thicket BIN --source DIR --workdir DIR

A resumed run must give bitwise the output of the run that was never stopped: every dataset and
attribute of the HDF5 file (except the `checkpoints` attribute, which names the file) and every
entry of the summary except the wall time and the rates computed from it.
"""
import os
import re
import resource
import signal
import subprocess
import time

import case_runner
import h5py
import numpy as np
import yaml

# Friction, squeeze lubrication, drag and the adaptive step: every velocity-dependent force and
# every piece of state a checkpoint has to carry (springs, the step's halvings), with every
# built-in observer (their accumulators).
FULL_SCENE = """\
seed: 3
particles: {{count: 200, diameters: [1.0, 1.4]}}
volume_fraction: 0.5
fluid: {{viscosity: 1.0}}
flow: {{shear_rate: 1.0, stokes_number: 0.1}}
forces:
  contact: {{stiffness: {stiffness}, friction: 0.5}}
  lubrication: {{model: normal, gap_min: 1.0e-2, gap_max: 0.05}}
  drag: {{}}
integrator: {{timestep: auto, threads: {threads}}}
run: {{strain: {strain}}}
observers:
  - {{type: rheology, every: {{strain: 0.02}}, after: {{strain: 0.1}}}}
  - {{type: coordination, every: {{strain: 0.02}}}}
  - {{type: force_distribution, every: {{strain: 0.05}}, run_normalised: true}}
  - {{type: mobilization, every: {{strain: 0.05}}}}
  - {{type: force_network, every: {{strain: 0.1}}}}
"""
# The stiffness rule of configs/paper-small/base.yaml, on a short window so that it acts in a short run.
RULE = "auto, auto_stiffness: {overlap: 1.0e-3, initial: 1.0e4, smallest: 1.0e3, largest: 1.0e6, window: 0.05}"

UNTIMED = {"run.wall_seconds", "run.particle_steps_per_second"}


class Context(case_runner.CommandContext):
    def start(self, *args):
        return subprocess.Popen([self.thicket, *args], cwd=self.workdir, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def differences(file_a, file_b):
    """Every dataset and attribute that is not bitwise the same in the two files."""
    found = []

    def compare(a, b, path):
        if set(a.keys()) != set(b.keys()):
            found.append(f"{path}: members {sorted(set(a.keys()) ^ set(b.keys()))} in one file only")
        for name in set(a.attrs) | set(b.attrs):
            if name == "checkpoints":
                continue
            if name not in a.attrs or name not in b.attrs or not np.array_equal(a.attrs[name], b.attrs[name]):
                found.append(f"{path} attribute {name}: {a.attrs.get(name)!r} against {b.attrs.get(name)!r}")
        for name in sorted(set(a.keys()) & set(b.keys())):
            x, y = a[name], b[name]
            if isinstance(x, h5py.Group):
                compare(x, y, f"{path}/{name}")
            elif x.shape != y.shape or not np.array_equal(x[()], y[()], equal_nan=x.dtype.kind == "f"):
                found.append(f"{path}/{name}: shapes {x.shape} / {y.shape} or values differ")

    with h5py.File(file_a, "r") as a, h5py.File(file_b, "r") as b:
        compare(a, b, "")
    return found


def summary_differences(file_a, file_b):
    with open(file_a) as f:
        a = yaml.safe_load(f)
    with open(file_b) as f:
        b = yaml.safe_load(f)

    def flat(tree, prefix=""):
        for key, value in tree.items():
            if isinstance(value, dict) and not {"mean", "stderr"} <= set(value):
                yield from flat(value, prefix + key + ".")
            else:
                yield prefix + key, value

    a, b = dict(flat(a)), dict(flat(b))
    return [f"summary {key}: {a.get(key)!r} against {b.get(key)!r}"
            for key in sorted(set(a) | set(b)) if key not in UNTIMED | {"run.output"} and a.get(key) != b.get(key)]


def wait_for(path, process, seconds=120):
    deadline = time.time() + seconds
    while not os.path.exists(path):
        if process.poll() is not None:
            raise AssertionError(f"the run ended before {path} appeared: {process.communicate()}")
        check(time.time() < deadline, f"{path} did not appear in {seconds} s")
        time.sleep(0.02)


def stop_after_a_second(ctx, *command):
    """Starts `thicket *command` (a run with -o OUT), sends it SIGTERM a second after OUT appears,
    and waits for it."""
    process = ctx.start(*command)
    wait_for(command[command.index("-o") + 1], process)
    time.sleep(1.0)
    process.send_signal(signal.SIGTERM)
    process.communicate(timeout=60)


def stopped_and_resumed(ctx, scene, name, stop, args=()):
    """Runs `scene` to `name`.h5, stops it with `stop` (a signal) after its first checkpoint, then
    resumes it; returns the stopped part's exit code and status."""
    out, summary = ctx.path(name + ".h5"), ctx.path(name + ".yaml")
    command = ["run", scene, "-o", out, "--quiet", "--summary", summary, "--checkpoint-strain", "0.1", *args]
    process = ctx.start(*command)
    wait_for(ctx.path(name + ".checkpoint.h5"), process)
    time.sleep(0.3)  # past the checkpoint: the resumed run must cut back what followed it
    if process.poll() is not None:
        raise AssertionError(f"the run ended before it could be stopped: {process.communicate()}")
    process.send_signal(stop)
    _, stderr = process.communicate(timeout=120)
    with h5py.File(out, "r") as f:
        status = f.attrs["status"]
    ctx.run(*command, "--resume")
    check(not os.path.exists(ctx.path(name + ".checkpoint.h5")), "a complete run left its checkpoint behind")
    return process.returncode, status, stderr


def a_resumed_run_is_bitwise_the_uninterrupted_one(ctx):
    """Stopped by SIGTERM (it writes a checkpoint as it stops) or killed by SIGKILL (it goes back
    to its last periodic checkpoint and cuts its series back to it), at 1 and at 2 threads, then
    resumed: the file and the summary are bitwise those of the run that was never stopped."""
    for threads in (1, 2):
        scene = ctx.scene(f"full{threads}.yaml", FULL_SCENE.format(stiffness="1.0e4", threads=threads, strain=0.5))
        reference = f"reference{threads}"
        ctx.run("run", scene, "-o", ctx.path(reference + ".h5"), "--quiet", "--summary", ctx.path(reference + ".yaml"))
        for stop in (signal.SIGTERM, signal.SIGKILL):
            name = f"t{threads}_{stop.name}"
            code, status, stderr = stopped_and_resumed(ctx, scene, name, stop)
            if stop == signal.SIGTERM:
                check(code == 128 + signal.SIGTERM, f"a stopped run exited {code}: {stderr}")
                check(status.startswith("interrupted: SIGTERM at step "), status)
            else:
                check(status == "running", f"a killed run says {status!r}")
            found = differences(ctx.path(reference + ".h5"), ctx.path(name + ".h5"))
            found += summary_differences(ctx.path(reference + ".yaml"), ctx.path(name + ".yaml"))
            check(not found, f"{threads} thread(s), {stop.name}: the resumed run differs:\n" + "\n".join(found[:20]))


def a_resumed_run_with_the_stiffness_rule_is_bitwise(ctx):
    """`stiffness: auto` (the paper-small sets) carries a window in progress and its history of
    loads: a run stopped while the rule is still adjusting resumes bitwise."""
    text = FULL_SCENE.format(stiffness=RULE, threads=1, strain=0.6)
    # The rule holds k_n from the earliest warm-up of the observers on: all of them start at 0.3.
    text = "\n".join(re.sub(r"(, after: \{strain: 0\.1\})?\}$", ", after: {strain: 0.3}}", line)
                     if line.startswith("  - {type:") else line for line in text.splitlines()) + "\n"
    scene = ctx.scene("rule.yaml", text)
    ctx.run("run", scene, "-o", ctx.path("reference.h5"), "--quiet", "--summary", ctx.path("reference.yaml"))
    with h5py.File(ctx.path("reference.h5"), "r") as f:
        changes = len(f["final/stiffness/from"]) if "final/stiffness/from" in f else 0
    check(changes >= 2, f"the rule changed k_n only {changes} times: the test would not exercise it")
    stopped_and_resumed(ctx, scene, "stopped", signal.SIGINT)
    found = differences(ctx.path("reference.h5"), ctx.path("stopped.h5"))
    found += summary_differences(ctx.path("reference.yaml"), ctx.path("stopped.yaml"))
    check(not found, "the resumed run differs:\n" + "\n".join(found[:20]))


def a_resumed_multiple_timestep_run_is_bitwise(ctx):
    """integrator.multiple_timestep keeps the outer terms' forces between steps (in the checkpoint)
    and its substeps follow the stiffness rule: a run stopped while the rule adjusts resumes bitwise."""
    text = FULL_SCENE.format(stiffness=RULE, threads=1, strain=0.6).replace(
        "integrator: {timestep: auto, threads: 1}",
        "integrator: {timestep: auto, threads: 1, multiple_timestep: {inner: contact, inner_timestep: 3.0e-6}}")
    check("multiple_timestep" in text, "the scene did not take the multiple time steps")
    text = "\n".join(re.sub(r"(, after: \{strain: 0\.1\})?\}$", ", after: {strain: 0.3}}", line)
                     if line.startswith("  - {type:") else line for line in text.splitlines()) + "\n"
    scene = ctx.scene("respa.yaml", text)
    ctx.run("run", scene, "-o", ctx.path("reference.h5"), "--quiet", "--summary", ctx.path("reference.yaml"))
    with open(ctx.path("reference.yaml")) as f:
        substeps = yaml.safe_load(f)["physics"]["substeps"]
    check(substeps >= 2, f"{substeps} substep(s): the test would not exercise them")
    stopped_and_resumed(ctx, scene, "stopped", signal.SIGINT)
    found = differences(ctx.path("reference.h5"), ctx.path("stopped.h5"))
    found += summary_differences(ctx.path("reference.yaml"), ctx.path("stopped.yaml"))
    check(not found, "the resumed run differs:\n" + "\n".join(found[:20]))


def a_resumed_implicit_squeeze_run_is_bitwise(ctx):
    """forces.lubrication.squeeze: implicit starts each solve from the last step's change: the
    checkpoint carries it (and the iteration counts the summary reports), so a resumed run
    solves, and ends, bitwise as the uninterrupted one."""
    text = FULL_SCENE.format(stiffness="1.0e4", threads=1, strain=0.5).replace(
        "lubrication: {model: normal, gap_min: 1.0e-2, gap_max: 0.05}",
        "lubrication: {model: normal, gap_min: 1.0e-3, gap_max: 0.05, squeeze: implicit}")
    check("squeeze: implicit" in text, "the scene did not take the implicit squeeze")
    scene = ctx.scene("implicit.yaml", text)
    ctx.run("run", scene, "-o", ctx.path("reference.h5"), "--quiet", "--summary", ctx.path("reference.yaml"))
    stopped_and_resumed(ctx, scene, "stopped", signal.SIGINT)
    found = differences(ctx.path("reference.h5"), ctx.path("stopped.h5"))
    found += summary_differences(ctx.path("reference.yaml"), ctx.path("stopped.yaml"))
    check(not found, "the resumed run differs:\n" + "\n".join(found[:20]))


def each_stop_signal_ends_the_run_as_interrupted(ctx):
    """SIGINT, SIGTERM and SIGHUP: the run finishes its chunk, writes its observers' averages and
    its summary, says `interrupted` with the step and strain, and exits 128 + the signal."""
    scene = ctx.scene("long.yaml", FULL_SCENE.format(stiffness="1.0e4", threads=1, strain=1000))
    for stop in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        out, summary = ctx.path(f"{stop.name}.h5"), ctx.path(f"{stop.name}.yaml")
        process = ctx.start("run", scene, "-o", out, "--quiet", "--summary", summary)
        wait_for(out, process)
        time.sleep(1.5)
        process.send_signal(stop)
        _, stderr = process.communicate(timeout=60)
        check(process.returncode == 128 + stop, f"{stop.name}: exit {process.returncode}\n{stderr}")
        check("--resume" in stderr, f"{stop.name}: the message does not say how to continue:\n{stderr}")
        with h5py.File(out, "r") as f:
            status = f.attrs["status"]
            check(status.startswith(f"interrupted: {stop.name} at step "), status)
            check("final" not in f, "a stopped run wrote /final (a later run could start from it as if complete)")
            check("Z.mean" in f["observers/coordination"].attrs, "the observers' averages were not written")
        with open(summary) as f:
            written = yaml.safe_load(f)
        check(written["run"]["status"] == "interrupted" and written["run"]["stopped_by"] == stop.name, written["run"])
        check(written["run"]["checkpoint"] == ctx.path(f"{stop.name}.checkpoint.h5") or
              os.path.basename(written["run"]["checkpoint"]) == f"{stop.name}.checkpoint.h5", written["run"])
        check(os.path.exists(ctx.path(f"{stop.name}.checkpoint.h5")), "no checkpoint beside the stopped run")


def resume_refuses_what_it_cannot_continue(ctx):
    """--resume of a file without a checkpoint, of another scene, or of a complete run is refused
    before anything is touched; a fresh run over a stopped one removes the old checkpoint."""
    scene = ctx.scene("s.yaml", FULL_SCENE.format(stiffness="1.0e4", threads=1, strain=0.3))
    ctx.run("run", scene, "-o", ctx.path("done.h5"), "--quiet")
    refused = ctx.run("run", scene, "-o", ctx.path("done.h5"), "--quiet", "--resume", expect=1)
    check("its run is complete" in refused.stderr, refused.stderr)
    refused = ctx.run("run", scene, "-o", ctx.path("absent.h5"), "--quiet", "--resume", expect=1)
    check("no such file" in refused.stderr, refused.stderr)

    stop_after_a_second(ctx, "run", scene, "-o", ctx.path("stopped.h5"), "--quiet", "--set", "run.strain=1000")
    before = os.path.getmtime(ctx.path("stopped.h5"))
    refused = ctx.run("run", scene, "-o", ctx.path("stopped.h5"), "--quiet", "--resume", expect=1)
    check("another scene" in refused.stderr and "strain: 1000" in refused.stderr, refused.stderr)
    check(os.path.getmtime(ctx.path("stopped.h5")) == before, "a refused resume touched the file")
    refused = ctx.run("run", scene, "-o", ctx.path("stopped.h5"), "--quiet", "--resume", "--overwrite", expect=1)
    check("give one" in refused.stderr, refused.stderr)

    os.remove(ctx.path("stopped.checkpoint.h5"))
    refused = ctx.run("run", scene, "-o", ctx.path("stopped.h5"), "--quiet", "--set", "run.strain=1000", "--resume",
                      expect=1)
    check("has no checkpoint" in refused.stderr, refused.stderr)

    # A run started afresh over a stopped one owns the name: the old checkpoint goes with the old file.
    stop_after_a_second(ctx, "run", scene, "-o", ctx.path("again.h5"), "--quiet", "--set", "run.strain=1000")
    check(os.path.exists(ctx.path("again.checkpoint.h5")), "no checkpoint")
    ctx.run("run", scene, "-o", ctx.path("again.h5"), "--quiet", "--overwrite")
    check(not os.path.exists(ctx.path("again.checkpoint.h5")), "the old run's checkpoint survived a fresh run")


def limited_file_size(limit_bytes):
    def apply():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write beyond the limit then fails with EFBIG
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return apply


def a_full_disk_fails_the_run_and_never_crashes(ctx):
    """A write that fails (here: beyond RLIMIT_FSIZE, as on a full disk) ends the run with status
    failed and exit 2, never a crash; a file that could not take its header is removed (the next
    run is not refused for it); an unwritable summary is reported and the exit is non-zero."""
    scene = ctx.scene("s.yaml", FULL_SCENE.format(stiffness="1.0e4", threads=1, strain=0.5))
    result = ctx.run("run", scene, "-o", ctx.path("big.h5"), "--quiet", "--summary", ctx.path("big.yaml"), expect=2,
                     preexec_fn=limited_file_size(150_000))
    check("writing the output failed" in result.stderr and "File too large" in result.stderr, result.stderr)
    check(os.path.exists(ctx.path("big.h5")), "the partly written file is gone")
    with h5py.File(ctx.path("big.h5"), "r") as f:  # readable: everything up to its last flush
        check(f.attrs["status"] in ("running",) or f.attrs["status"].startswith("failed"), f.attrs["status"])
    with open(ctx.path("big.yaml")) as f:
        written = yaml.safe_load(f)
    check(written["run"]["status"] == "failed" and "File too large" in written["run"]["failure"], written["run"])

    # Too small for the file's first bytes: the creation fails, and nothing is left (the file is
    # made beside its name and linked into place only once it exists).
    result = ctx.run("run", scene, "-o", ctx.path("tiny.h5"), "--quiet", expect=1, preexec_fn=limited_file_size(1))
    check("cannot create output file" in result.stderr and "File too large" in result.stderr, result.stderr)
    check(not os.path.exists(ctx.path("tiny.h5")), "a failed creation left a file where the next run looks")
    # Room for the superblock but not the header: the file is removed, the summary reported lost.
    result = ctx.run("run", scene, "-o", ctx.path("tiny.h5"), "--quiet", "--summary", ctx.path("tiny.yaml"), expect=2,
                     preexec_fn=limited_file_size(1024))
    check("was removed: it held nothing yet" in result.stderr, result.stderr)
    check("summary is lost" in result.stderr, result.stderr)
    check(not os.path.exists(ctx.path("tiny.h5")), "a file without its header was left where the next run looks")
    check(not [name for name in os.listdir(ctx.workdir) if name.startswith(".")], os.listdir(ctx.workdir))
    ctx.run("run", scene, "-o", ctx.path("tiny.h5"), "--quiet", "--set", "run.strain=0.05")


def a_bad_restart_state_is_refused_at_particles_from(ctx):
    """particles.from a /final/ state with a NaN Lees-Edwards offset (which would give a run with
    no contact at all), a particle id given twice, or a spring naming an absent particle: each is
    a located error at particles.from, before any output exists."""
    scene = ctx.scene("s.yaml", FULL_SCENE.format(stiffness="1.0e4", threads=1, strain=0.1))
    ctx.run("run", scene, "-o", ctx.path("good.h5"), "--quiet")
    with h5py.File(ctx.path("good.h5"), "r") as f:
        check(len(f["final/contacts/id_i"]) > 0, "the run left no springs to damage")

    def damaged(name, damage):
        import shutil
        shutil.copy(ctx.path("good.h5"), ctx.path(name + ".h5"))
        with h5py.File(ctx.path(name + ".h5"), "a") as f:
            damage(f)
        restart = FULL_SCENE.format(stiffness="1.0e4", threads=1, strain=0.1)
        restart = restart.replace("particles: {count: 200, diameters: [1.0, 1.4]}", f"particles: {{from: {name}.h5}}")
        restart = restart.replace("volume_fraction: 0.5\n", "")
        result = ctx.run("validate", ctx.scene(name + ".yaml", restart), expect=1)
        line = result.stderr.strip().splitlines()[-1]
        check(line.startswith(ctx.path(name + ".yaml") + ":2:") and "particles.from: expected" in line, line)
        return line

    def nan_offset(f):
        f["final"].attrs["shear_offset"] = float("nan")

    def twice(f):
        ids = f["final/id"][()]
        ids[1] = ids[0]
        f["final/id"][...] = ids

    def absent(f):
        id_i = f["final/contacts/id_i"][()]
        id_i[0] = 10**9
        f["final/contacts/id_i"][...] = id_i

    check("Lees-Edwards offset" in damaged("nan_offset", nan_offset), "NaN offset")
    check("twice" in damaged("twice", twice), "duplicate id")
    check("1000000000" in damaged("absent", absent), "absent id")


case_runner.main(globals(), Context)
