#!/usr/bin/python3
"""Reproduces the seed paper's Tables 1-4 and Figures 3-7 with fempd.

  benchmarks/reproduce_paper.sh            # build, run every scene, write the report
  benchmarks/reproduce_paper.py [--accept] # the same, fempd already built

Writes docs/reproduction.md (the paper's printed value beside fempd's, with the
relative difference), docs/reproduction.json (the numbers) and docs/figures/*.png.
If docs/reproduction.json exists and a number moved by more than 1e-9 relative
(values at round-off: 1e-12 absolute), it prints what changed and refuses to
overwrite unless --accept is given."""
import argparse
import datetime
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import fempd_plot  # noqa: E402

FEMPD = os.path.join(ROOT, "build", "bin", "fempd")
OUT = os.path.join(ROOT, "out", "reproduce")
FIG = os.path.join(ROOT, "docs", "figures")

PAPER = {
    "table1": {"fem": (1.00000, 2.52e-14), "pd": (1.00000, 4.27e-14), "coupled": (1.00699, 6.99e-3)},
    "table2": {1: (-2.39e-16, -2.39e-14, 0.010000, 0.010000), 2: (-2.98e-16, -1.57e-14, 0.009800, 0.009800),
               3: (8.00e-6, 2.95e-4, 0.007204, 0.007212), 4: (1.57e-5, 4.57e-4, 0.0047079, 0.0047236)},
    "table3": {"a": (-2.26e-17, -2.51e-14), "b": (-3.31e-18, -2.00e-14), "c": (2.06e-7, 6.94e-4)},
    "table4": {"0.06": (2.06e-7, 6.94e-4), "0.03": (5.14e-8, 1.73e-4), "0.015": (1.29e-8, 4.34e-5),
               "0.0075": (3.22e-9, 1.08e-5)},
}
ROUND_OFF = 1e-12


def run(scene, sets, name, ranks=1):
    out = os.path.join(OUT, name)
    cmd = ["mpirun", "-np", str(ranks), FEMPD, "run", os.path.join(ROOT, "inputs", scene), "--quiet", "--out", out]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f), out


def rel(ours, paper):
    if abs(paper) < ROUND_OFF and abs(ours) < ROUND_OFF:
        return "both at round-off"
    return "%+.2e" % ((ours - paper) / abs(paper))


