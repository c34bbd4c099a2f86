#!/usr/bin/python3
"""Side-by-side benchmark of thicket against LAMMPS on the paper's scene.

    bench/peers/lammps_vs_thicket.py [--thicket PATH] [--repetitions 3] [--threads 1,2] ...
    bench/peers/lammps_vs_thicket.py --accuracy [--thicket-dt 1e-4] [--accuracy-strain 5] ...

Scene (the throughput issue): N = 1872 spheres (1372 of d = 1, 500 of d = 1.4), phi = 0.55,
eta_f = 1, density 1, shear rate 0.05, k_n = 1e4, k_t = 2/7 k_n, mu = 0.5, started from one
pre-sheared state (strain 1, made by thicket) with every tangential spring relaxed. Cases:

  (a) dry: contacts only (LAMMPS gran/hooke/history), dt 4e-4
  (b) contacts + one-body Stokes drag relative to the flow (LAMMPS lubricate/poly with its
      isotropic FLD term only, flagHI = 0), dt 4e-4
  (c) contacts + squeeze lubrication + drag (lubricate/poly flaglog 0, flagfld 1, flagHI 1),
      dt 1e-4 (LAMMPS oscillates at 2e-4)
  (clog) (c) with the log terms in both codes: lubricate/poly flaglog 1 and thicket's
      lubrication model `full` (squeeze, shear and pump, and the rotational terms), dt 1e-4.
      The two log models are not the same physics (see lammps_input), so (clog) is timed
      only, not in the physics check by default.

Default mode: for 1 and 2 threads (thicket: integrator.threads; LAMMPS: MPI ranks) and for
--repetitions rounds, run every case in both codes, alternating the codes (and which goes first),
with the same dt, the same number of steps and the same initial configuration; print
particle-steps per second (median and spread over the rounds) and the ratio thicket/LAMMPS.
Then a physics check: a one-step comparison of the contact stress (sign and size, the same
state in both codes) and a sampled window per case with the mean contact number Z and the
contact shear stress with blocked error bars (Flyvbjerg & Petersen 1989). On (a) the two codes
must agree within 2 combined standard errors. LAMMPS's lubricate/poly, as is, drives the spin
towards -gdot L_y/2 instead of the flow's -gdot/2 (see README.md), so for (b) and (c) the
comparison with LAMMPS as is is information only, and LAMMPS is also run with that vorticity
corrected by a constant torque per sphere (--lammps-vorticity; the timings use LAMMPS as is).

--near-jamming: case (d), the converged near-jamming point of configs/paper-small (500 spheres,
mu = 1e-4, phi = 0.64, k_n = 3e8, St 0.04, squeeze lubrication and drag) in both codes at
multiples of thicket's auto step and thicket also with multiple time steps; each code's fastest
run whose eta_s and Z agree with thicket's at its auto step, in strain units per wall second.

--accuracy: the longer comparison on (c): both codes run the same strain window, each at its
own time step (LAMMPS 1e-4, the largest it can stably use; thicket --thicket-dt), and the script
reports eta_s, Z and the contact stress with error bars and strain units per wall-clock second.

Timings: LAMMPS "Loop time of T on P procs for S steps" (the run loop, without set-up);
thicket run.wall_seconds of --summary (the stepping loop, without set-up). Everything the
script writes goes to --workdir (default build/peers-bench); the results table also to
bench/peers/results/<date>[-accuracy][-2, -3, ... for a later run of the same day].md and .json.

The parameter mapping between the codes, with the LAMMPS source lines it rests on, is in
README.md and in the comments of lammps_input() below.
"""
import argparse
import datetime
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np
import yaml

REPO = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent


# ----------------------------------------------------------------------------------------------
# The scene
# ----------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Scene:
    """The physical parameters both codes get (thicket scene keys in brackets)."""
    count: int = 1872                   # particles.count (1372 + 500 at diameters [1, 1.4])
    volume_fraction: float = 0.55       # volume_fraction
    density: float = 1.0                # particles.density
    viscosity: float = 1.0              # fluid.viscosity
    shear_rate: float = 0.05            # flow.shear_rate
    stiffness: float = 1.0e4            # forces.contact.stiffness
    tangential_ratio: float = 2.0 / 7.0  # forces.contact.tangential_ratio
    friction: float = 0.5               # forces.contact.friction
    gap_min: float = 1.0e-3             # forces.lubrication.gap_min (h_min / abar)
    gap_max: float = 0.05               # forces.lubrication.gap_max (h_max / abar)
    seed: int = 1                       # seed of the packing
    preshear_strain: float = 1.0        # pre-shear with contacts + drag ...
    preshear_dt: float = 4.0e-4         # ... at this step


@dataclass(frozen=True)
class Case:
    key: str
    title: str
    drag: bool
    lubrication: bool
    dt: float
    log_terms: bool = False  # LAMMPS flaglog 1, thicket lubrication model `full`


# (d): the converged near-jamming point of configs/paper-small (docs/reproduction.md): 500
# spheres 1 : 1.4, mu = 1e-4 at its densest point phi = 0.64, St = rho gdot d^2/eta_f = 0.04,
# k_n = 3e8 (what the stiffness rule held there, docs/reproduction/data/paper-small/point-0007),
# gap_min 0.01, gap_max 0.1. The lubrication is the squeeze (`normal`, LAMMPS flaglog 0): the
# two codes' log terms are not the same physics (lammps_input), so the scene keeps what both
# compute alike. Pre-sheared with contacts + drag at thicket's contact step.
NEAR_JAMMING = Scene(count=500, volume_fraction=0.64, density=0.04, shear_rate=1.0, stiffness=3.0e8,
                     friction=1.0e-4, gap_min=0.01, gap_max=0.1, preshear_strain=1.0, preshear_dt=1.8e-6)

CASES = {
    "a": Case("a", "dry contacts", drag=False, lubrication=False, dt=4.0e-4),
    "b": Case("b", "contacts + Stokes drag", drag=True, lubrication=False, dt=4.0e-4),
    "c": Case("c", "contacts + lubrication + drag", drag=True, lubrication=True, dt=1.0e-4),
    "clog": Case("clog", "contacts + lubrication with log terms + drag", drag=True, lubrication=True, dt=1.0e-4,
                 log_terms=True),
    # dt: each code's largest step that runs stably and correctly (near_jamming_mode)
    "d": Case("d", "near jamming: contacts + lubrication + drag", drag=True, lubrication=True, dt=0.0),
}


# ----------------------------------------------------------------------------------------------
# Tools: LAMMPS from Debian, the thicket binary
# ----------------------------------------------------------------------------------------------

def log(message):
    print(message, flush=True)


def root_prefix():
    return [] if os.geteuid() == 0 else ["sudo"]


def ensure_lammps():
    """Installs Debian's LAMMPS (a benchmark peer only, never a dependency of thicket)."""
    if shutil.which("lmp") and shutil.which("mpirun"):
        return
    log("LAMMPS (lmp) or mpirun is missing: installing the Debian package lammps (brings mpirun)")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(root_prefix() + ["apt-get", "update", "-qq"], check=True, env=env)
    subprocess.run(root_prefix() + ["apt-get", "install", "-y", "-qq", "--no-install-recommends",
                                    "lammps", "mpi-default-bin"], check=True, env=env)
    if not shutil.which("lmp"):
        sys.exit("lammps installed, but lmp is still not on PATH")


def lammps_version():
    out = subprocess.run(["lmp", "-h"], capture_output=True, text=True).stdout
    match = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.*)", out)
    package = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "lammps"],
                             capture_output=True, text=True).stdout.strip()
    return f"{match.group(1).strip() if match else 'unknown'} (Debian package {package or '?'})"


def resolve_thicket(option):
    """--thicket, else $THICKET, else build/release/bin/thicket (built if missing)."""
    chosen = option or os.environ.get("THICKET")
    if chosen:
        path = Path(chosen).resolve()
        if not path.is_file():
            sys.exit(f"thicket binary {path} does not exist")
        return path
    path = REPO / "build" / "release" / "bin" / "thicket"
    if not path.is_file():
        log(f"{path} is missing: building the release preset")
        subprocess.run([str(REPO / "scripts" / "ensure_dependencies.sh")], cwd=REPO, check=True)
        subprocess.run(["cmake", "--preset", "release"], cwd=REPO, check=True)
        subprocess.run(["cmake", "--build", "--preset", "release", "--target", "thicket"], cwd=REPO,
                       check=True)
    return path


