#!/usr/bin/python3
"""Two runs of (some of) the same sweep points, point by point: the cost and the numbers.

    bench/sweeps/compare_sweeps.py A B [--kinds-from a|b] [--markdown] [--per-point] [--overlap TARGET]
                                   [--ignore KEY] [--export-a F] [--export-b F]

A and B: a sweep's results folder (its index.yaml), a folder of summaries with an index.yaml
(docs/reproduction/data/paper-small), or a .json that --export wrote of one. Points are matched by what they set (friction, volume
fraction, critical load; keys under `integrator.` are the numerical choice and ignored), so B may
hold a subset of A's points. For each matched point: B's mean against A's for eta_s, Z, Z within
h_min, <theta^2> and the mobilized fraction, in units of the two blocked standard errors combined
(the C++ BlockedMean of the run summaries); and the wall time and steps of both, summed by point
kind: far, mid and near by the k_n the stiffness rule held in A (or B): below 2e6, below
3.5e7, above (docs/reproduction.md, "What it costs"). Each point runs on one thread, so with
`--jobs 2` on two cores its wall time is its CPU time (two runs sharing the cores' floating-point
units: docs/benchmarks.md).
"""
import argparse
import json
import math
from pathlib import Path

import yaml

QUANTITIES = [("rheology", "eta_s"), ("coordination", "Z"), ("coordination", "Z_within_gap_min"),
              ("force_distribution", "theta_second_moment"), ("mobilization", "mobilized_fraction")]
KINDS = ("far", "mid", "near")
# The mean overlap over the averaging (of d_s): what the k_n the stiffness rule held gave.
OVERLAP = ("rheology", "mean_overlap")


def summary_extract(summary):
    """What this script reads of a summary: the quantities, k_n, the run's wall time and steps."""
    extract = {"physics": {"contact_stiffness": float(summary["physics"]["contact_stiffness"])},
               "run": {"wall_seconds": summary["run"]["wall_seconds"], "steps": summary["run"]["steps"]}}
    if summary["run"].get("status", "complete") != "complete":
        extract["run"]["status"] = summary["run"]["status"]
    for section, name in QUANTITIES + [OVERLAP]:
        value = summary.get(section, {}).get(name)
        if value is not None:
            extract.setdefault(section, {})[name] = {"mean": value["mean"], "stderr": value["stderr"]}
    return extract


def load(source, ignored=()):
    """{point key: (set, summary)} of the complete points (and those their rule stopped: their
    summaries hold the run's cost and no means) of a results folder, or of a file that --export
    wrote."""
    if str(source).endswith(".json"):
        return {tuple(sorted((k, v) for k, v in point["set"].items() if k not in ignored)): (point["set"], point["summary"])
                for point in json.loads(Path(source).read_text())["points"]}
    folder = Path(source)
    index = yaml.safe_load((folder / "index.yaml").read_text())
    points = {}
    for point in index["points"]:
        path = folder / point["summary"]
        # A point its stiffness rule stopped (off_target: stop) measured nothing, but its cost counts.
        status = str(point.get("status"))
        if not (status == "complete" or status.startswith("stopped:")) or not path.is_file():
            continue
        key = tuple(sorted((k, v) for k, v in point["set"].items()
                           if not k.startswith("integrator.") and k not in ignored))
        points[key] = (point["set"], yaml.safe_load(path.read_text()))
    return points


def difference(qa, qb):
    """B's mean minus A's in units of their combined standard errors."""
    return (qb["mean"] - qa["mean"]) / math.hypot(qa["stderr"], qb["stderr"])


def overlap_of(summary):
    """The mean overlap over the averaging ({mean, stderr}, of d_s), or None."""
    return summary.get(OVERLAP[0], {}).get(OVERLAP[1])


def measured(a, b, common):
    """(point, A's summary, B's) of the common points both measured (a point its rule stopped
    measured nothing)."""
    for key in common:
        sa, sb = a[key][1], b[key][1]
        if "coordination" in sa and "coordination" in sb:
            yield dict(key), sa, sb


