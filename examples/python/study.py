"""Does the worst attack hurt a naive design more than the secure one?

The paired sweep of examples/sweep/paired.yaml from Python: the naive and
the secure design on the same generated 3-layer networks (one per seed),
both assessed by the exact 1-link jammer. The answer is the paired
comparison secure − naive of λ₂ under the worst attack (gig's paired
frame: mean difference, its paired Student-t 95 % interval, the Wilcoxon
signed-rank p and how many networks each design does better on), and a
slope chart with one line per network.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/study.py -o out/study
"""

import argparse
import pathlib
import warnings

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import yaml

import gig

PAIRED = pathlib.Path(__file__).resolve().parents[1] / "sweep" / "paired.yaml"
METRIC = "follower_value"
METRIC_LABEL = "λ₂ under the worst attack"


def study_sweep(sweep_file, networks, steps):
    """The sweep file as a dict, over `networks` seeds from its first one
    and, when given, `steps` steps per run."""
    document = yaml.safe_load(sweep_file.read_text())
    if "seeds" not in document or "generator" not in document:
        raise SystemExit(f"{sweep_file}: expected a sweep over a generator's seeds (generator, seeds)")
    first = document["seeds"]["from"]
    document["seeds"] = {"from": first, "to": first + networks - 1}
    if steps is not None:
        document["generator"]["max_steps"] = steps
    return document


def comparison(study, metric):
    """The paired frame's row of the first comparison for `metric`."""
    rows = study.paired[study.paired["metric"] == metric]
    if rows.empty:
        raise SystemExit(f"the sweep has no paired statistics of {metric}")
    return rows.iloc[0]


def pairs(study, metric, side_a, side_b):
    """One row per pair_by value (network) with the metric of each side."""
    axis, pair_by = study.pairing["axis"], study.pairing["pair_by"]
    points = study.points[study.points["status"].isin(["converged", "step-limit", "solver-failures"])]
    side = points[axis].map(study.names.get(axis, {}))
    table = points.assign(side=side).pivot(index=pair_by, columns="side", values=metric)
    return table[[side_b, side_a]].dropna()


def slope_chart(table, row, path):
    """One line per network from side b to side a, coloured by which is
    better, beside the differences with their mean and interval."""
    a, b = row["side_a"], row["side_b"]
    higher = row["better"] == "higher"
    fig, (left, right) = plt.subplots(1, 2, figsize=(8, 4.5), gridspec_kw={"width_ratios": [3, 2]})
    colours = {True: "tab:green", False: "tab:red"}
    for _, pair in table.iterrows():
        d = pair[a] - pair[b]
        colour = "tab:grey" if d == 0 else colours[(d > 0) == higher]
        left.plot([0, 1], [pair[b], pair[a]], marker="o", color=colour, alpha=0.8)
    better = [plt.Line2D([], [], color=colours[True], marker="o", label=f"{a} better"),
              plt.Line2D([], [], color=colours[False], marker="o", label=f"{b} better")]
    left.legend(handles=better, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2, fontsize="small")
    left.set_xticks([0, 1], [b, a])
    left.set_xlim(-0.3, 1.3)
    left.set_ylabel(METRIC_LABEL)
    left.set_title(f"one line per network (n = {len(table)})")
    differences = table[a] - table[b]
    right.scatter([0] * len(differences), differences, color="tab:blue", alpha=0.7, label="networks")
    right.errorbar([0.25], [row["mean"]], yerr=[[row["mean"] - row["ci95_low"]], [row["ci95_high"] - row["mean"]]],
                   fmt="s", color="black", capsize=6, label="mean, 95% interval")
    right.axhline(0, color="grey", linewidth=0.8)
    right.set_xticks([])
    right.set_xlim(-0.5, 0.75)
    right.set_ylabel(f"{a} − {b}")
    right.set_title(f"Wilcoxon p = {row['wilcoxon_p']:.3g}")
    right.legend(loc="upper center", bbox_to_anchor=(0.5, -0.02), fontsize="small")
    fig.suptitle(f"{METRIC_LABEL}: {a} against {b}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def answer(row):
    a, b = row["side_a"], row["side_b"]
    higher = row["better"] == "higher"
    if row["ci95_low"] > 0 or row["ci95_high"] < 0:
        better = a if (row["ci95_low"] > 0) == higher else b
        return f"yes: the attack hurts {b if better == a else a} more; {better} keeps more {METRIC_LABEL}"
    return "not shown: the 95% interval of the mean difference contains 0"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--out", default="out/study", help="folder for the sweep and the figure")
    parser.add_argument("--sweep", type=pathlib.Path, default=PAIRED, help="a paired sweep file")
    parser.add_argument("--networks", type=int, default=10, help="generated networks (seeds)")
    parser.add_argument("--steps", type=int, default=None, help="steps per run (default: the sweep file's)")
    parser.add_argument("--ranks", type=int, default=None, help="MPI ranks (mpirun)")
    args = parser.parse_args()
    # gig's warnings (e.g. a metric that does not vary) as one line each.
    warnings.formatwarning = lambda message, category, *where, **more: f"{category.__name__}: {message}\n"
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    study = gig.sweep(study_sweep(args.sweep, args.networks, args.steps), out=out / "sweep", ranks=args.ranks)
    row = comparison(study, METRIC)
    a, b = row["side_a"], row["side_b"]
    print(f"question: does the worst attack hurt {b} more than {a}? ({METRIC_LABEL}, {row['better']} is better)")
    print(f"networks: {row['n']}")
    print(f"mean difference {a} - {b}: {row['mean']!r}")
    print(f"95% interval (paired t): [{row['ci95_low']!r}, {row['ci95_high']!r}]")
    print(f"Wilcoxon signed-rank p: {row['wilcoxon_p']!r} ({row['wilcoxon']})")
    print(f"{a} better: {row['a_better']}, {b} better: {row['b_better']}, ties: {row['ties']}")
    table = pairs(study, METRIC, a, b)
    loss = study.points.assign(loss=study.points["value"] - study.points[METRIC])
    axis = study.pairing["axis"]
    for text, name in study.names.get(axis, {}).items():
        print(f"mean λ₂ lost to the attack, {name}: {loss[loss[axis] == text]['loss'].mean()!r}")
    print(f"answer: {answer(row)}")
    slope_chart(table, row, out / "study.png")
    print(f"figure: {out / 'study.png'}")


if __name__ == "__main__":
    main()