def thicket_version(thicket):
    return subprocess.run([str(thicket), "--version"], capture_output=True, text=True).stdout.strip()


def machine_description():
    model = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {model}, {platform.system()} {platform.release()}"


def load_average():
    return "%.2f %.2f %.2f" % os.getloadavg()


# ----------------------------------------------------------------------------------------------
# The same initial configuration for both codes
# ----------------------------------------------------------------------------------------------

def thicket_forces(scene, case):
    forces = {"contact": {"stiffness": scene.stiffness, "tangential_ratio": scene.tangential_ratio,
                          "friction": scene.friction}}
    if case.drag:
        forces["drag"] = {}
    if case.lubrication:
        forces["lubrication"] = {"model": "full" if case.log_terms else "normal", "gap_min": scene.gap_min,
                                 "gap_max": scene.gap_max}
    return forces


def thicket_failure(output, result):
    """Why a run ended early, as its file's status says it (the step, the particle, the key to
    change); stderr's last line when the run left no readable file."""
    try:
        with h5py.File(output, "r") as f:
            return str(f.attrs["status"])
    except (OSError, KeyError):
        return (result.stderr.strip().splitlines() or ["exit %d" % result.returncode])[-1]


def run_thicket(thicket, scene_dict, name, workdir, threads, overrides=(), fatal=True):
    """Runs one thicket scene (overrides: KEY=VALUE for --set); returns (summary, output path).
    fatal=False: a run that fails or does not complete returns (None, reason) instead of exiting."""
    scene_path = workdir / f"{name}.yaml"
    output = workdir / f"{name}.h5"
    summary_path = workdir / f"{name}.summary.yaml"
    scene_path.write_text(yaml.safe_dump(scene_dict, sort_keys=False))
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    command = [str(thicket), "run", str(scene_path), "-o", str(output), "--overwrite", "--quiet",
               "--summary", str(summary_path)]
    # thicket's thread count is the scene key integrator.threads (OMP_NUM_THREADS is set too,
    # for the record, but thicket does not read it).
    command += ["--set", f"integrator.threads={threads}"]
    for override in overrides:
        command += ["--set", override]
    result = subprocess.run(command, env=env, capture_output=True, text=True)
    if result.returncode != 0:
        if not fatal:
            return None, thicket_failure(output, result)
        sys.exit(f"thicket failed ({' '.join(command)}):\n{result.stdout}\n{result.stderr}")
    summary = yaml.safe_load(summary_path.read_text())
    if summary["run"]["status"] != "complete":
        if not fatal:
            return None, summary["run"]["status"]
        sys.exit(f"thicket run {name} did not complete: {summary['run']['status']}")
    return summary, output


@dataclass(frozen=True)
class Start:
    """The common initial state: thicket's file, LAMMPS's data files, species and box."""
    h5: Path
    data: Path          # atom_style sphere
    dipole_data: Path   # atom_style hybrid sphere dipole, for the vorticity correction
    diameters: tuple
    box: tuple

    @property
    def ly(self):
        return self.box[1]


def load_start(h5, data):
    with h5py.File(h5, "r") as f:
        diameters = tuple(sorted(set(float(d) for d in f["final/diameter"][()])))
        box = tuple(float(c) for c in f["final/box_size"][()])
    return Start(h5, data, dipole_data_path(data), diameters, box)


def dipole_data_path(data):
    return data.with_name(data.stem + "_dipole" + data.suffix)


def prepare_start(thicket, scene, workdir, fresh):
    """Pre-shears a packing with thicket, then writes the start state for both codes.

    start.h5: the pre-sheared /final/ state without /final/contacts (a file without the group
    starts with all springs relaxed: physics/src/final_state.cpp, read_springs), because a
    LAMMPS data file carries no contact history. start.data: the same state for read_data.
    """
    stamp_path = workdir / "start.json"
    stamp = {"scene": scene.__dict__, "thicket": str(thicket)}
    start_h5, start_data = workdir / "start.h5", workdir / "start.data"
    if (not fresh and stamp_path.is_file() and start_h5.is_file() and start_data.is_file()
            and dipole_data_path(start_data).is_file() and json.loads(stamp_path.read_text()) == stamp):
        log(f"initial state: reusing {start_h5} and {start_data} (--fresh-start makes them again)")
        return load_start(start_h5, start_data)
    log(f"initial state: packing phi = {scene.volume_fraction} and pre-shearing to strain "
        f"{scene.preshear_strain} with contacts + drag at dt {scene.preshear_dt} (thicket)")
    preshear = {
        "seed": scene.seed,
        "particles": {"count": scene.count, "diameters": [1.0, 1.4], "density": scene.density},
        "volume_fraction": scene.volume_fraction,
        "fluid": {"viscosity": scene.viscosity},
        "flow": {"shear_rate": scene.shear_rate},
        "forces": thicket_forces(scene, CASES["b"]),
        "integrator": {"timestep": scene.preshear_dt},
        "run": {"strain": scene.preshear_strain},
    }
    _, presheared = run_thicket(thicket, preshear, "presheared", workdir, threads=1)
    shutil.copyfile(presheared, start_h5)
    with h5py.File(start_h5, "r+") as f:
        if "final/contacts" in f:
            del f["final/contacts"]
    write_lammps_data(start_h5, start_data, scene, dipoles=False)
    write_lammps_data(start_h5, dipole_data_path(start_data), scene, dipoles=True)
    stamp_path.write_text(json.dumps(stamp))
    return load_start(start_h5, start_data)


def write_lammps_data(start_h5, data_path, scene, dipoles):
    """The /final/ state as a LAMMPS data file (atom_style sphere, triclinic box).

    thicket's Lees-Edwards box is [0, Lx) x [0, Ly) x [0, Lz) with the image at y + Ly shifted
    by +Delta in x; LAMMPS's periodic image across y of a triclinic box is shifted by the tilt
    xy. So xy = Delta, mapped into [-Lx/2, Lx/2) (a shift by Lx is the same lattice, and
    read_data refuses a larger skew). Positions are moved by whole Lx in x (no velocity change
    in either code) so that each lies inside the tilted cell; read_data would otherwise wrap
    them without the velocity shift that fix deform remap v applies. ylo = 0, so LAMMPS's
    streaming velocity h_rate[5] (y - ylo)/Ly = gdot y is thicket's u_inf.
    Atom types: 1 + the rank of the diameter (1: d = 1, 2: d = 1.4), so that lubricate/poly
    gets per-type-pair cut-offs. Ids: thicket id + 1 (LAMMPS ids start at 1).
    Atoms (sphere): id type diameter density x y z; Velocities (sphere): id vx vy vz wx wy wz.
    With dipoles (atom_style hybrid sphere dipole, for the vorticity correction of
    lammps_input): Atoms id type x y z diameter density q mux muy muz, q = mu = 0 (set later).
    """
    with h5py.File(start_h5, "r") as f:
        final = f["final"]
        ids = final["id"][()]
        position = final["position"][()]
        velocity = final["velocity"][()]
        omega = final["angular_velocity"][()]
        diameter = final["diameter"][()]
        lx, ly, lz = final["box_size"][()]
        offset = float(final.attrs["shear_offset"])
    tilt = math.fmod(offset + 0.5 * lx, lx)
    if tilt < 0:
        tilt += lx
    tilt -= 0.5 * lx
    types = {d: k + 1 for k, d in enumerate(sorted(set(float(d) for d in diameter)))}
    lines = [f"thicket /final state of {start_h5.name}, Lees-Edwards offset {offset!r}", "",
             f"{len(ids)} atoms", f"{len(types)} atom types", "",
             f"0.0 {lx!r} xlo xhi", f"0.0 {ly!r} ylo yhi", f"0.0 {lz!r} zlo zhi",
             f"{tilt!r} 0.0 0.0 xy xz yz", "", "Atoms # hybrid" if dipoles else "Atoms # sphere", ""]
    for k in range(len(ids)):
        x, y, z = position[k]
        shift = tilt * y / ly
        x = math.fmod(x - shift, lx)
        if x < 0:
            x += lx
        x += shift
        if dipoles:
            lines.append(f"{ids[k] + 1} {types[float(diameter[k])]} {x!r} {y!r} {z!r} "
                         f"{diameter[k]!r} {scene.density!r} 0.0 0.0 0.0 0.0")
        else:
            lines.append(f"{ids[k] + 1} {types[float(diameter[k])]} {diameter[k]!r} {scene.density!r} "
                         f"{x!r} {y!r} {z!r}")
    lines += ["", "Velocities", ""]
    for k in range(len(ids)):
        lines.append(f"{ids[k] + 1} " + " ".join(repr(float(c)) for c in velocity[k]) + " "
                     + " ".join(repr(float(c)) for c in omega[k]))
    data_path.write_text("\n".join(lines) + "\n")