def point_cells(point, sa, sb):
    """A per-point table row's first cells: mu, phi and the k_n each set held."""
    return (f"| {point['forces.contact.friction']:g} | {point['volume_fraction']:g} | "
            f"{float(sa['physics']['contact_stiffness']):.2g}, {float(sb['physics']['contact_stiffness']):.2g} | ")


def overlap_fit(a, b, common):
    """Touching Z's difference B - A against the difference in ln(mean overlap over the
    averaging): the weighted least-squares slope through the origin, and the chi^2 per degree of
    freedom of the differences before and after the slope is taken out (1: the errors explain
    what is left)."""
    pairs = []
    for _, sa, sb in measured(a, b, common):
        oa, ob = overlap_of(sa), overlap_of(sb)
        if oa is None or ob is None:
            continue
        za, zb = sa["coordination"]["Z"], sb["coordination"]["Z"]
        pairs.append((math.log(ob["mean"] / oa["mean"]), zb["mean"] - za["mean"],
                      1.0 / (za["stderr"] ** 2 + zb["stderr"] ** 2)))
    if len(pairs) < 2:
        return "(no overlap in both: no fit)"
    sxx = sum(w * x * x for x, _, w in pairs)
    slope = sum(w * x * y for x, y, w in pairs) / sxx
    raw = sum(w * y * y for _, y, w in pairs) / len(pairs)
    left = sum(w * (y - slope * x) ** 2 for x, y, w in pairs) / (len(pairs) - 1)
    return (f"Touching Z, B - A = s ln(overlap B / overlap A) over {len(pairs)} points: s = {slope:.3f} ± "
            f"{1.0 / math.sqrt(sxx):.3f}; chi^2 per degree of freedom of the differences {raw:.2f} as they are, "
            f"{left:.2f} with the slope taken out.")


