#!/usr/bin/python3
"""Quick-look plots of a thicket run: `scripts/plot.py OUT.h5 [-o FOLDER]`.

Draws, for every observer of the run that has the data (docs/observers.md):
  rheology            eta_s against strain                          <group>_eta_s.png
  coordination        Z (and Z without rattlers) against strain     <group>_Z.png
  force_distribution  P(theta), pdf_mean +- pdf_std, log y          <group>_p_theta.png
                      P(|F_t|/<|F_t|>), tangential_pdf_mean +- std  <group>_p_tangential.png
<group> is the observer's output group (its `name`, or its type). Whatever the file does not
have is skipped with a message. The PNGs go to FOLDER (default: OUT_plots/ beside OUT.h5), and
the path of each one written is printed. A file of a run that is still going can be read with
HDF5_USE_FILE_LOCKING=FALSE (docs/output-format.md).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402


def observer_groups(f):
    """{group name: observer type} from the run's resolved scene; group names as types without one."""
    groups = f["observers"] if "observers" in f else {}
    types = {}
    if "scene" in f:
        try:
            scene = yaml.safe_load(f["scene"].asstr()[()]) or {}
            for entry in scene.get("observers") or []:
                types[entry.get("name") or entry["type"]] = entry["type"]
        except (yaml.YAMLError, KeyError, TypeError, AttributeError):
            types = {}
    return {name: types.get(name, name) for name in groups}


def figure(title, xlabel, ylabel):
    fig, ax = plt.subplots(figsize=(6.0, 4.2), constrained_layout=True)
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    return fig, ax


def save(fig, folder, filename, written):
    path = os.path.join(folder, filename)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    written.append(path)


def skip(group, what, why):
    print(f"skipped {group} {what}: {why}", file=sys.stderr)


def plot_series(group, name, quantities, ylabel, folder, filename, written, title):
    """Plots the 1-D series `quantities` of a group against its strain axis."""
    present = [q for q in quantities if q in group]
    if "strain" not in group or quantities[0] not in group:
        skip(name, quantities[0], f"no {quantities[0]} series in /observers/{name}")
        return
    strain = group["strain"][()]
    if len(strain) == 0:
        skip(name, quantities[0], "no observations")
        return
    fig, ax = figure(title, "strain", ylabel)
    for style, quantity in zip(("-o", "--s", ":^"), present):
        ax.plot(strain, group[quantity][()], style, markersize=3, label=quantity)
    if len(present) > 1:
        ax.legend()
    save(fig, folder, filename, written)


def plot_distribution(group, name, keys, xlabel, ylabel, folder, filename, written, title):
    """A density averaged over snapshots, with the standard deviation over snapshots as error bar,
    on a log y axis (as the paper's Fig. 4). Empty bins are left out; a lower error bar reaching
    zero is cut at 1e-3 of the value, as a log axis cannot show it. `keys`: the datasets of the
    mean, the standard deviation and the bin edges, and the attribute counting the snapshots."""
    mean_key, std_key, edges_key, count_key = keys
    missing = [k for k in (mean_key, std_key, edges_key) if k not in group]
    if missing:
        skip(name, mean_key, f"no {', '.join(missing)} in /observers/{name} (the run has not finished, "
                             "or no snapshot had a distribution)")
        return
    edges, mean, std = group[edges_key][()], group[mean_key][()], group[std_key][()]
    centres = 0.5 * (edges[1:] + edges[:-1])
    shown = np.isfinite(mean) & (mean > 0.0)
    if not shown.any():
        skip(name, mean_key, "every bin is empty")
        return
    deviation = np.nan_to_num(std[shown])
    lower = np.minimum(deviation, (1.0 - 1e-3) * mean[shown])
    fig, ax = figure(title, xlabel, ylabel)
    counted = count_key in group.attrs
    ax.errorbar(centres[shown], mean[shown], yerr=[lower, deviation], fmt="o", markersize=3, capsize=2,
                label=f"mean +- std over {int(group.attrs[count_key])} snapshots" if counted else None)
    ax.set_yscale("log")
    if counted:
        ax.legend()
    save(fig, folder, filename, written)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output", help="a thicket run's HDF5 file")
    parser.add_argument("-o", "--folder", help="where the PNG files go (default: OUTPUT_plots/ beside the file)")
    args = parser.parse_args(argv)
    folder = args.folder or os.path.splitext(args.output)[0] + "_plots"
    written = []
    with h5py.File(args.output, "r") as f:
        groups = observer_groups(f)
        if not groups:
            print(f"{args.output} has no observer groups: nothing to plot", file=sys.stderr)
            return 1
        os.makedirs(folder, exist_ok=True)
        for name, kind in groups.items():
            group = f["observers"][name]
            if kind == "rheology":
                plot_series(group, name, ["eta_s"], r"$\eta_s = \sigma_{xy}/(\eta_f\dot\gamma)$", folder,
                            f"{name}_eta_s.png", written, f"relative viscosity ({name})")
            elif kind == "coordination":
                plot_series(group, name, ["Z", "Z_without_rattlers"], "contacts per particle", folder,
                            f"{name}_Z.png", written, f"coordination ({name})")
            elif kind == "force_distribution":
                plot_distribution(group, name, ("pdf_mean", "pdf_std", "bin_edges", "snapshots"), r"$\theta = F_n/\langle F_n\rangle$",
                                  r"$P(\theta)$", folder, f"{name}_p_theta.png", written,
                                  f"normal force distribution ({name})")
                if "tangential_pdf_mean" in group or "tangential_bin_edges" in group:
                    plot_distribution(group, name, ("tangential_pdf_mean", "tangential_pdf_std", "tangential_bin_edges",
                                                    "tangential_snapshots"),
                                      r"$|F_t|/\langle |F_t| \rangle$", "density", folder, f"{name}_p_tangential.png",
                                      written, f"tangential force distribution ({name})")
                else:
                    skip(name, "tangential_pdf_mean", "no tangential distribution (a frictionless run)")
        for kind, plots in (("rheology", "eta_s"), ("coordination", "Z"),
                            ("force_distribution", "P(theta) and the tangential distribution")):
            if kind not in groups.values():
                print(f"skipped {plots}: the run has no {kind} observer", file=sys.stderr)
    if not written:
        print(f"{args.output}: none of its observers has anything to plot", file=sys.stderr)
        return 1
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