# ----------------------------------------------------------------------------------------------
# LAMMPS input
# ----------------------------------------------------------------------------------------------

def lubrication_cutoffs(scene, diameters):
    """Per type pair (i, j): (cutinner, cutoff) of lubricate/poly, both centre distances.

    pair_lubricate_poly.cpp, compute(): `if (rsq < cutsq[itype][jtype])` (cutoff: a centre
    distance r), `h_sep = r - radi - radj; if (r < cut_inner[itype][jtype]) h_sep =
    cut_inner[itype][jtype] - radi - radj` (cutinner: a centre distance; the gap is not scaled
    by the radius until after this, `h_sep = h_sep/radi`). thicket: h_min = gap_min abar and
    h_max = gap_max abar with abar = (a_i + a_j)/2. So cutinner = a_i + a_j + gap_min abar and
    cutoff = a_i + a_j + gap_max abar, per type pair (pair_coeff I J cutinner cutoff;
    PairLubricate::coeff takes these two optional arguments).
    """
    radii = [0.5 * d for d in diameters]
    cut = {}
    for i in range(len(radii)):
        for j in range(i, len(radii)):
            abar = 0.5 * (radii[i] + radii[j])
            contact = radii[i] + radii[j]
            cut[(i + 1, j + 1)] = (contact + scene.gap_min * abar, contact + scene.gap_max * abar)
    return cut


def lammps_input(scene, case, start, steps, dt, sample_every=None, sample_file=None,
                 corrected_vorticity=False):
    """The LAMMPS input of one case.

    Contacts, pair gran/hooke/history Kn Kt gamma_n gamma_t xmu dampflag
    (pair_gran_hooke_history.cpp, compute()):
      `ccel = kn*(radsum-r)*rinv - damp`, `damp = meff*gamman*vnnr*rsqinv`: F_n = kn delta
        - meff gamman v_n; thicket's k_n delta with no dashpot -> Kn = k_n, gamma_n = 0.
      `fs1 = - (kt*shear[0] + meff*gammat*vtr1)`, `fn = xmu * fabs(ccel*r)`, capped at fn:
        Kt = k_t = tangential_ratio k_n (force per length), xmu = mu; dampflag = 0 sets
        gammat = 0 (settings(): `if (dampflag == 0) gammat = 0.0`): no tangential dashpot.
      The shear history is `shear += vtr*dt`, then projected on the tangent plane without
      rescaling; thicket projects and rescales to the old length first (docs/physics.md): a
      difference of second order in the rotation per step.
    Drag and lubrication, pair lubricate/poly mu flaglog flagfld cutinner cutoff flagHI flagVF
    (pair_lubricate_poly.cpp, compute(); pair_lubricate.cpp, settings()):
      flagfld: `f[i] -= vxmu2f*R0*radi*v[i]` and `torque[i] -= vxmu2f*RT0*radi3*wi` with v and
        omega taken relative to the flow; with flagVF = 0, init_style sets `R0 = 6*MY_PI*mu`,
        `RT0 = 8*MY_PI*mu`: thicket's drag 3 pi eta d (v - u) and torque pi eta d^3 (omega -
        omega_inf). But the flow's vorticity is subtracted as `omega[i][2] += 0.5*h_rate[5]`
        with h_rate[5] = d(xy)/dt = gdot L_y: LAMMPS imposes omega_inf = -gdot L_y/2 z, L_y
        times thicket's (and the physical) -gdot/2 z.
      flagHI = 0: `if (!flagHI) continue;` skips the pair loop: drag only (case b).
      flaglog = 0: `a_sq = 6.0*MY_PI*mu*radi*(beta0*beta0/beta1/beta1/h_sep)` with h_sep
        scaled by radi, = 6 pi mu (a_i a_j/(a_i + a_j))^2 / h: thicket's `normal` squeeze. The
        normal velocity is taken at the surface points relative to the local flow (`vi = v -
        u(x_i) + omega x xl - Ef.xl`), which adds h n.E.n to v_ij.n: a non-singular difference.
        flaglog = 1 adds log terms that differ from thicket's `full` model, so not compared.
      flagVF = 0: no volume-fraction correction of R0, RT0, RS0 (thicket has none).
      lubricate/poly requires newton pair off (init_style), so (b) and (c) use it; (a) keeps
      LAMMPS's default newton on, its faster setting.
    Lees-Edwards: fix deform xy erate gdot remap v flip yes (the tilt grows at gdot L_y, and
    velocities are remapped by h_rate[5] = gdot L_y across y, as thicket's wrap), comm_modify
    vel yes (gran and lubricate need ghost velocities), fix nve/sphere. Skin 0.3 with a check
    every step, like thicket's Verlet list (skin 0.3 d_s).
    corrected_vorticity (cases with drag): adds the constant torque that turns lubricate/poly's
    drag torque -8 pi eta a^3 (omega_z + gdot L_y/2) into -8 pi eta a^3 (omega_z + gdot/2):
    T = 4 pi eta a^3 gdot (L_y - 1) z, applied as p x E by `fix efield 0 1 0` to a point dipole
    p = (4 pi eta a^3 gdot (L_y - 1), 0, 0) per atom, which fix nve/sphere leaves fixed (no
    `update dipole`); a uniform field puts no force on a dipole, and q = 0.
    """
    kn = scene.stiffness
    kt = scene.tangential_ratio * scene.stiffness
    gran = f"gran/hooke/history {kn!r} {kt!r} 0.0 0.0 {scene.friction!r} 0"
    hybrid = case.drag or case.lubrication
    corrected = corrected_vorticity and case.drag
    lines = [
        "units lj",
        "atom_style hybrid sphere dipole" if corrected else "atom_style sphere",
        "dimension 3",
        "boundary p p p",
        f"newton {'off' if hybrid else 'on'}",
        "comm_modify vel yes",
        f"read_data {start.dipole_data if corrected else start.data}",
    ]
    if corrected:
        for k, d in enumerate(start.diameters):
            dipole = 4.0 * math.pi * scene.viscosity * (0.5 * d) ** 3 * scene.shear_rate * (start.ly - 1.0)
            lines.append(f"set type {k + 1} dipole {dipole!r} 0.0 0.0")
    lines += [
        "neighbor 0.3 bin",
        "neigh_modify delay 0 every 1 check yes",
    ]
    if not hybrid:
        lines += [f"pair_style {gran}", "pair_coeff * *"]
    else:
        cut = lubrication_cutoffs(scene, start.diameters)
        largest = max(cut.values(), key=lambda c: c[1])
        flag_hi = 1 if case.lubrication else 0
        flag_log = 1 if case.log_terms else 0
        lubricate = f"lubricate/poly {scene.viscosity!r} {flag_log} 1 {largest[0]!r} {largest[1]!r} {flag_hi} 0"
        lines += [f"pair_style hybrid/overlay {gran} {lubricate}",
                  "pair_coeff * * gran/hooke/history"]
        for (i, j), (inner, outer) in cut.items():
            lines.append(f"pair_coeff {i} {j} lubricate/poly {inner!r} {outer!r}")
    lines += [
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        f"fix shear all deform 1 xy erate {scene.shear_rate!r} remap v flip yes",
    ]
    if corrected:
        lines.append("fix vorticity all efield 0.0 1.0 0.0")
    if sample_every:
        # Z = sum over atoms of contact/atom (pairs with r < r_i + r_j, each counted twice) / N.
        # sigma = -P: LAMMPS's pressure tensor is (sum m v v + sum del (x) f_i)/V with
        # del = x_i - x_j, thicket's stress (1/V) sum r_ij (x) F_i with r_ij = x_j - x_i,
        # positive in tension; the one-step check compares the two on the same state.
        # But LAMMPS's pair virial is not symmetrised: ev_tally_xyz (pair.cpp) tallies
        # v[3] = delx*fy, so -P_xy = (1/V) sum r_x F_y, while thicket reports
        # sym(r (x) F): (1/V) sum (r_x F_y + r_y F_x)/2. The difference, -(1/2V) sum (r x F)_z,
        # comes from the tangential forces only; with T_i + T_j = (a_i + a_j) n x F_t (the
        # contact torques, gran/hooke/history: `torque[i] -= radi*tor1`), it is
        # -(1/2V) sum_i T^contact_i,z to O(delta/d). The contact torque of an atom is its total
        # torque minus the flagfld drag torque -8 pi eta a^3 (omega_z + h_rate[5]/2) taken at
        # the half-step omega (lubricate/poly with flaglog 0 adds no other torque). Without
        # it, the drag torques of (b) and (c) (with LAMMPS's vorticity) would show up as a
        # spurious antisymmetric part of sigma_xy.
        contact_virial = "pair/hybrid gran/hooke/history" if hybrid else "pair"
        lines += [
            "compute contacts all contact/atom",
            "compute contact_sum all reduce sum c_contacts",
            "variable Z equal c_contact_sum/atoms",
            f"compute p_contact all pressure NULL {contact_virial}",
            "compute t_peculiar all temp/deform",
            "compute p_total all pressure t_peculiar",
            "compute spin all property/atom omegaz tqz radius mass",
            "compute mean_spin all reduce ave c_spin[1]",
        ]
        if case.drag:
            # the drag torque's vorticity: h_rate[5]/2 of lubricate/poly, or with the efield
            # torque (which is not a contact torque either) the flow's gdot/2
            vorticity_rate = scene.shear_rate * (1.0 if corrected else start.ly)
            lines += [
                f"variable w_half atom c_spin[1]-c_spin[2]*{dt!r}/(0.4*c_spin[4]*c_spin[3]^2)/2",
                f"variable t_contact atom c_spin[2]+8*PI*{scene.viscosity!r}*c_spin[3]^3*"
                f"(v_w_half+0.5*{vorticity_rate!r})",
            ]
        else:
            lines.append("variable t_contact atom c_spin[2]")
        lines += [
            "compute t_contact_sum all reduce sum v_t_contact",
            "variable antisymmetric equal c_t_contact_sum/(2*vol)",
            "variable sxy_contact equal -c_p_contact[4]-v_antisymmetric",
            "variable sxy_total equal -c_p_total[4]-v_antisymmetric",
            "variable sxy_contact_raw equal -c_p_contact[4]",
            f"fix sample all ave/time 1 1 {sample_every} v_Z v_sxy_contact v_sxy_total "
            f"v_sxy_contact_raw c_mean_spin file {sample_file} format ' %.15g'",
        ]
    lines += [f"thermo {max(steps, 1)}", f"run {steps}"]
    return "\n".join(lines) + "\n"