def g(x, digits=3):
    return ("%." + str(digits) + "g") % x if isinstance(x, float) else str(x)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--accept", action="store_true", help="overwrite even if numbers moved")
    args = p.parse_args()
    os.makedirs(FIG, exist_ok=True)
    numbers, md = {}, []

    # Table 2 and Figs. 3-4.
    md += ["## Table 2: u = a0 x^gamma on the coupled bar (`inputs/bar1d_table2.yaml`)", "",
           "| gamma | quantity | paper | fempd | relative difference |", "|---|---|---|---|---|"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for k, gamma in enumerate([1, 2, 3, 4]):
        s, out = run("bar1d_table2.yaml", ["parameters.gamma=%d" % gamma], "table2_gamma%d" % gamma)
        ours = (s["equilibrium"]["sum_f"][0], s["equilibrium"]["e_r"][0], s["transitions"][0]["fem_force"],
                s["transitions"][0]["pd_flux"])
        numbers["table2_gamma%d" % gamma] = ours
        paper = PAPER["table2"][gamma]
        for name, o, pv in zip(["sum_f", "e_r", "FEM force", "PD flux"], ours, paper):
            if gamma == 2 and name in ("FEM force", "PD flux"):
                note = " (paper prints -0.009800: a sign slip)"
            else:
                note = ""
            md.append("| %d | %s | %s | %.6g | %s%s |" % (gamma, name, g(pv, 5), o, rel(o, pv), note))
        _, rows = fempd_plot.load(out)
        fempd_plot.plot_bar_field(axes[k // 2][k % 2], s, rows, "gamma = %d (Figs. 3-4)" % gamma)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "fig3_4_fields.png"), dpi=110)
    md += ["", "![Figs. 3-4](figures/fig3_4_fields.png)", ""]

    # Table 3 and Fig. 5.
    md += ["## Table 3: a cubic piece in the FEM region, the PD region, the coupling zone "
           "(`inputs/bar1d_table3.yaml`)", "",
           "The paper does not say where its cubic sits; fempd's placement is in the scene header, so "
           "case (c) is compared in kind (clearly above round-off), not in digits.", "",
           "| case | quantity | paper | fempd | relative difference |", "|---|---|---|---|---|"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for k, case in enumerate(["a", "b", "c"]):
        s, out = run("bar1d_table3.yaml", ["parameters.case=" + case], "table3_" + case)
        ours = (s["equilibrium"]["sum_f"][0], s["equilibrium"]["e_r"][0])
        numbers["table3_" + case] = ours
        for name, o, pv in zip(["sum_f", "e_r"], ours, PAPER["table3"][case]):
            md.append("| (%s) | %s | %s | %.3g | %s |" % (case, name, g(pv), o, rel(o, pv) if case != "c" else "placement differs"))
        _, rows = fempd_plot.load(out)
        fempd_plot.plot_bar_field(axes[k], s, rows, "case (%s) (Fig. 5)" % case)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "fig5_cases.png"), dpi=110)
    md += ["", "![Fig. 5](figures/fig5_cases.png)", ""]

    # Table 4, Figs. 6-7.
    md += ["## Table 4 and Fig. 7: case (c) under horizon refinement at m = 3 (`inputs/bar1d_table4.yaml`)", "",
           "| delta | paper e_r | fempd e_r | paper ratio to previous | fempd ratio to previous |",
           "|---|---|---|---|---|"]
    deltas = ["0.06", "0.03", "0.015", "0.0075"]
    ours_e, fig, axes = [], *plt.subplots(1, 3, figsize=(13, 3.6))
    for k, d in enumerate(deltas):
        s, out = run("bar1d_table4.yaml", ["parameters.horizon=" + d], "table4_" + d)
        ours_e.append(s["equilibrium"]["e_r"][0])
        numbers["table4_" + d] = (s["equilibrium"]["sum_f"][0], s["equilibrium"]["e_r"][0])
        pe = PAPER["table4"][d][1]
        if k:
            pr = PAPER["table4"][deltas[k - 1]][1] / pe
            orat = ours_e[k - 1] / ours_e[k]
            md.append("| %s | %s | %.4g | %.3f | %.4f |" % (d, g(pe), ours_e[k], pr, orat))
        else:
            md.append("| %s | %s | %.4g | | |" % (d, g(pe), ours_e[k]))
        if k < 3:
            _, rows = fempd_plot.load(out)
            fempd_plot.plot_bar_field(axes[k], s, rows, "delta = %s (Fig. 6)" % d)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "fig6_refinement.png"), dpi=110)
    d2 = [float(d) ** 2 for d in deltas]
    slope = sum(a * b for a, b in zip(d2, ours_e)) / sum(a * a for a in d2)  # fit through the origin
    paper_e = [PAPER["table4"][d][1] for d in deltas]
    paper_slope = sum(a * b for a, b in zip(d2, paper_e)) / sum(a * a for a in d2)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(d2, ours_e, "o", label="fempd")
    ax.plot(d2, paper_e, "s", mfc="none", label="paper (Table 4)")
    line = [0, max(d2)]
    ax.plot(line, [slope * v for v in line], "--", label="fempd fit: e_r = %.4f delta^2" % slope)
    ax.plot(line, [paper_slope * v for v in line], ":", label="paper fit: e_r = %.4f delta^2" % paper_slope)
    ax.set_xlabel("delta^2")
    ax.set_ylabel("e_r")
    ax.set_title("Fig. 7: out-of-balance error against delta^2 (m = 3)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "fig7_er_vs_delta2.png"), dpi=110)
    numbers["fig7_slope"] = (slope,)
    md += ["", "Linear fit through the origin: fempd e_r = %.4f delta^2, the paper's points %.4f delta^2 "
           "(different cubic placement; both are straight lines in delta^2)." % (slope, paper_slope), "",
           "![Fig. 6](figures/fig6_refinement.png)", "", "![Fig. 7](figures/fig7_er_vs_delta2.png)", ""]

    # Table 1 and the plate figures.
    md += ["## Table 1: the plate, FEM only, PD only, coupled (`inputs/plate2d_table1.yaml`, 2 ranks)", "",
           "The paper gives neither its PD region nor its horizon; fempd's are in the scene header.", "",
           "| model | paper sum R_y | fempd sum R_y | paper e_r | fempd e_r | relative difference of e_r |",
           "|---|---|---|---|---|---|"]
    for model in ["fem", "pd", "coupled"]:
        s, out = run("plate2d_table1.yaml", ["parameters.model=" + model], "table1_" + model, ranks=2)
        r, e = s["equilibrium"]["sum_reactions"][1], s["equilibrium"]["e_r"][1]
        numbers["table1_" + model] = (r, e)
        pr, pe = PAPER["table1"][model]
        md.append("| %s | %.5f | %.5f | %s | %.3g | %s |" % (model, pr, r, g(pe), e,
                                                           rel(e, pe) if model != "coupled" else "%+.2e (own PD region)" % ((e - pe) / pe)))
        if model == "coupled":
            paths = fempd_plot.plot_run(out, os.path.join(FIG, "table1_coupled_"))
            md += [""] + ["![%s](figures/%s)" % (os.path.basename(pth), os.path.basename(pth)) for pth in paths]
    md.append("")

    # Compare with the last reproduction before overwriting.
    json_path = os.path.join(ROOT, "docs", "reproduction.json")
    if os.path.exists(json_path) and not args.accept:
        old = json.load(open(json_path))["numbers"]
        moved = []
        for key, vals in numbers.items():
            for i, v in enumerate(vals):
                was = old.get(key, [None] * len(vals))[i]
                if was is None:
                    continue
                tol = 1e-12 if abs(was) < ROUND_OFF else 1e-9 * abs(was)
                if abs(v - was) > tol:
                    moved.append("%s[%d]: %.10g -> %.10g" % (key, i, was, v))
        if moved:
            print("reproduce_paper: numbers moved since docs/reproduction.json; not overwriting "
                  "(rerun with --accept to take them):", file=sys.stderr)
            for m in moved:
                print("  " + m, file=sys.stderr)
            return 1
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                            text=True).stdout.strip()
    date = datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC")
    head = ["# Reproduction of the seed paper", "",
            "Generated by `benchmarks/reproduce_paper.sh` on %s at commit %s. Every number comes from a "
            "`fempd run` of the named scene (outputs in `out/reproduce/`). Conventions: "
            "shared/CONVENTIONS.md; theory: docs/theory.md." % (date, commit), ""]
    with open(os.path.join(ROOT, "docs", "reproduction.md"), "w") as f:
        f.write("\n".join(head + md) + "\n")
    with open(json_path, "w") as f:
        json.dump({"commit": commit, "date": date, "numbers": numbers}, f, indent=1)
    print("wrote docs/reproduction.md, docs/reproduction.json and docs/figures/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