def kind(summary):
    stiffness = float(summary["physics"]["contact_stiffness"])
    return "far" if stiffness < 2e6 else "mid" if stiffness < 3.5e7 else "near"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--kinds-from", choices=("a", "b"), default="a",
                        help="the set whose k_n sorts the points into kinds (default a)")
    parser.add_argument("--markdown", action="store_true", help="tables in Markdown")
    parser.add_argument("--per-point", action="store_true",
                        help="also a Markdown table of every matched point: k_n, Z, Z within h_min, eta_s, seconds")
    parser.add_argument("--ignore", action="append", default=[], metavar="KEY",
                        help="a key the points are not matched by (e.g. forces.contact.stiffness, set per point "
                             "in one set and by the rule in the other); repeatable")
    parser.add_argument("--overlap", type=float, metavar="TARGET",
                        help="also a Markdown table of every matched point: k_n, the mean overlap over the averaging "
                             "against the rule's TARGET (of d_s), and Z, in A and B")
    parser.add_argument("--export-a", metavar="FILE.json",
                        help="also write what the comparison reads of A, per point (the data a committed table "
                             "is redrawn from)")
    parser.add_argument("--export-b", metavar="FILE.json", help="the same of B")
    args = parser.parse_args()
    a, b = load(args.a, args.ignore), load(args.b, args.ignore)
    for path, points in ((args.export_a, a), (args.export_b, b)):
        if not path:
            continue
        lines = [json.dumps({"set": {k: v for k, v in key}, "summary": summary_extract(summary)}, separators=(",", ":"))
                 for key, (_, summary) in points.items()]
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        Path(path).write_text('{"points": [\n' + ",\n".join(lines) + "\n]}\n")
    kinds_from = a if args.kinds_from == "a" else b
    common = [key for key in a if key in b]
    print(f"{len(common)} points in both ({len(a)} in A, {len(b)} in B)\n")
    rows = []
    for q in QUANTITIES:
        beyond, worst = 0, (0.0, "")
        compared = 0
        for key in common:
            qa = a[key][1].get(q[0], {}).get(q[1])
            qb = b[key][1].get(q[0], {}).get(q[1])
            if qa is None or qb is None:
                continue
            if not math.hypot(qa["stderr"], qb["stderr"]) > 0:
                continue
            compared += 1
            z = difference(qa, qb)
            beyond += abs(z) > 2
            if abs(z) > abs(worst[0]):
                worst = (z, f"{dict(key)}: {qa['mean']:.4g} +- {qa['stderr']:.2g} -> "
                            f"{qb['mean']:.4g} +- {qb['stderr']:.2g}")
        if compared and not worst[1]:
            worst = (0.0, "none: every point's mean is the same in both")
        rows.append((".".join(q), compared, beyond, worst))
    if args.markdown:
        print("| quantity | points compared | beyond 2 sigma | largest difference (sigma) | at |")
        print("|---|---:|---:|---:|---|")
        for name, compared, beyond, (z, where) in rows:
            print(f"| {name} | {compared} | {beyond} | {z:+.2f} | {where} |")
    else:
        for name, compared, beyond, (z, where) in rows:
            print(f"{name}: {compared} compared, {beyond} beyond 2 sigma; largest {z:+.2f} sigma at {where}")
    if args.per_point:
        print("\n| mu | phi | k_n held: A, B | Z | Z within h_min | eta_s | s: A, B |")
        print("|---:|---:|---|---|---|---|---|")
        for point, sa, sb in measured(a, b, common):
            def cell(section, name, form):
                qa, qb = sa[section][name], sb[section][name]
                return f"{qa['mean']:{form}} -> {qb['mean']:{form}} ({difference(qa, qb):+.1f})"
            print(point_cells(point, sa, sb) +
                  f"{cell('coordination', 'Z', '.3f')} | {cell('coordination', 'Z_within_gap_min', '.3f')} | "
                  f"{cell('rheology', 'eta_s', '.4g')} | {sa['run']['wall_seconds']:.0f}, {sb['run']['wall_seconds']:.0f} |")
    if args.overlap:
        print(f"\n| mu | phi | k_n held: A, B | mean overlap / {args.overlap:g} d_s: A, B | Z: A, B |")
        print("|---:|---:|---|---|---|")
        for point, sa, sb in measured(a, b, common):
            def ratio(summary):
                q = overlap_of(summary)
                return "-" if q is None else f"{q['mean'] / args.overlap:.2f} ± {q['stderr'] / args.overlap:.2f}"
            print(point_cells(point, sa, sb) + f"{ratio(sa)}, {ratio(sb)} | "
                  f"{sa['coordination']['Z']['mean']:.3f}, {sb['coordination']['Z']['mean']:.3f} |")
        print("\n" + overlap_fit(a, b, common))
    totals = {k: [0, 0.0, 0.0, 0, 0] for k in KINDS}
    for key in common:
        sa, sb = a[key][1], b[key][1]
        entry = totals[kind(kinds_from[key][1])]
        entry[0] += 1
        entry[1] += sa["run"]["wall_seconds"]
        entry[2] += sb["run"]["wall_seconds"]
        entry[3] += sa["run"]["steps"]
        entry[4] += sb["run"]["steps"]
    print()
    header = ["kind", "points", "A s", "B s", "B/A", "A s per point", "B s per point", "A steps", "B steps"]
    lines = []
    all_a = all_b = 0.0
    for k in KINDS:
        n, wa, wb, na, nb = totals[k]
        if n == 0:
            continue
        all_a, all_b = all_a + wa, all_b + wb
        lines.append([k, str(n), f"{wa:.0f}", f"{wb:.0f}", f"{wb / wa:.2f}", f"{wa / n:.0f}", f"{wb / n:.0f}",
                      f"{na:.3g}", f"{nb:.3g}"])
    lines.append(["all", str(len(common)), f"{all_a:.0f}", f"{all_b:.0f}",
                  f"{all_b / all_a:.2f}" if all_a else "-", "", "", "", ""])
    if args.markdown:
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for line in lines:
            print("| " + " | ".join(line) + " |")
    else:
        print("  ".join(f"{h:>13}" for h in header))
        for line in lines:
            print("  ".join(f"{c:>13}" for c in line))


if __name__ == "__main__":
    main()