LOOP_TIME = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def run_lammps(input_text, name, workdir, ranks, fatal=True):
    """Runs one LAMMPS input with `ranks` MPI processes; returns (loop seconds, log text).
    fatal=False: a run that fails returns (None, the last line of its log) instead of exiting."""
    input_path = workdir / f"{name}.in"
    log_path = workdir / f"{name}.log"
    input_path.write_text(input_text)
    command = ["lmp", "-nocite", "-screen", "none", "-log", str(log_path), "-in", str(input_path)]
    if ranks > 1:
        launcher = ["mpirun", "-np", str(ranks)]
        if os.geteuid() == 0:
            launcher += ["--allow-run-as-root", "--oversubscribe"]
        command = launcher + command
    env = dict(os.environ, OMP_NUM_THREADS="1")
    result = subprocess.run(command, cwd=workdir, env=env, capture_output=True, text=True)
    text = log_path.read_text() if log_path.is_file() else ""
    if result.returncode != 0 and not fatal:
        return None, (text.strip().splitlines() or ["exit %d" % result.returncode])[-1]
    if result.returncode != 0:
        sys.exit(f"LAMMPS failed ({' '.join(command)}):\n{result.stdout}\n{result.stderr}\n"
                 f"{text[-3000:]}")
    match = LOOP_TIME.search(text)
    if not match:
        sys.exit(f"no 'Loop time' in {log_path}")
    dangerous = re.search(r"Dangerous builds = (\d+)", text)
    if dangerous and int(dangerous.group(1)) > 0:
        log(f"  warning: LAMMPS reports {dangerous.group(1)} dangerous neighbour builds ({log_path})")
    return float(match.group(1)), text


# ----------------------------------------------------------------------------------------------
# Statistics
# ----------------------------------------------------------------------------------------------

def blocked_mean(values):
    """Mean and its standard error by blocking (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461
    (1989)), with the plateau rule of thicket's BlockedMean (docs/observers.md): halve while a
    level has at least 8 blocks; report the first level whose next level exceeds it by no more
    than its own uncertainty, else the last level; plain standard error below 8 values."""
    x = np.asarray([v for v in values if np.isfinite(v)], dtype=float)
    n = len(x)
    if n == 0:
        return float("nan"), float("nan"), 0
    mean = float(x.mean())
    if n == 1:
        return mean, float("nan"), 1
    if n < 8:
        return mean, float(x.std(ddof=1) / math.sqrt(n)), n
    levels = []
    blocks = x
    while len(blocks) >= 4:
        m = len(blocks)
        c0 = float(np.mean((blocks - mean) ** 2))
        error = math.sqrt(c0 / (m - 1))
        levels.append((error, error / math.sqrt(2.0 * (m - 1))))
        if m < 8:
            break
        blocks = 0.5 * (blocks[0:m - m % 2:2] + blocks[1:m - m % 2:2])
    for k in range(len(levels) - 1):
        if levels[k + 1][0] - levels[k][0] <= levels[k][1]:
            return mean, levels[k][0], n
    return mean, levels[-1][0], n


def agree(m1, e1, m2, e2):
    return abs(m1 - m2) < 2.0 * math.hypot(e1, e2)


@dataclass
class Window:
    """Sampled series of one code over one strain window."""
    strain: np.ndarray
    z: np.ndarray
    sxy_contact: np.ndarray
    eta_s: np.ndarray
    wall_seconds: float
    steps: int
    sxy_contact_raw: np.ndarray = None  # LAMMPS only: -P_xy of the contacts, not symmetrised
    omega_z: np.ndarray = None          # LAMMPS only: mean spin about the vorticity axis
    stats: dict = field(default_factory=dict)

    def series(self):
        missing = self.sxy_contact * np.nan
        return {"Z": self.z, "sxy_contact": self.sxy_contact, "eta_s": self.eta_s,
                "sxy_contact_raw": missing if self.sxy_contact_raw is None else self.sxy_contact_raw,
                "omega_z": missing if self.omega_z is None else self.omega_z}

    def average(self, warmup):
        keep = self.strain >= warmup - 1e-9
        self.stats = {name: blocked_mean(values[keep]) for name, values in self.series().items()}
        return self

    def last(self):
        return {name: float(values[-1]) for name, values in self.series().items()}


def thicket_window(output, summary, scene):
    with h5py.File(output, "r") as f:
        coordination = f["observers/coordination"]
        rheology = f["observers/rheology"]
        strain = rheology["strain"][()]
        z = coordination["Z"][()]
        sxy = rheology["stress_contact"][:, 3]  # columns xx, yy, zz, xy, xz, yz
        eta = rheology["eta_s"][()] if "eta_s" in rheology else sxy * np.nan
    return Window(strain, z, sxy, eta, summary["run"]["wall_seconds"], summary["run"]["steps"])


def lammps_window(sample_file, loop_seconds, steps, dt, scene, case):
    rows = np.loadtxt(sample_file, comments="#", ndmin=2)
    # fix ave/time also writes the set-up pass (step 0), which thicket does not observe; and
    # there the half-step omega of the torque correction is not defined (no step yet).
    rows = rows[rows[:, 0] > 0]
    strain = rows[:, 0] * dt * scene.shear_rate
    # eta_s = sigma_xy / (eta_f gdot); LAMMPS's total holds contact, lubrication, the RS0
    # stresslet of flagfld and the kinetic part (temp/deform), not the solvent's 2 eta_f E,
    # which thicket adds when the scene has a fluid: add it here for (b), (c).
    solvent = scene.viscosity * scene.shear_rate if (case.drag or case.lubrication) else 0.0
    eta = (rows[:, 3] + solvent) / (scene.viscosity * scene.shear_rate)
    return Window(strain, rows[:, 1], rows[:, 2], eta, loop_seconds, steps, sxy_contact_raw=rows[:, 4],
                  omega_z=rows[:, 5])


# ----------------------------------------------------------------------------------------------
# Runs
# ----------------------------------------------------------------------------------------------

def thicket_scene(scene, case, start_h5, steps, dt, sample_strain=None):
    scene_dict = {
        "particles": {"from": str(start_h5), "density": scene.density},
        "fluid": {"viscosity": scene.viscosity},
        "flow": {"shear_rate": scene.shear_rate},
        "forces": thicket_forces(scene, case),
        # Both codes at the same dt, as the comparison prescribes: (c)'s 1e-4 is 0.9 tau_v, above
        # thicket's accepted 0.5 tau_v (docs/speed-accuracy.md: at tau_v the physics goes wrong).
        "integrator": {"timestep": dt, "allow_unstable": True},
        "run": {"steps": steps},
    }
    if sample_strain:
        every = {"strain": sample_strain} if sample_strain > 0 else {"steps": 1}
        scene_dict["observers"] = [{"type": "rheology", "every": every},
                                   {"type": "coordination", "every": every}]
    return scene_dict


def time_case(args, scene, case, start, threads, rep, workdir):
    steps = getattr(args, f"steps_{case.key}")
    name = f"time_{case.key}_{threads}t_r{rep}"
    result = {}
    order = ["thicket", "lammps"] if rep % 2 == 0 else ["lammps", "thicket"]
    for code in order:
        if code == "thicket":
            summary, _ = run_thicket(args.thicket, thicket_scene(scene, case, start.h5, steps, case.dt),
                                     name + "_thicket", workdir, threads, args.thicket_set)
            seconds = summary["run"]["wall_seconds"]
        else:
            seconds, _ = run_lammps(lammps_input(scene, case, start, steps, case.dt),
                                    name + "_lammps", workdir, threads)
        result[code] = scene.count * steps / seconds
    log(f"  ({case.key}) {threads} thread(s)/rank(s), round {rep + 1}: thicket {result['thicket']:.3g}, "
        f"LAMMPS {result['lammps']:.3g} particle-steps/s ({' first, '.join(order)} second)")
    return result


LAMMPS_VARIANTS = {"as-is": ("lammps",), "corrected": ("lammps_corrected",),
                   "both": ("lammps", "lammps_corrected")}
CODE_LABELS = {"thicket": "thicket", "lammps": "LAMMPS",
               "lammps_corrected": "LAMMPS, vorticity corrected",
               "thicket_multiple_timestep": "thicket, multiple time steps (contacts on substeps)"}


def lammps_codes(args, case):
    """The LAMMPS variants to run for a case: the correction only matters with drag."""
    codes = LAMMPS_VARIANTS[args.lammps_vorticity]
    return codes if case.drag else ("lammps",)


def sampled_pair(args, scene, case, start, strain, warmup, dt_thicket,
                 dt_lammps, sample_strain, threads, workdir, name):
    """thicket and LAMMPS (as is and/or with the vorticity corrected) over the same strain window
    from the same state, sampled every sample_strain; returns {code: Window}."""
    results = {}
    for code in ("thicket",) + lammps_codes(args, case):
        if code == "thicket":
            steps = int(round(strain / (scene.shear_rate * dt_thicket)))
            summary, output = run_thicket(
                args.thicket, thicket_scene(scene, case, start.h5, steps, dt_thicket, sample_strain),
                f"{name}_thicket", workdir, threads, args.thicket_set)
            results[code] = thicket_window(output, summary, scene).average(warmup)
        else:
            steps = int(round(strain / (scene.shear_rate * dt_lammps)))
            every = max(1, int(round(sample_strain / (scene.shear_rate * dt_lammps))))
            sample_file = workdir / f"{name}_{code}.samples"
            seconds, _ = run_lammps(
                lammps_input(scene, case, start, steps, dt_lammps, every, sample_file,
                             corrected_vorticity=(code == "lammps_corrected")),
                f"{name}_{code}", workdir, threads)
            results[code] = lammps_window(sample_file, seconds, steps, dt_lammps, scene, case).average(warmup)
    return results


def lagged_start(start_h5, scene, dt, workdir):
    """A copy of the start with the Lees-Edwards offset one step behind, for the one-step check.

    LAMMPS's fix deform changes the box in end_of_step (fix_deform.cpp), after the forces of the
    step, and the ghost atoms are placed with the box of the previous step: the forces of step n
    see the tilt of step n - 1. thicket advances the offset in the drift, before the forces. The
    lag is a constant shift of the offset by gdot L_y dt, harmless under steady shear (any offset
    is a valid Lees-Edwards lattice), but it changes the cross-boundary overlaps of one step by
    gdot L_y dt = 2.8e-4 at dt 4e-4. Starting thicket from Delta - gdot L_y dt makes both codes
    evaluate step 1 on exactly the same images.
    """
    path = workdir / f"start_lag_{dt:g}.h5"
    shutil.copyfile(start_h5, path)
    with h5py.File(path, "r+") as f:
        final = f["final"]
        lx, ly = final["box_size"][0], final["box_size"][1]
        offset = float(final.attrs["shear_offset"]) - scene.shear_rate * ly * dt
        final.attrs["shear_offset"] = offset % lx
    return path


def one_step_check(args, scene, case, start, workdir):
    """Contact and total sigma_xy and Z after one step from the same state, in both codes."""
    lagged = lagged_start(start.h5, scene, case.dt, workdir)
    summary, output = run_thicket(args.thicket, thicket_scene(scene, case, lagged, 1, case.dt, -1),
                                  f"step1_{case.key}_thicket", workdir, 1, args.thicket_set)
    t = thicket_window(output, summary, scene)
    sample_file = workdir / f"step1_{case.key}_lammps.samples"
    run_lammps(lammps_input(scene, case, start, 1, case.dt, 1, sample_file),
               f"step1_{case.key}_lammps", workdir, 1)
    lmp = lammps_window(sample_file, 0.0, 1, case.dt, scene, case)
    return {"thicket": t.last(), "lammps": lmp.last()}


# ----------------------------------------------------------------------------------------------
# Reports
# ----------------------------------------------------------------------------------------------

VORTICITY_NOTE = ("LAMMPS lubricate/poly subtracts the vorticity as omega_z += h_rate[5]/2 with "
                  "h_rate[5] = gdot L_y (the tilt rate), so its drag torque drives the spheres "
                  "towards omega_z = -gdot L_y/2, L_y = {ly:.2f} times the flow's -gdot/2 that "
                  "thicket uses: as is, (b), (c) and (d) are not the same physics in the rotation, and "
                  "their Z and stresses are compared for information only. \"LAMMPS, vorticity "
                  "corrected\" adds the constant torque 4 pi eta_f a^3 gdot (L_y - 1) z per sphere "
                  "(a fixed point dipole in fix efield), which makes LAMMPS's drag torque "
                  "-pi eta_f d^3 (omega + gdot/2 z), thicket's; the timings use LAMMPS as is.")


def fmt_stat(stat):
    mean, error, _ = stat
    return f"{mean:.4g} ± {error:.2g}"


# LAMMPS particle-steps/s measured earlier on this machine (the throughput issue), by ranks.
EARLIER_LAMMPS = {"a": {1: 1.84e7, 2: 2.18e7}, "b": {1: 8.5e6, 2: 1.15e7}, "c": {1: 9.9e5, 2: 1.3e6}}


def earlier_lammps(key, threads):
    """The issue's LAMMPS figure of a case, '-' where it gave none (clog)."""
    value = EARLIER_LAMMPS.get(key, {}).get(threads)
    return "-" if value is None else f"{value:.3g}"


def timing_table(timings, cases, threads_list, reps):
    lines = ["| case | dt | steps | threads/ranks | thicket particle-steps/s | LAMMPS particle-steps/s "
             "| thicket/LAMMPS | LAMMPS earlier (issue) |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for threads in threads_list:
        for key in cases:
            entry = timings[threads][key]
            lines.append(
                f"| ({key}) {CASES[key].title} | {CASES[key].dt:g} | {entry['steps']} | {threads} | "
                f"{entry['thicket_median']:.3g} [{entry['thicket_min']:.3g}, {entry['thicket_max']:.3g}] | "
                f"{entry['lammps_median']:.3g} [{entry['lammps_min']:.3g}, {entry['lammps_max']:.3g}] | "
                f"{entry['ratio']:.2f} | {earlier_lammps(key, threads)} |")
    lines.append("")
    lines.append(f"Median of {reps} rounds, [min, max] in brackets; the codes alternate within each "
                 "round and swap which goes first from round to round.")
    return lines


QUANTITIES = (("Z", "Z"), ("sxy_contact", "contact sigma_xy"), ("eta_s", "eta_s"))
RAW_LABEL = "LAMMPS -P_xy of the contacts, not symmetrised"


def physics_table(physics, one_step, ly):
    lines = ["| case | quantity | thicket | LAMMPS | agree (2 sigma) | LAMMPS, vorticity corrected "
             "| agree (2 sigma) |", "|---|---|---:|---:|---|---:|---|"]
    for key, windows in physics.items():
        t = windows["thicket"].stats
        for quantity, label in QUANTITIES:
            cells = [f"({key})", label, fmt_stat(t[quantity])]
            for code in ("lammps", "lammps_corrected"):
                if code not in windows:
                    cells += ["-", ""]
                    continue
                other = windows[code].stats[quantity]
                ok = agree(t[quantity][0], t[quantity][1], other[0], other[1])
                verdict = "yes" if ok else "**no**"
                if key != "a" and code == "lammps":
                    verdict += " (information)"
                cells += [fmt_stat(other), verdict]
            lines.append("| " + " | ".join(cells) + " |")
        for quantity, label in (("sxy_contact_raw", RAW_LABEL), ("omega_z", "LAMMPS mean omega_z")):
            cells = [f"({key})", label, ""]
            for code in ("lammps", "lammps_corrected"):
                cells += [fmt_stat(windows[code].stats[quantity]) if code in windows else "-", ""]
            lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "One step from the same state and the same Lees-Edwards images (thicket started one "
              "step behind in the offset, because LAMMPS's box update lags the forces by one step):", "",
              "| case | quantity | thicket | LAMMPS | relative difference |", "|---|---|---:|---:|---:|"]
    for key, pair in one_step.items():
        for quantity, label in QUANTITIES:
            a, b = pair["thicket"][quantity], pair["lammps"][quantity]
            if not (np.isfinite(a) and np.isfinite(b)):
                continue
            rel = abs(a - b) / max(abs(a), abs(b), 1e-300)
            lines.append(f"| ({key}) | {label} | {a:.8g} | {b:.8g} | {rel:.1e} |")
        lines.append(f"| ({key}) | {RAW_LABEL} | | {pair['lammps']['sxy_contact_raw']:.8g} | |")
    lines += ["", "contact sigma_xy of LAMMPS is symmetrised as thicket's, (r_x F_y + r_y F_x)/2, "
              "with the contact torques (README.md); eta_s of LAMMPS = (-P_xy of everything, kinetic "
              "part with temp/deform, symmetrised) / (eta_f gdot) + 1 (the solvent) in (b), (c). "
              "The flow's mean spin is -gdot/2 = -0.025.",
              "", VORTICITY_NOTE.format(ly=ly),
              "", "In (c) the two codes also differ, by design, in the squeeze velocity: lubricate/poly "
              "takes v_ij.n + h n.E_inf.n (the surface velocities relative to the local flow), thicket "
              "v_ij.n; this is the 4e-3 of eta_s in the one-step check."]
    return lines


def write_results(lines, payload, suffix):
    results = HERE / "results"
    results.mkdir(exist_ok=True)
    stem = datetime.date.today().isoformat() + suffix
    # Never replace an earlier run's results (another run of the same day gets -2, -3, ...).
    base, number = stem, 2
    while (results / f"{stem}.md").exists() or (results / f"{stem}.json").exists():
        stem, number = f"{base}-{number}", number + 1
    (results / f"{stem}.md").write_text("\n".join(lines) + "\n")
    (results / f"{stem}.json").write_text(json.dumps(payload, indent=2, default=float) + "\n")
    log(f"\nwritten: {results / (stem + '.md')} and .json")


def header(args, scene, mode):
    return [f"# thicket against LAMMPS ({mode}), {args.started}",
            "",
            f"- machine: {machine_description()}; load average at start {args.load_at_start}",
            f"- thicket: {args.thicket} ({thicket_version(args.thicket)})",
            f"- LAMMPS: {lammps_version()}",
            f"- scene: N = {scene.count}, phi = {scene.volume_fraction}, eta_f = {scene.viscosity}, "
            f"density {scene.density}, gdot = {scene.shear_rate}, k_n = {scene.stiffness:g}, "
            f"k_t = {scene.tangential_ratio:.4g} k_n, mu = {scene.friction}, lubrication h_min = "
            f"{scene.gap_min:g} abar, h_max = {scene.gap_max:g} abar; start: pre-sheared to strain "
            f"{scene.preshear_strain} (contacts + drag, dt {scene.preshear_dt:g}), springs relaxed",
            f"- command: {' '.join([sys.argv[0]] + sys.argv[1:])}",
            ""]


# ----------------------------------------------------------------------------------------------
# Modes
# ----------------------------------------------------------------------------------------------

def benchmark_mode(args, scene, start, workdir):
    cases = [c for c in args.cases.split(",") if c]
    threads_list = [int(t) for t in args.threads.split(",") if t]
    log(f"\ntimings: cases {cases}, threads/ranks {threads_list}, {args.repetitions} rounds")
    timings = {}
    for threads in threads_list:
        raw = {key: {"thicket": [], "lammps": []} for key in cases}
        for rep in range(args.repetitions):
            for key in cases:
                result = time_case(args, scene, CASES[key], start, threads, rep,
                                   workdir)
                for code in result:
                    raw[key][code].append(result[code])
        timings[threads] = {}
        for key in cases:
            entry = {"steps": getattr(args, f"steps_{key}"), "dt": CASES[key].dt,
                     "thicket": raw[key]["thicket"], "lammps": raw[key]["lammps"]}
            for code in ("thicket", "lammps"):
                entry[f"{code}_median"] = statistics.median(raw[key][code])
                entry[f"{code}_min"] = min(raw[key][code])
                entry[f"{code}_max"] = max(raw[key][code])
            entry["ratio"] = entry["thicket_median"] / entry["lammps_median"]
            timings[threads][key] = entry

    physics, one_step = {}, {}
    physics_cases = [c for c in args.physics_cases.split(",") if c]
    for key in physics_cases:
        case = CASES[key]
        strain = getattr(args, f"physics_strain_{key}")
        warmup = getattr(args, f"physics_warmup_{key}")
        log(f"\nphysics ({key}): one step, then strain {strain} (warm-up {warmup}) sampled every "
            f"{args.sample_strain} strain, dt {case.dt:g}, both codes")
        one_step[key] = one_step_check(args, scene, case, start, workdir)
        physics[key] = sampled_pair(args, scene, case, start, strain, warmup,
                                    case.dt, case.dt, args.sample_strain, 1, workdir, f"physics_{key}")

    lines = header(args, scene, "throughput")
    lines += ["## Throughput (particle-steps per second)", ""]
    lines += timing_table(timings, cases, threads_list, args.repetitions)
    if physics:
        lines += ["", "## Same physics?", "",
                  f"Means sampled every {args.sample_strain} strain after a warm-up, ± blocked standard "
                  "errors (Flyvbjerg-Petersen); agreement: |difference| < 2 sqrt(e1^2 + e2^2). "
                  "Windows (strain after the start): " +
                  ", ".join(f"({k}) {getattr(args, f'physics_warmup_{k}')} .. "
                            f"{getattr(args, f'physics_strain_{k}')}" for k in physics) + ".",
                  ""]
        lines += physics_table(physics, one_step, start.ly)
    lines.append(f"\nload average at the end: {load_average()}")
    print("\n" + "\n".join(lines))
    payload = {"timings": timings,
               "physics": {k: {code: {q: list(v) for q, v in w.stats.items()} for code, w in p.items()}
                           for k, p in physics.items()},
               "one_step": one_step}
    write_results(lines, payload, "")


def accuracy_mode(args, scene, start, workdir):
    case = CASES["c"]
    threads_list = [int(t) for t in args.accuracy_threads.split(",") if t]
    codes = ("thicket",) + lammps_codes(args, case)
    lines = header(args, scene, "accuracy")
    lines += ["## (c) at equal accuracy: strain units per wall-clock second", "",
              f"Strain window {args.accuracy_strain} from the same start, means after strain "
              f"{args.accuracy_warmup}, sampled every {args.sample_strain} strain (the sampling is "
              f"in the timed loop of both codes), ± blocked standard errors. LAMMPS dt "
              f"{args.lammps_dt:g}, thicket dt {args.thicket_dt:g}. Agreement with thicket: "
              "|difference| < 2 sqrt(e1^2 + e2^2).", "",
              "| threads/ranks | code | dt | eta_s | Z | contact sigma_xy | wall s | strain / wall s "
              "| thicket / this |",
              "|---:|---|---:|---:|---:|---:|---:|---:|---:|"]
    payload = {}
    for threads in threads_list:
        log(f"\naccuracy: (c), {threads} thread(s)/rank(s), strain {args.accuracy_strain}")
        windows = sampled_pair(args, scene, case, start, args.accuracy_strain,
                               args.accuracy_warmup, args.thicket_dt, args.lammps_dt, args.sample_strain,
                               threads, workdir, f"accuracy_{threads}t")
        payload[threads] = {}
        t = windows["thicket"]
        thicket_rate = args.accuracy_strain / t.wall_seconds
        for code in codes:
            w = windows[code]
            dt = args.thicket_dt if code == "thicket" else args.lammps_dt
            rate = args.accuracy_strain / w.wall_seconds
            entry = {"dt": dt, "wall_seconds": w.wall_seconds, "strain_per_second": rate,
                     **{q: list(v) for q, v in w.stats.items()}}
            cells = [str(threads), CODE_LABELS[code], f"{dt:g}"]
            for quantity in ("eta_s", "Z", "sxy_contact"):
                cell = fmt_stat(w.stats[quantity])
                if code != "thicket":
                    ok = agree(*t.stats[quantity][:2], *w.stats[quantity][:2])
                    entry[f"{quantity}_agrees"] = ok
                    cell += " (agrees)" if ok else " (**differs**)"
                cells.append(cell)
            cells += [f"{w.wall_seconds:.1f}", f"{rate:.3g}",
                      "" if code == "thicket" else f"{thicket_rate / rate:.2f}"]
            if code != "thicket":
                entry["thicket_over_this"] = thicket_rate / rate
            payload[threads][code] = entry
            lines.append("| " + " | ".join(cells) + " |")
    lines += ["", VORTICITY_NOTE.format(ly=start.ly),
              f"\nload average at the end: {load_average()}"]
    print("\n" + "\n".join(lines))
    write_results(lines, payload, "-accuracy")


# The step rule's safety of configs/paper-small's `accuracy: balanced` (t_c/10 where the
# contacts set the step), which (d)'s thicket runs at `timestep: auto` take.
PAPER_SMALL_SAFETY = 5.0


def thicket_auto_timestep(args, scene, case, start, workdir):
    """The step thicket's rule takes on the scene at PAPER_SMALL_SAFETY, without adapting."""
    scene_dict = thicket_scene(scene, case, start.h5, 1, 1.0)
    scene_dict["integrator"] = {"timestep": "auto", "safety": PAPER_SMALL_SAFETY}
    summary, _ = run_thicket(args.thicket, scene_dict, "d_auto_step_thicket", workdir, 1, args.thicket_set)
    return float(summary["run"]["dt"])


def near_jamming_row(args, code, multiple, dt, steps, window, failure, label):
    """One run of (d) as its table row (window None: it failed, for `failure`), logged."""
    row = {"code": code, "multiple": multiple, "dt": dt, "steps": steps, "failure": failure}
    if window is not None:
        row.update({"wall_seconds": window.wall_seconds, "strain_per_second": args.near_strain / window.wall_seconds,
                    **{q: list(window.stats[q]) for q in ("eta_s", "Z", "sxy_contact")}})
    log(f"  {CODE_LABELS[code]} {label}: " +
        (f"failed ({failure})" if window is None else
         f"eta_s {fmt_stat(window.stats['eta_s'])}, Z {fmt_stat(window.stats['Z'])}, {window.wall_seconds:.1f} s"))
    return row


def near_jamming_mode(args, scene, start, workdir):
    """(d): each code at multiples of thicket's auto step, over the same strain window from the
    same start; a run counts if it completes and its eta_s and Z agree (2 combined standard
    errors) with thicket's at its own auto step, the reference; each code's largest step that
    counts is compared in strain units per wall-clock second."""
    case = CASES["d"]
    dt_auto = thicket_auto_timestep(args, scene, case, start, workdir)
    multiples = [float(m) for m in args.near_multiples.split(",") if m]
    log(f"\n(d) near jamming: thicket's auto step {dt_auto:.4g}; both codes at {multiples} x it, strain "
        f"{args.near_strain} (means after {args.near_warmup}), sampled every {args.sample_strain}")
    rows = []
    reference = None
    for multiple in multiples:
        dt = multiple * dt_auto
        steps = int(round(args.near_strain / (scene.shear_rate * dt)))
        for code in ("thicket", "lammps_corrected"):
            name = f"d_x{multiple:g}_{code}"
            if code == "thicket":
                summary, output = run_thicket(args.thicket,
                                              thicket_scene(scene, case, start.h5, steps, dt, args.sample_strain),
                                              name, workdir, 1, args.thicket_set, fatal=False)
                window = None if summary is None else thicket_window(output, summary, scene).average(args.near_warmup)
                failure = output if summary is None else None
            else:
                every = max(1, int(round(args.sample_strain / (scene.shear_rate * dt))))
                sample_file = workdir / f"{name}.samples"
                seconds, text = run_lammps(lammps_input(scene, case, start, steps, dt, every, sample_file,
                                                        corrected_vorticity=True), name, workdir, 1, fatal=False)
                window = None
                failure = text if seconds is None else None
                if seconds is not None:
                    window = lammps_window(sample_file, seconds, steps, dt, scene, case).average(args.near_warmup)
                    if not all(math.isfinite(window.stats[q][0]) for q in ("eta_s", "Z")):
                        window, failure = None, "not finite"
            row = near_jamming_row(args, code, multiple, dt, steps, window, failure, f"at {multiple:g} x")
            if window is not None and code == "thicket" and multiple == 1.0:
                reference = row
            rows.append(row)
    if args.near_multiple_timestep:
        # thicket's own lever, which LAMMPS lacks: the contacts on substeps of its auto step, the
        # rest once per (auto) step (docs/physics.md, "Multiple time steps").
        scene_dict = thicket_scene(scene, case, start.h5, 1, 1.0, args.sample_strain)
        scene_dict["integrator"] = {"timestep": "auto", "safety": PAPER_SMALL_SAFETY,
                                    "multiple_timestep": {"inner": "contact"}}
        scene_dict["run"] = {"strain": args.near_strain}
        summary, output = run_thicket(args.thicket, scene_dict, "d_multiple_timestep_thicket", workdir, 1,
                                      args.thicket_set, fatal=False)
        if summary is None:
            rows.append(near_jamming_row(args, "thicket_multiple_timestep", None, None, None, None, output, "(auto)"))
        else:
            dt = float(summary["run"]["dt"])
            rows.append(near_jamming_row(args, "thicket_multiple_timestep", dt / dt_auto, dt, summary["run"]["steps"],
                                         thicket_window(output, summary, scene).average(args.near_warmup), None,
                                         "(auto)"))
    if reference is None:
        sys.exit("(d): thicket at its own auto step did not complete; no reference")
    for row in rows:
        row["counts"] = row["failure"] is None and all(
            agree(reference[q][0], reference[q][1], row[q][0], row[q][1]) for q in ("eta_s", "Z"))
    best = {}
    for code in ("thicket", "lammps_corrected"):
        # thicket's best of its single step and its multiple time steps: the fastest that counts
        counted = [r for r in rows if r["code"].startswith(code) and r["counts"]]
        if counted:
            best[code] = max(counted, key=lambda r: r["strain_per_second"])
    lines = header(args, scene, "near jamming, (d)")
    lines += ["## (d) near jamming: strain units per wall-clock second, each code at its largest correct step", "",
              f"Both codes at multiples of thicket's auto step dt_auto = {dt_auto:.4g} (the rule's step at "
              "configs/paper-small's safety 5: t_c/10 here), strain "
              f"{args.near_strain} from the same start, means after strain {args.near_warmup}, sampled every "
              f"{args.sample_strain} (in the timed loop of both), ± blocked standard errors. A run counts "
              "(`yes`) if it completes and its eta_s and Z agree within 2 combined standard errors with "
              "thicket's at dt_auto (the reference; its own step is validated against t_c/25 in "
              "docs/speed-accuracy.md, \"The step\"). LAMMPS with its drag torque's vorticity corrected "
              "(the same physics; see below).", "",
              "| code | dt / dt_auto | dt | eta_s | Z | contact sigma_xy | wall s | strain / wall s | counts |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    for row in rows:
        label = CODE_LABELS[row["code"]]
        if row["failure"] is not None:
            lines.append(f"| {label} | {row['multiple'] or 0:g} | {row['dt'] or 0:.3g} | "
                         f"failed: {row['failure'][:80]} | | | | | no |")
            continue
        lines.append(f"| {label} | {row['multiple']:g} | {row['dt']:.3g} | " +
                     " | ".join(fmt_stat(row[q]) for q in ("eta_s", "Z", "sxy_contact")) +
                     f" | {row['wall_seconds']:.1f} | {row['strain_per_second']:.3g} | "
                     f"{'yes' if row['counts'] else '**no**'} |")
    if len(best) == 2:
        ratio = best["thicket"]["strain_per_second"] / best["lammps_corrected"]["strain_per_second"]
        lines += ["", f"**thicket / LAMMPS, each at its fastest run that counts: {ratio:.2f}** "
                      f"({CODE_LABELS[best['thicket']['code']]} at {best['thicket']['multiple']:.3g} x, LAMMPS at "
                      f"{best['lammps_corrected']['multiple']:g} x dt_auto; the issue's goal: >= 10)."]
    else:
        ratio = None
        lines += ["", "No ratio: a code has no run that counts (" +
                  ", ".join(c for c in ("thicket", "lammps_corrected") if c not in best) + ")."]
    lines += ["", VORTICITY_NOTE.format(ly=start.ly), f"\nload average at the end: {load_average()}"]
    print("\n" + "\n".join(lines))
    write_results(lines, {"dt_auto": dt_auto, "rows": rows, "ratio": ratio}, "-near-jamming")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--thicket", help="thicket binary (default: $THICKET, else build/release/bin/thicket, "
                                          "built if missing)")
    parser.add_argument("--workdir", type=Path, default=REPO / "build" / "peers-bench",
                        help="where scenes, inputs, logs and outputs go (default: build/peers-bench)")
    parser.add_argument("--fresh-start", action="store_true", help="make the initial state again")
    parser.add_argument("--cases", default="a,b,c,clog", help="cases to time (default a,b,c,clog)")
    parser.add_argument("--threads", default="1,2", help="thread / rank counts (default 1,2)")
    parser.add_argument("--repetitions", type=int, default=3, help="rounds of alternating runs (default 3)")
    parser.add_argument("--steps-a", type=int, default=20000, help="steps of a timing run of (a)")
    parser.add_argument("--steps-b", type=int, default=20000, help="steps of a timing run of (b)")
    parser.add_argument("--steps-c", type=int, default=5000, help="steps of a timing run of (c)")
    parser.add_argument("--steps-clog", type=int, default=5000, help="steps of a timing run of (clog)")
    parser.add_argument("--physics-cases", default="a,b,c",  # not clog: other physics (README)
                        help="cases of the physics check (default a,b,c; '' for none)")
    parser.add_argument("--physics-strain-a", type=float, default=2.5, help="strain window of (a)")
    parser.add_argument("--physics-strain-b", type=float, default=2.5, help="strain window of (b)")
    parser.add_argument("--physics-strain-c", type=float, default=0.6, help="strain window of (c)")
    parser.add_argument("--physics-warmup-a", type=float, default=0.5,
                        help="strain after the start before the averages of (a) begin")
    parser.add_argument("--physics-warmup-b", type=float, default=0.5, help="the same for (b)")
    parser.add_argument("--physics-warmup-c", type=float, default=0.1, help="the same for (c)")
    parser.add_argument("--physics-strain-clog", type=float, default=0.6, help="strain window of (clog)")
    parser.add_argument("--physics-warmup-clog", type=float, default=0.1, help="the same for (clog)")
    parser.add_argument("--sample-strain", type=float, default=0.01, help="sampling interval in strain")
    parser.add_argument("--accuracy", action="store_true", help="the long (c) comparison at equal accuracy")
    parser.add_argument("--thicket-dt", type=float, default=1.0e-4, help="thicket's dt in --accuracy")
    parser.add_argument("--lammps-dt", type=float, default=1.0e-4,
                        help="LAMMPS's dt in --accuracy (1e-4: it oscillates at 2e-4)")
    parser.add_argument("--accuracy-strain", type=float, default=5.0, help="strain window of --accuracy")
    parser.add_argument("--accuracy-warmup", type=float, default=1.0, help="warm-up of --accuracy")
    parser.add_argument("--accuracy-threads", default="1", help="thread / rank counts of --accuracy")
    parser.add_argument("--near-jamming", action="store_true",
                        help="case (d): the converged near-jamming point of configs/paper-small, each code at "
                             "its largest step that runs stably and correctly (its own work directory: "
                             "<workdir>/near-jamming)")
    parser.add_argument("--near-multiples", default="1,2,3",
                        help="(d): the steps tried, in multiples of thicket's auto step (default 1,2,3)")
    parser.add_argument("--near-strain", type=float, default=3.0, help="(d): the strain window (default 3)")
    parser.add_argument("--no-near-multiple-timestep", dest="near_multiple_timestep", action="store_false",
                        help="(d): leave out thicket's run with multiple time steps")
    parser.add_argument("--near-warmup", type=float, default=0.5, help="(d): the warm-up within it (default 0.5)")
    parser.add_argument("--lammps-vorticity", choices=sorted(LAMMPS_VARIANTS), default="both",
                        help="LAMMPS in the physics check of (b), (c) and in --accuracy: as is, with its "
                             "drag torque's vorticity corrected to gdot/2, or both (default)")
    parser.add_argument("--thicket-set", action="append", default=[], metavar="KEY=VALUE",
                        help="passed to every thicket run (not the pre-shear) as --set KEY=VALUE, e.g. "
                             "integrator.allow_unstable=true for a --thicket-dt above thicket's limit")
    args = parser.parse_args()
    args.started = datetime.datetime.now().isoformat(timespec="minutes")
    args.load_at_start = load_average()

    scene = NEAR_JAMMING if args.near_jamming else Scene()
    ensure_lammps()
    args.thicket = resolve_thicket(args.thicket)
    workdir = args.workdir.resolve() / ("near-jamming" if args.near_jamming else "")
    workdir.mkdir(parents=True, exist_ok=True)
    log(f"thicket: {args.thicket}\nLAMMPS: {lammps_version()}\nwork directory: {workdir}")
    start = prepare_start(args.thicket, scene, workdir, args.fresh_start)
    if args.near_jamming:
        near_jamming_mode(args, scene, start, workdir)
    elif args.accuracy:
        accuracy_mode(args, scene, start, workdir)
    else:
        benchmark_mode(args, scene, start, workdir)


if __name__ == "__main__":
    main()
