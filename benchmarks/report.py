#!/usr/bin/python3
"""Turns benchmarks/results/*.csv into docs/benchmarks.md and docs/figures/*.png.
Each section appears when its CSV exists; the commands that make them are named."""
import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RES = os.path.join(ROOT, "benchmarks", "results")
FIG = os.path.join(ROOT, "docs", "figures")


def load(name):
    path = os.path.join(RES, name + ".csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return list(csv.DictReader(f))


def machine(name):
    path = os.path.join(RES, name + ".machine")
    return open(path).read().strip().splitlines() if os.path.exists(path) else []


def machine_lines(out, name):
    lines = machine(name)
    if lines:
        out.append("Machine: " + "; ".join(lines) + "\n")


def table(out, headers, cells):
    """A Markdown table: one header row, then one row per list of cells."""
    out.append("| " + " | ".join(headers) + " |")
    out.append("|" + "---|" * len(headers))
    for row in cells:
        out.append("| " + " | ".join(str(c) for c in row) + " |")
    out.append("")


def f(x, fmt="%.3g"):
    try:
        return fmt % float(x)
    except (TypeError, ValueError):
        return str(x)


def assembly_section(rows, out):
    out.append("## Assembly against the horizon ratio m\n")
    out.append("Command: `benchmarks/run_assembly.sh` (all-PD grids of 1e6 nodes, medians of 5; the "
               "STREAM write of the same bytes is measured in the same run; naive = `insertGlobalValues` "
               "row by row + `fillComplete`, timed once at m = 3).\n")
    machine_lines(out, "assembly")
    out.append("| dim | ranks | m | bonds | nonzeros | matrix MB | neighbours s | graph s | values s | Tpetra s "
               "| assembly s | GB/s | x STREAM | neighbours x STREAM | refill x STREAM | cold assembly s | naive s | naive / fempd |")
    out.append("|" + "---|" * 18)
    for r in rows:
        naive = float(r["naive_s"])
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["dim"], r["ranks"], f(r["m"]), r["bonds"], r["nnz"], f(float(r["matrix_bytes"]) / 1e6, "%.0f"),
            f(r["neighbors_s"]), f(r["graph_s"]), f(r["values_s"]), f(r["tpetra_s"]), f(r["assembly_s"]),
            f(r["assembly_gbps"], "%.2f"), f(r["assembly_over_stream"], "%.2f"), f(r["neighbors_over_stream"], "%.2f"),
            f(r["refill_over_stream"], "%.2f"), f(r["cold_assembly_s"]), f(naive) if naive > 0 else "",
            f(r["naive_over_assembly"], "%.0f") if naive > 0 else ""))
    out.append("")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, dim in zip(axes, ["1", "2"]):
        for ranks, style in [("1", "-"), ("2", "--")]:
            sel = [r for r in rows if r["dim"] == dim and r["ranks"] == ranks]
            if not sel:
                continue
            m = [float(r["m"]) for r in sel]
            ax.plot(m, [float(r["assembly_s"]) for r in sel], "o" + style, label="assembly, %s rank(s)" % ranks)
            ax.plot(m, [float(r["stream_matrix_s"]) for r in sel], "s" + style, label="STREAM write, %s rank(s)" % ranks)
            ax.plot(m, [float(r["neighbors_s"]) for r in sel], "^" + style, label="neighbours, %s rank(s)" % ranks)
        ax.set_xlabel("horizon ratio m")
        ax.set_ylabel("seconds (median)")
        ax.set_yscale("log")
        ax.set_title("%sD, all-PD grid, 1e6 nodes" % dim)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "assembly_vs_m.png"), dpi=110)
    out.append("![assembly against m](figures/assembly_vs_m.png)\n")
    if rows and "cell_list_s" in rows[0]:
        out.append("Neighbour search for general point sets (cell list, `kokkos_kernels/cell_list.cpp`) against the "
                   "grid stencil on the same points:\n")
        out.append("| dim | ranks | m | stencil s | cell list s | cell list / stencil |")
        out.append("|---|---|---|---|---|---|")
        for r in rows:
            out.append("| %s | %s | %s | %s | %s | %s |" % (r["dim"], r["ranks"], f(r["m"]), f(r["neighbors_s"]),
                       f(r["cell_list_s"]), f(r["cell_list_over_stencil"], "%.1f")))
        out.append("")


def solver_section(rows, out):
    out.append("## Solver: iterations and time against problem size\n")
    out.append("Command: `benchmarks/run_solver.sh` (the coupled Table 1 plate refined at m = 3, "
               "GMRES to 1e-8, one rank, medians of 3; one-level preconditioners only up to 1.2e5 dofs).\n")
    machine_lines(out, "solver")
    out.append("| spacing | dofs | preconditioner | iterations | solve s | total s | peak RSS MB | note |")
    out.append("|---|---|---|---|---|---|---|---|")
    for r in rows:
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (r["spacing"], r["dofs"], r["preconditioner"],
                   r["iterations"], r["solve_s"], r["total_s"], r["peak_rss_mb"], r["note"]))
    out.append("")
    fig, ax = plt.subplots(figsize=(6, 4))
    for prec in ["MueLu", "RILUK", "CHEBYSHEV"]:
        sel = [r for r in rows if r["preconditioner"] == prec and r["dofs"]]
        if sel:
            ax.loglog([float(r["dofs"]) for r in sel], [float(r["iterations"]) for r in sel], "o-", label=prec)
    ax.set_xlabel("dofs")
    ax.set_ylabel("GMRES iterations to 1e-8")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "solver_iterations.png"), dpi=110)
    out.append("![iterations against size](figures/solver_iterations.png)\n")


def models_section(rows, out):
    out.append("## Coupled versus PD only versus FEM only\n")
    out.append("Command: `benchmarks/run_models.sh` (the Table 1 plate at dx = 0.125, "
               "GMRES + MueLu to 1e-8, one rank, medians of 3).\n")
    machine_lines(out, "models")
    out.append("| model | dofs | bonds | nonzeros | assembly s | iterations | solve s | total s | peak RSS MB |")
    out.append("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (r["model"], r["dofs"], r.get("bonds", ""),
                   r.get("nnz", ""), r.get("assembly_s", ""), r["iterations"], r["solve_s"], r["total_s"],
                   r["peak_rss_mb"]))
    by = {r["model"]: r for r in rows if r["total_s"]}
    if "pd" in by and "coupled" in by:
        out.append("\nThe coupled model takes %.2fx the time and %.2fx the memory of PD everywhere "
                   "(%s of %s nonzeros)." % (
                       float(by["coupled"]["total_s"]) / float(by["pd"]["total_s"]),
                       float(by["coupled"]["peak_rss_mb"]) / float(by["pd"]["peak_rss_mb"]),
                       by["coupled"].get("nnz", "?"), by["pd"].get("nnz", "?")))
    out.append("")


def scaling_section(rows, out):
    out.append("## Scaling from 1 to 2 ranks\n")
    out.append("Command: `benchmarks/run_scaling.sh` (the coupled plate at dx = 0.08, "
               "about 1e6 dofs; weak: a plate twice as long on 2 ranks; medians of 5, assembly = neighbours + rows + Tpetra construction).\n")
    machine_lines(out, "scaling")
    out.append("| kind | ranks | dofs | iterations | assembly s | solve s | total s | peak RSS MB per rank |")
    out.append("|---|---|---|---|---|---|---|---|")
    for r in rows:
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (r["kind"], r["ranks"], r["dofs"], r["iterations"],
                   r.get("assembly_s", ""), r["solve_s"], r["total_s"], r["peak_rss_mb"]))
    strong = {r["ranks"]: r for r in rows if r["kind"] == "strong" and r["total_s"]}
    if "1" in strong and "2" in strong:
        a1, a2 = float(strong["1"]["assembly_s"]), float(strong["2"]["assembly_s"])
        t1, t2 = float(strong["1"]["total_s"]), float(strong["2"]["total_s"])
        out.append("\nStrong scaling 1 -> 2 ranks: assembly %.2fx, end to end %.2fx. (The assembly of this "
                   "mostly-FEM plate is small beside its fixed costs - Tpetra's column map and import "
                   "construction, which communicate; the all-PD assembly benchmark above scales 1.9x.)" % (a1 / a2, t1 / t2))
    out.append("")
    # What the ghost counts predict for many ranks: rows are split in bands by node id.
    out.append("### Ghost nodes and messages at scale (prediction)\n")
    out.append("fempd splits nodes in contiguous bands of node ids (rows of the grid). For an n x n PD "
               "grid with stencil radius R = 4 (m = 3), a band rank owns n^2/P nodes and imports 2 R n ghost "
               "nodes from at most 2 neighbours (more once a band is thinner than R rows). A 2D block split "
               "would import about 4 R n / sqrt(P) from 8 neighbours.\n")
    out.append("| grid | P | owned per rank | band ghosts | band ghosts / owned | band messages | block ghosts | block ghosts / owned |")
    out.append("|---|---|---|---|---|---|---|---|")
    R = 4
    for n in [1000, 10000]:
        for P in [64, 1024]:
            owned = n * n / P
            rows_per_rank = n / P
            band_ghosts = 2 * R * n
            band_msgs = 2 * max(1, math.ceil(R / rows_per_rank)) if rows_per_rank < R else 2
            block_ghosts = 4 * R * n / math.sqrt(P) + 4 * R * R
            out.append("| %d x %d | %d | %.0f | %.0f | %.2f | %d | %.0f | %.3f |" % (
                n, n, P, owned, band_ghosts, band_ghosts / owned, band_msgs, block_ghosts, block_ghosts / owned))
    out.append("\nBands stop paying off once n / P approaches R (1000 x 1000 on 1024 ranks: under one row per "
               "rank, more ghosts than owned nodes); a 2D block decomposition is the next step for that regime.\n")
    # 3D: bands are slabs of planes, each importing R planes of n^2 nodes from either side.
    out.append("In 3D a band is a slab of planes: an n x n x n grid's band rank owns n^3/P nodes and imports "
               "2 R n^2 ghost nodes, from 2 ceil(R / (n/P)) ranks once a slab is thinner than R planes. A block "
               "split into P boxes of side s = n / P^(1/3) would import at most 6 R s^2 + 12 R^2 s + 8 R^3 "
               "(faces, edges, corners of the box grown by R) from 26 neighbours. summary.json's `partition` "
               "reports the real counts of a run (`owned_nodes`, `ghost_nodes`, `neighbour_ranks` per rank; "
               "tests/model/test_partition_counts.cpp checks them against a brute-force walk of the families).\n")
    out.append("| grid | P | owned per rank | band ghosts | band ghosts / owned | band messages | block ghosts | block ghosts / owned |")
    out.append("|---|---|---|---|---|---|---|---|")
    for n in [100, 1000]:
        for P in [64, 1024]:
            owned = n ** 3 / P
            planes_per_rank = n / P
            band_ghosts = 2 * R * n * n
            band_msgs = 2 * math.ceil(R / planes_per_rank) if planes_per_rank < R else 2
            side = n / P ** (1.0 / 3.0)
            block_ghosts = 6 * R * side * side + 12 * R * R * side + 8 * R ** 3
            out.append("| %d^3 | %d | %.0f | %.0f | %.2f | %d | %.0f | %.3f |" % (
                n, P, owned, band_ghosts, band_ghosts / owned, band_msgs, block_ghosts, block_ghosts / owned))
    out.append("\nIn 3D bands fail much sooner: 100^3 on 64 ranks imports five times its owned nodes from 6 ranks "
               "(the figure issue #12 gives; a block split: 1.3 times), and on 1024 ranks 82 times from 82 ranks. fempd still "
               "splits by bands; the block partition (a Tpetra map over boxes of the grid) is open (issue #12).\n")


def interpolate_time(curve, error):
    """Run time at which a model reaches `error`, by log-log interpolation of its
    (time, error) points; None outside them."""
    pts = sorted((float(r["displacement_error"]), float(r["total_s"])) for r in curve)
    for (e0, t0), (e1, t1) in zip(pts, pts[1:]):
        if e0 <= error <= e1 and e0 > 0:
            w = math.log(error / e0) / math.log(e1 / e0) if e1 != e0 else 0.0
            return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
    return None


def accuracy_section(rows, out):
    out.append("## Run time against error\n")
    out.append("Command: `benchmarks/run_accuracy.sh`. 1D: case (c) of Table 3, delta = 0.06 / 2^k at m = 3. 2D: the "
               "Table 1 plate refined at m = 3 as a coupled model (moment rule and PA-HHB), PD everywhere (moment "
               "rule) and FEM only; the error is that of the deflection w = v(40, 20) - (v(20, 20) + v(60, 20)) / 2 "
               "(the neutral axis at mid-span, in the PD box, relative to its quarter points: a single node's v "
               "drifts like log(1/dx) beside point loads and supports, benchmarks/sweep.py) against the converged "
               "elastic value (Richardson's extrapolation of FEM-only runs at dx = 0.0625 "
               "and 0.03125). One rank; run time of the whole run.\n")
    machine_lines(out, "accuracy")
    out.append("| case | spacing | dofs | horizon | total s | e_r | displacement error |")
    out.append("|---|---|---|---|---|---|---|")
    for r in rows:
        out.append("| %s | %s | %s | %s | %s | %s | %s |" % (r["case"], f(r["spacing"]), r.get("dofs", ""),
                   f(r["horizon"]), r["total_s"], f(r["e_r"]), f(r["displacement_error"])))
    out.append("")
    coupled = [r for r in rows if r["case"] == "plate2d_coupled_moment"]
    pd = [r for r in rows if r["case"] == "plate2d_pd_moment"]
    if coupled and pd:
        # For each PD-everywhere run: the time the coupled model needs for the same
        # error (log-log interpolation), or, where even its coarsest run is more
        # accurate, that run's time (a bound: the coupled model is cheaper still).
        coarsest = max(coupled, key=lambda r: float(r["displacement_error"]))
        cells = []
        for r in sorted(pd, key=lambda r: float(r["spacing"]), reverse=True):
            e, t = float(r["displacement_error"]), float(r["total_s"])
            tc = interpolate_time(coupled, e)
            if tc is None and e > float(coarsest["displacement_error"]):
                tc, bound = float(coarsest["total_s"]), ">= "
                how = "coarsest coupled run (dx = %s, error %s)" % (f(coarsest["spacing"]), f(coarsest["displacement_error"]))
            else:
                bound, how = "", "interpolated"
            cells.append([f(r["spacing"]), f(e), f(t), f(tc) if tc else "", how if tc else "",
                          (bound + f(t / tc, "%.3g")) if tc else ""])
        out.append("PD everywhere against the coupled model (moment rule) at equal deflection error:\n")
        table(out, ["PD dx", "PD error", "PD s", "coupled s", "coupled time from", "PD / coupled"], cells)

        def per_halving(case, finest_spacing=0.0):
            sel = sorted((r for r in rows if r["case"] == case and float(r["spacing"]) > finest_spacing),
                         key=lambda r: float(r["spacing"]))
            if len(sel) < 2:
                return None
            return float(sel[1]["displacement_error"]) / float(sel[0]["displacement_error"])
        hhb = [r for r in rows if r["case"] == "plate2d_coupled_hhb"]
        finest = min(coupled, key=lambda r: float(r["spacing"]))
        out.append("What it shows: the coupled model is cheaper than PD everywhere at every error PD everywhere "
                   "reaches here. PD everywhere's error falls by only %.2fx per halving of dx (first order, as the "
                   "surface effect of PD along the whole plate boundary does), while the coupled model keeps PD "
                   "inside the box. "
                   "With the moment rule the coupled error falls by %.2fx per halving (dx^2, like FEM's %.2fx) to "
                   "%s at dx = %s; with PA-HHB it stops at about %s, the size of its out-of-balance e_r. (The "
                   "FEM-only run at dx = 0.0625 is one of the two reference runs: its error there is the "
                   "extrapolation's own estimate.)\n" % (
                       per_halving("plate2d_pd_moment"), per_halving("plate2d_coupled_moment"),
                       per_halving("plate2d_fem", 0.07) or float("nan"), f(finest["displacement_error"]),
                       f(finest["spacing"]),
                       f(min(float(r["displacement_error"]) for r in hhb)) if hhb else "n/a"))
        corrected = sorted((r for r in rows if r["case"] == "plate2d_pd_moment_corrected"),
                           key=lambda r: float(r["spacing"]), reverse=True)
        if corrected:
            plain = {float(r["spacing"]): float(r["displacement_error"]) for r in pd}
            ratios = ", ".join("%s at dx = %s" % (f(plain[float(r["spacing"])] / float(r["displacement_error"]), "%.2f"),
                                                  f(r["spacing"]))
                               for r in corrected if float(r["spacing"]) in plain)
            out.append("With `peridynamics.surface_correction: energy` (plate2d_pd_moment_corrected; docs/theory.md, "
                       "\"The surface correction\") PD everywhere's error is smaller by a factor of %s, and falls by %.2fx per "
                       "halving: still first order, as the boundary layer at the point loads and supports stays.\n"
                       % (ratios, per_halving("plate2d_pd_moment_corrected") or float("nan")))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    bar = [r for r in rows if r["case"] == "bar1d_c"]
    if bar:
        axes[0].loglog([float(r["total_s"]) for r in bar], [abs(float(r["e_r"])) for r in bar], "o-")
        for r in bar:
            axes[0].annotate("delta=%s" % f(r["horizon"]), (float(r["total_s"]), abs(float(r["e_r"]))), fontsize=7)
        axes[0].set_xlabel("run time s")
        axes[0].set_ylabel("|e_r|")
        axes[0].set_title("1D case (c): delta refinement at m = 3")
        axes[0].grid(True, which="both", alpha=0.3)
    for case, style in [("plate2d_coupled_moment", "o-"), ("plate2d_coupled_hhb", "^:"),
                        ("plate2d_pd_moment", "d-."), ("plate2d_pd_moment_corrected", "v-."),
                        ("plate2d_fem", "s--")]:
        sel = [r for r in rows if r["case"] == case]
        if sel:
            axes[1].loglog([float(r["total_s"]) for r in sel], [float(r["displacement_error"]) for r in sel], style,
                           label=case.replace("plate2d_", ""))
    axes[1].set_xlabel("run time s")
    axes[1].set_ylabel("relative error of the deflection w")
    axes[1].set_title("2D plate: dx refinement at m = 3")
    axes[1].grid(True, which="both", alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "time_vs_error.png"), dpi=110)
    out.append("![run time against error](figures/time_vs_error.png)\n")


def memory_section(rows, out):
    out.append("## Matrix-free imposed-displacement runs\n")
    out.append("Command: `benchmarks/run_memory.sh` (the quadratic patch test on a 20 x 10 plate at dx = 0.02, "
               "about 1e6 dofs, one rank, medians of 3; coupled (the scene's PD box, 12 % of the plate) or PD "
               "everywhere; bond-based or state-based (`peridynamics.model: lps`) PD; `job.matrix_free` true "
               "against false).\n")
    machine_lines(out, "memory")
    table(out, ["PD model", "region", "matrix-free", "dofs", "bonds", "nonzeros", "total s", "peak RSS MB", "e_r x"],
          [[r.get("pd_model", "bond"), r.get("region", "coupled"), r["matrix_free"], r["dofs"], r["bonds"], r["nnz"],
            r["total_s"], r["peak_rss_mb"], f(r["e_r_x"])] for r in rows])
    groups = {}
    for r in rows:
        groups.setdefault((r.get("pd_model", "bond"), r.get("region", "coupled")), {})[r["matrix_free"]] = r
    for (pd_model, region), by in groups.items():
        if "true" in by and "false" in by:
            out.append("- %s, %s: matrix-free takes %.2fx the peak memory and %.2fx the time of the assembled path."
                       % (pd_model, region, float(by["true"]["peak_rss_mb"]) / float(by["false"]["peak_rss_mb"]),
                          float(by["true"]["total_s"]) / float(by["false"]["total_s"])))
    out.append("\nImposed-displacement jobs therefore default to matrix-free (`job.matrix_free: true`) for both models; "
               "static solves need the stored matrix (MueLu). The patch field u = x^2, v = x y probes only the lattice "
               "sum S_xxxx + S_xxyy, which the state-based rows' normalisation by m makes exact for any weights: hence "
               "the LPS e_r at round-off with the scene's PA-HHB (a general quadratic field shows the PA-HHB error, "
               "tests/app/test_state_based.cpp).")
    out.append("")


def estimate_section(rows, out):
    out.append("## Memory: the estimate against the peak\n")
    out.append("Command: `benchmarks/run_estimate.sh` (benchmarks/estimate_study.py: each scene on 2 ranks; fracture "
               "scenes through their first load factors, past their first broken bonds). \"estimated\": what fempd "
               "predicts before allocating anything and refuses a run by (src/model/resource_estimate.cpp; `validate` "
               "prints it, summary.json keeps it as memory.estimated_mb); \"peak\": the largest resident memory a "
               "rank reached (memory.peak_rss_mb), both the larger of rank 0's and the others'.\n")
    machine_lines(out, "estimate")
    table(out, ["case", "dim", "nodes", "PD nodes", "bonds", "nonzeros", "broken bonds", "estimated MB", "peak MB",
                "estimated / peak"],
          [[r["case"], r["dim"], r["nodes"], r["pd_nodes"], r["bonds"], r["nnz"], r["broken_bonds"], r["estimated_mb"],
            r["peak_mb"], r["estimate_over_peak"]] for r in rows])


def three_d_section(rows, out):
    out.append("## 3D: the coupled block\n")
    out.append("Command: `benchmarks/run_3d.sh` (inputs/beam3d_coupled.yaml: a 40 x 14 x 14 block on two line "
               "supports under two forces, 8-node hexahedra with a PD box of bond-based PD, m = 3, at three "
               "spacings, moment-matched weights against PA-HHB; GMRES + MueLu with the six rigid-body modes, "
               "2 ranks; times per phase from summary.json, peak memory per rank).\n")
    machine_lines(out, "three_d")
    table(out, ["dx", "rule", "dofs", "nonzeros", "iterations", "e_r z", "assembly s", "solve s", "total s",
                "peak RSS MB per rank"],
          [[r["spacing"], r["rule"], r["dofs"], r["nnz"], r["iterations"], f(r["e_r_z"]), r["assembly_s"],
            r["solve_s"], r["total_s"], r["peak_rss_mb"]] for r in rows])
    by = {}
    for r in rows:
        by.setdefault(r["rule"], []).append(r)
    for rule, rs in by.items():
        ratios = ["%.2f" % (float(a["e_r_z"]) / float(b["e_r_z"])) for a, b in zip(rs, rs[1:])]
        its = [int(r["iterations"]) for r in rs]
        out.append("- %s: e_r falls by %s per halving of dx; iterations %s (%.2fx from %s to %s dofs)."
                   % (rule, ", ".join(ratios), ", ".join(map(str, its)), max(its) / min(its), rs[0]["dofs"],
                      rs[-1]["dofs"]))
    out.append("- The assembly time of the first run at each size includes the memory the host hands back to a "
               "process (benchmarks/notes.md, the peer study): run one after the other at dx = 0.25, moment and "
               "PA-HHB each assembled in 0.28 s (the first run 1.41 s). The weights cost nothing per run.")
    out.append("")


def output_section(rows, out):
    out.append("## Output\n")
    out.append("Command: `benchmarks/run_output.sh` (the coupled Table 1 plate at dx = 0.08, about 1e6 dofs, on 2 "
               "ranks, GMRES + MueLu; each format alone; medians of 3 runs). Output time: the result files but "
               "summary.json, slowest rank (`timing_s.output`). Formats: docs/output.md.\n")
    machine_lines(out, "output")
    table(out, ["format", "dofs", "ranks", "solve s", "output s", "output / solve"],
          [[r["format"], r["dofs"], r["ranks"], r["solve_s"], r["output_s"], r["output_over_solve"] or r["note"]]
           for r in rows])


def crack_section(rows, out):
    out.append("## A centre crack against fracture mechanics\n")
    out.append("Command: `benchmarks/run_crack.sh` (inputs/plate2d_precrack.yaml: a crack 2a = 2 in a 20 x 20 plate "
               "under remote tension 1, E = 1, plane stress, m = 3, moment-matched weights, at each spacing with the "
               "node rows half a spacing off the crack line; 2 ranks, GMRES + MueLu; medians of 3). Opening "
               "v(0, dx/2) - v(0, -dx/2) against Westergaard's 4 sigma a / E times Tada's finite-width factor "
               "1.0056 (a / b = 0.1). docs/cracks.md discusses it.\n")
    machine_lines(out, "crack")
    table(out, ["model", "dx", "dofs", "broken bonds", "opening", "LEFM", "error", "solve s", "total s"],
          [[r["model"], r["dx"], r["dofs"], r["broken_bonds"], f(r["opening"], "%.5g"), f(r["lefm"], "%.5g"),
            f(r["rel_error"], "%+.2e") if r["rel_error"] else r["note"], f(r["solve_s"]), f(r["total_s"])]
           for r in rows])


def resolve_section(rows, out):
    out.append("## Re-solves after a breaking round\n")
    out.append("Command: `benchmarks/run_resolve.sh` (benchmarks/bench_resolve.cpp: inputs/plate2d_fracture.yaml, the "
               "coupled centre-cracked plate, at three spacings, 2 ranks, GMRES + MueLu, relative tolerance 1e-10). "
               "At the load factor where the most stretched bond reaches 1.02 s0, one round breaks every bond past "
               "s0; then, alternating, medians of 5: a fresh solve of the new system (new MueLu hierarchy, zero "
               "start), the re-solve at the solver's tolerance (warm start from the state before the round, the "
               "unbroken matrix's hierarchy), and the same re-solve at fracture.round_tolerance (\"loose\"), which "
               "is what the load stepping does between a step's rounds (it continues one to the solver's tolerance "
               "before a decision the loose state cannot take and at every step's end: "
               "src/results/fracture_result.hpp). \"starts at\": the true relative residual of the re-solve's "
               "starting point (the tolerance is relative to the load, as in every solve). Every solve passes the "
               "true-residual check; the tight ones agree to the solver's accuracy. \"loose s/s0 error\": the "
               "largest change of a bond's s / s0 from the loose re-solve to the fresh solution; \"undecided\": "
               "bonds the loose state leaves within the decision margin (1e-3) of s0. docs/fracture.md discusses it.\n")
    machine_lines(out, "resolve")
    table(out, ["dofs", "bonds broken", "fresh s", "of which setup s", "fresh iterations", "re-solve s",
                "re-solve iterations", "re-solve starts at", "re-solve / fresh", "round tolerance", "loose s",
                "loose iterations", "loose / fresh", "loose s/s0 error", "undecided"],
          [[r["dofs"], r["broken"], f(r["fresh_s"]), f(r["setup_s"]), r["fresh_iterations"], f(r["resolve_s"]),
            r["resolve_iterations"], f(r.get("start_residual"), "%.1e"), f(r["ratio"], "%.2f"),
            f(r.get("round_tolerance"), "%.0e"), f(r.get("loose_s")), r.get("loose_iterations", ""),
            f(r.get("loose_ratio"), "%.2f"), f(r.get("loose_stretch_error"), "%.1e"),
            r.get("loose_undecided", "")] for r in rows])


def round_tolerance_section(rows, out):
    out.append("## Loose re-solves on whole runs\n")
    out.append("Command: `benchmarks/run_round_tolerance.sh` (benchmarks/round_tolerance_study.py: each fracture "
               "scene on 2 ranks, once with every solve at the solver's tolerance (`--set "
               "fracture.round_tolerance=1e-10`) and once with the default round tolerance, which solves the "
               "re-solves between a step's rounds loosely and continues them to 1e-10 before a decision they "
               "cannot take and at every step's end: src/results/fracture_result.hpp). Wall: summary.json "
               "timing_s.total, one run each. \"largest change\": the largest change of a bond's s / s0 a "
               "continuation made (the loose states' measured error); \"margin\": the decision margin at the end "
               "(10x that, at least 1e-3). \"same path\": every step broke the same bonds in the same rounds. "
               "docs/fracture.md, \"Re-solves\", discusses it.\n")
    machine_lines(out, "round_tolerance")
    table(out, ["case", "dofs", "steps", "rounds", "bonds broken", "tight s", "loose s", "loose / tight",
                "tight iterations", "loose iterations", "continuations", "largest change", "margin",
                "fell back at step", "peak (loose / tight - 1)", "same path"],
          [[r["case"], r["dofs"], r["steps"], r["rounds"], r["broken_bonds"], f(r["tight_s"]), f(r["loose_s"]),
            f(r["time_ratio"], "%.2f"), r["tight_iterations"], r["loose_iterations"], r["continuations"],
            f(r["largest_change"], "%.1e"), f(r["margin"], "%.1e"), r["dropped_step"] or "-",
            f(float(r["loose_peak"]) / float(r["tight_peak"]) - 1, "%.1e"), r["same_path"]] for r in rows])


def fracture_cost_section(rows, out):
    out.append("## Crack growth: coupled against PD everywhere\n")
    out.append("Command: `benchmarks/run_fracture_cost.sh` (benchmarks/fracture_cost_study.py: "
               "inputs/plate2d_fracture.yaml, the centre-cracked plate, to complete failure on 2 ranks; the coupled "
               "model's PD band |y| <= w (0.55 at dx = 0.1, 0.525 at 0.05); `coarse`: the same with "
               "`regions.fem_coarsening` (k x k cells one element away from the band, src/model/fem_coarsening.hpp); "
               "against `parameters.model=pd`, the models "
               "alternating; times are medians of \"runs\" whole runs, summary.json's). Peak: the largest grip "
               "force against LEFM's 0.11347 (Feddersen). Rounds, iterations and setups: history.csv's sums. "
               "docs/fracture.md discusses it.\n")
    machine_lines(out, "fracture_cost")
    table(out, ["dx", "model", "dofs", "solved dofs", "PD nodes", "nonzeros", "solved nonzeros", "runs", "wall s",
                "assembly s", "solve s", "peak MB", "peak / LEFM", "broken bonds", "rounds", "iterations", "setups"],
          [[r["dx"], r["model"], r["dofs"], r.get("solved_dofs", r["dofs"]), r["pd_nodes"], r["nnz"],
            r.get("solved_nnz", r["nnz"]), r["repeats"], f(r["wall_s"]), f(r["assembly_s"]),
            f(r["solve_s"]), f(r["peak_rss_mb"]), f(r["peak_over_lefm"], "%.4f"), r["broken_bonds"], r["rounds"],
            r["iterations"], r["setups"]] for r in rows])
    by = {(r["dx"], r["model"]): r for r in rows}
    for dx in sorted({r["dx"] for r in rows}, key=float, reverse=True):
        p = by.get((dx, "pd"))
        for name in ("coupled", "coarse"):
            c = by.get((dx, name))
            if c and p:
                out.append("- dx = %s: the %s model takes %.2fx the wall time and %.2fx the peak memory of PD "
                           "everywhere (%.1fx faster); peaks %.4f and %.4f of LEFM (%.2f %% apart)." % (
                               dx, name, float(c["wall_s"]) / float(p["wall_s"]),
                               float(c["peak_rss_mb"]) / float(p["peak_rss_mb"]),
                               float(p["wall_s"]) / float(c["wall_s"]),
                               float(c["peak_over_lefm"]), float(p["peak_over_lefm"]),
                               100 * abs(float(c["peak_over_lefm"]) / float(p["peak_over_lefm"]) - 1)))
    out.append("")


def centre_crack_figures(r):
    """A centre_crack_convergence.py row's growth bracket and peak over LEFM's load, the
    peak's error, then its broken bonds, rounds, wall time and peak memory."""
    lo, hi = json.loads(r["growth_bracket"]) if r["growth_bracket"] not in ("", "None") else (float("nan"),) * 2
    lefm = float(r["peak_load"]) / float(r["peak_over_lefm"])
    return ["(%.3f, %.3f]" % (lo / lefm, hi / lefm), f(r["peak_over_lefm"], "%.4f"),
            "%+.1f %%" % (100 * (float(r["peak_over_lefm"]) - 1)), r["broken_bonds"], r["rounds"], f(r["wall_s"]),
            f(r["peak_rss_mb"])]


def growth_calibration_section(rows, out):
    out.append("## Crack growth: calibrating s0 for growth\n")
    out.append("Command: `benchmarks/run_growth_calibration.sh`. First the stable strip "
               "(inputs/strip2d_stable_crack.yaml, benchmarks/growth_dissipation.py, coupled, moment-matched "
               "weights, 2 ranks): the dissipated energy (external work - stored energy, history.csv) over G0 times "
               "the new crack area, at the end (total R) and as the slope against the tip over the steps past two "
               "horizons from the pre-crack (steady R), at m = 2 to 5 and, in 3D, on the strip as a slab "
               "(inputs/strip3d_stable_crack.yaml). Then the centre-cracked plate (inputs/plate2d_fracture.yaml, "
               "benchmarks/centre_crack_convergence.py, coupled, 120 load steps, 2 ranks) with the classical s0 and "
               "with `fracture.dissipation_ratio` = R: the peak grip force and the growth bracket (the last load "
               "with no broken bond, the elastic load of the first step with one) against LEFM's 0.11347. "
               "docs/fracture.md (\"Calibrating s0 for growth\") discusses it.\n")
    machine_lines(out, "growth_calibration")
    out.append("total and steady R by the tip's advance; by the crack area: the same with history.csv's "
               "crack_area (every broken bond counted as crack) in place of the tip's advance times the "
               "thickness.\n")
    table(out, ["strip", "dim", "dx", "s0", "tip at lambda = 1", "crack area", "dissipated", "total R", "steady R",
                "total R by area", "steady R by area", "wall s"],
          [[r["label"], r.get("dim", "2"), r["dx"], f(r["s0"], "%.4f")] +
           # A crack that grew (by area) but not along y = 0, where the tip is looked for, has left its line.
           (["off y = 0"] if r["steady_R"] == "nan" and r.get("steady_R_area", "nan") != "nan" else
            [f(r["tip_end"], "%.3f")]) +
           [f(r.get("crack_area_end", "nan"), "%.3f"), f(r["dissipated_end"], "%.5f")] +
           (["", ""] if r["steady_R"] == "nan" and r.get("steady_R_area", "nan") != "nan" else
            [f(r["total_R"], "%.3f"), f(r["steady_R"], "%.3f")]) +
           [f(r.get("total_R_area", "nan"), "%.3f"), f(r.get("steady_R_area", "nan"), "%.3f"), f(r["wall_s"])]
           for r in rows])
    plate = load("centre_crack_convergence")
    if plate:
        cells = []
        for r in plate:
            fig = centre_crack_figures(r)  # the peak step goes between the peak and the bonds
            cells.append([r["dx"], r.get("pd_model", "bond"), r["calibration"], r["dissipation_ratio"]] + fig[:3] +
                         [r["peak_step"]] + fig[3:])
        table(out, ["dx", "model", "s0", "R", "growth starts (/ LEFM)", "peak / LEFM", "peak error", "peak step",
                    "broken bonds", "rounds", "wall s", "peak MB"], cells)


def set_value(r, key, default=None):
    """The value a strip row's `sets` (its --set overrides) gave `key`, else `default`."""
    for item in r["sets"].split(" "):
        if item.startswith(key + "="):
            return item.split("=", 1)[1]
    return default


def strip_R(r):
    """The R measured_dissipation.cpp tabulates: the mean of the total and steady R."""
    return (float(r["total_R"]) + float(r["steady_R"])) / 2


def in_plane_nu(r):
    """A strip row's in-plane Poisson ratio: nu, or nu / (1 - nu) in plane strain."""
    nu = float(set_value(r, "material.nu"))
    return nu / (1 - nu) if set_value(r, "material.plane", "stress") == "strain" else nu


def line_through(a, b, x):
    """The value at x of the line through the points a and b, each (x, R)."""
    return a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1])


def neighbour_line(a, b, x, R):
    """The two cells of a leave-one-out check: R at x from the line through the points a
    and b (each (x, R)), and its error against the measured R."""
    guess = line_through(a, b, x)
    return ["%.4f" % guess, "%+.2f %%" % (100 * (guess / R - 1))]


def measured_plate_table(out, plate, intro):
    """centre_crack_convergence.py rows run with `--ratio measured`, under `intro`."""
    if not plate:
        return
    out.append(intro)
    cells = [[r["dx"], r["pd_model"], f(r["dissipation_ratio"], "%.4g")] + centre_crack_figures(r) for r in plate]
    table(out, ["dx", "model", "R", "growth starts (/ LEFM)", "peak / LEFM", "peak error", "broken bonds", "rounds",
                "wall s", "peak MB"], cells)


def lps_lattices_section(rows, out):
    out.append("## Crack growth: the state-based R in plane strain and at m = 2, 4, 5\n")
    out.append("Command: `benchmarks/run_lps_dissipation.sh lattices`. The strip of the section above (dx = 0.05, "
               "coupled, 2 ranks; the PD band 0.35 at m = 2, 3, 0.55 at m = 4, 0.65 at m = 5). A 2D state-based "
               "lattice is set by its in-plane Poisson ratio nu_2D (nu in plane stress, nu / (1 - nu) in plane "
               "strain; kokkos_kernels/lps_law.hpp): plane strain measures nu_2D past 0.45, to 0.818 (nu = 0.45). "
               "crack / tip: the crack area by its broken bonds over the tip's advance (total R over total R by "
               "area). The bond-based lattice's straight crack at the same m reads 1.027, 1.056, 1.055, 1.064 at "
               "m = 2, 3, 4, 5; where a row exceeds its m's by more than 3 %, bonds break beside the line (the "
               "crack stays on it, mirror-symmetric: docs/fracture.md) and the row is left out of "
               "src/scene/measured_dissipation.cpp (`in table`). line / R - 1: "
               "each inner tabulated nu_2D left out, the line through its neighbours against its R. The m = 3 "
               "rows at nu_2D <= 0.45 are the section above's. The first two rows check the in-plane rule: plane "
               "strain at nu = 0.25 with E = 1 - nu^2 is the plane-stress lattice at nu = 1/3, and at nu = 0.3 "
               "(nu_2D = 0.4286) it lies on the plane-stress line.\n")
    machine_lines(out, "lps_lattices")
    checks = [r for r in rows if r["label"].startswith("check:")]
    stress_m3 = sorted((float(set_value(r, "material.nu")), r) for r in load("lps_dissipation") or [])
    cells = []
    for r in checks:
        nu2 = in_plane_nu(r)
        near = min(stress_m3, key=lambda p: abs(p[0] - nu2)) if stress_m3 else None
        if near and abs(near[0] - nu2) < 1e-9:
            ref, what = strip_R(near[1]), "plane stress at nu = %.4g" % near[0]
        else:
            lo = max((p for p in stress_m3 if p[0] < nu2), key=lambda p: p[0])
            hi = min((p for p in stress_m3 if p[0] > nu2), key=lambda p: p[0])
            ref = line_through((lo[0], strip_R(lo[1])), (hi[0], strip_R(hi[1])), nu2)
            what = "the plane-stress line between %.4g and %.4g" % (lo[0], hi[0])
        cells.append([r["label"][len("check: "):], "%.4f" % nu2, "%.6f" % strip_R(r), what, "%.6f" % ref,
                      "%+.2g" % (strip_R(r) / ref - 1)])
    table(out, ["check", "nu_2D", "R", "against", "its R", "R / it - 1"], cells)

    def spread(r):
        return float(r["total_R"]) / float(r["total_R_area"])

    # The bond-based lattice's straight crack at the same m and dx ("Crack growth:
    # calibrating s0 for growth").
    bond = {int(float(r["m"])): spread(r) for r in load("growth_dissipation") or []
            if r["model"] == "bond" and r["dx"] == "0.05" and r["label"] == "bond m=%d" % int(float(r["m"]))}
    lattices = {}
    for r in [r for r in rows if not r["label"].startswith("check:")] + [r for _, r in stress_m3]:
        strain = set_value(r, "material.plane", "stress") == "strain"
        m = int(float(r["m"]))
        lattices.setdefault(m, []).append((in_plane_nu(r), float(set_value(r, "material.nu")), strain, r))
    cells = []
    for m in sorted(lattices):
        pts = sorted(lattices[m], key=lambda p: p[0])
        kept = [p for p in pts if m in bond and spread(p[3]) <= 1.03 * bond[m]]
        for p in pts:
            nu2, nu, strain, r = p
            line = ["", ""]
            if p in kept and 0 < kept.index(p) < len(kept) - 1:
                a, b = kept[kept.index(p) - 1], kept[kept.index(p) + 1]
                line = neighbour_line((a[0], strip_R(a[3])), (b[0], strip_R(b[3])), nu2, strip_R(r))
            cells.append([m, "strain" if strain else "stress", "%.4g" % nu, "%.4g" % nu2, f(r["s0"], "%.5f"),
                          f(r["tip_end"], "%.3f"), f(r["total_R"], "%.4f"), f(r["steady_R"], "%.4f"),
                          "%.4f" % strip_R(r), "%.4f" % spread(r), "yes" if p in kept else "no"] + line +
                         [f(r["wall_s"])])
    table(out, ["m", "plane", "nu", "nu_2D", "s0", "tip at lambda = 1", "total R", "steady R", "R", "crack / tip",
                "in table", "R from the neighbours' line", "line / R - 1", "wall s"], cells)
    measured_plate_table(out, load("lps_lattice_plates"),
                         "Then the centre-cracked plate (benchmarks/centre_crack_convergence.py `--ratio measured`, "
                         "coupled, 120 load steps, 2 ranks) in plane strain (LEFM's load with E / (1 - nu^2)) and at "
                         "m = 4, with the R the table gives there:\n")


def lps_dissipation_section(rows, out):
    out.append("## Crack growth: the state-based lattice's R against nu\n")
    out.append("Command: `benchmarks/run_lps_dissipation.sh`. The stable strip of \"Crack growth: calibrating s0 for "
               "growth\" (dx = 0.05, coupled, moment-matched weights, 2 ranks) with state-based PD in plane stress "
               "at m = 3, at nine Poisson ratios (FEM at the same nu). R is the mean of the total and the steady R "
               "by the tip's advance, the value src/scene/measured_dissipation.cpp holds for "
               "`fracture.dissipation_ratio: measured`; between the measured nu it takes the line through the two "
               "neighbours. The last columns test that line: each inner nu left out, R from its neighbours' line "
               "against the measured one.\n")
    machine_lines(out, "lps_dissipation")
    pts = sorted((float(set_value(r, "material.nu", "nan")), r) for r in rows)
    R = [strip_R(r) for _, r in pts]
    cells = []
    for k, (nu, r) in enumerate(pts):
        line = ["", ""]
        if 0 < k < len(pts) - 1:
            line = neighbour_line((pts[k - 1][0], R[k - 1]), (pts[k + 1][0], R[k + 1]), nu, R[k])
        cells.append(["%.4g" % nu, f(r["s0"], "%.5f"), f(r["tip_end"], "%.3f"), f(r["total_R"], "%.4f"),
                      f(r["steady_R"], "%.4f"), "%.4f" % R[k]] + line + [f(r["wall_s"])])
    table(out, ["nu", "s0", "tip at lambda = 1", "total R", "steady R", "R", "R from the neighbours' line",
                "line / R - 1", "wall s"], cells)
    measured_plate_table(out, load("lps_centre_crack"),
                         "Then the centre-cracked plate (inputs/plate2d_fracture.yaml, "
                         "benchmarks/centre_crack_convergence.py `--pd-model lps --nu NU --ratio measured`, coupled, "
                         "120 load steps, 2 ranks) at two nu the scene's own variant does not take, with the R the "
                         "table gives there:\n")


def threads_section(rows, out):
    out.append("## Threads against ranks (assembly kernels)\n")
    out.append("Command: `benchmarks/run_threads.sh` (2D all-PD grid of 1e6 nodes, m = 3, moment-matched weights; "
               "Kokkos 3.4 from Debian's source package built with OpenMP and with Threads by "
               "`scripts/kokkos_threads.sh`, the main build's Serial Kokkos, and `fempd_bench_assembly` on MPI "
               "ranks; rounds alternate the configurations, each figure the median over rounds of medians of 5). "
               "assembly = graph + values (Tpetra's wrap is not a kernel and is left out); x STREAM: against a "
               "STREAM write of the matrix's bytes by the same configuration in the same run.\n")
    machine_lines(out, "threads")
    base = {}
    for r in rows:
        if r["threads"] == "1" and r["ranks"] == "1":
            base[r["backend"]] = float(r["assembly_s"])
    table(out, ["backend", "threads", "ranks", "neighbours s", "graph s", "values s", "assembly s", "x STREAM",
                "refill s", "ordered apply s", "speed-up on 2"],
          [[r["backend"], r["threads"], r["ranks"], f(r["neighbors_s"]), f(r["graph_s"]), f(r["values_s"]),
            f(r["assembly_s"]), f(r["assembly_over_stream"]), f(r["refill_s"]),
            f(r["apply_s"]) if r["apply_s"] != "nan" else "-",
            f(base[r["backend"]] / float(r["assembly_s"]), "%.2f") if r["backend"] in base and
            (r["threads"] == "2" or r["ranks"] == "2") else ""]
           for r in rows])
    notes = os.path.join(ROOT, "benchmarks", "threads_notes.md")
    if os.path.exists(notes):
        out += [open(notes).read().strip(), ""]


def threads_program_section(rows, out):
    out.append("## The whole program on threads\n")
    out.append("Command: `benchmarks/run_threads_program.sh` (the coupled Table 1 plate at dx = 0.08, about 1e6 dofs, "
               "GMRES + MueLu, no output files; fempd built against Trilinos with OpenMP by "
               "`scripts/trilinos_threads.sh`, beside Debian's Serial build). Times from summary.json's `timing_s` "
               "(slowest rank); wall is the whole command.\n")
    machine_lines(out, "threads_program")
    table(out, ["build", "ranks", "threads", "dofs", "iterations", "relative residual", "imbalance y", "assembly s",
                "solve s", "total s", "wall s", "peak RSS MB (largest rank)"],
          [[r["build"], r["ranks"], r["threads"], r["dofs"], r["iterations"], r["relative_residual"], r["imbalance_y"],
            r["assembly_s"], r["solve_s"], r["total_s"], r["wall_s"], r["peak_rss_mb"]] for r in rows])


def peer_section(rows, out):
    out.append("## Peer solvers: PETSc on fempd's own matrix\n")
    out.append("Command: `benchmarks/run_peer.sh` (benchmarks/peer_petsc.py). The coupled Table 1 plate, one rank: "
               "fempd writes its constrained system (`output.matrix`), PETSc 3.18 (python3-petsc4py) solves the "
               "same matrix in the same run, alternating with fempd, each solve in a fresh process as fempd's is "
               "(medians of 3; BoomerAMG and MUMPS once), and every timed process, fempd's and PETSc's, started "
               "right after 2 GiB of memory was touched and freed (benchmarks/settle_memory.py: on this VM a "
               "process started after a large one freed its memory waits for the host to supply it again; "
               "benchmarks/notes.md). "
               "All GMRES(200), right-preconditioned, relative tolerance 1e-8; GAMG and BoomerAMG with block size "
               "2, GAMG with the rigid-body near-null space, BoomerAMG with nodal coarsening (6) and vector "
               "interpolation (3). Time: preconditioner setup and Krylov solve (fempd: `timing_s.solve`, which "
               "also holds its Dirichlet rows and true-residual check); every solution's true residual is shown.\n")
    machine_lines(out, "peer")
    table(out, ["dofs", "solver", "iterations", "setup s", "solve s", "true relative residual", "time / PETSc GAMG"],
          [[r["dofs"], r["solver"], r["iterations"], r["setup_s"], r["solve_s"], r["relative_residual"],
            r["over_gamg"]] for r in rows])
    # Where the difference sits: setup, and the cost of one iteration.
    for dofs in sorted({r["dofs"] for r in rows}, key=int):
        by = {r["solver"]: r for r in rows if r["dofs"] == dofs}
        g = by.get("PETSc GAMG")
        per = lambda r: (float(r["solve_s"]) - float(r["setup_s"])) / max(1, int(r["iterations"])) * 1e3
        for name in ["fempd GMRES + geometric multigrid", "fempd GMRES + MueLu"]:
            a = by.get(name)
            if not (a and g):
                continue
            out.append("At %s dofs %s takes %sx PETSc GAMG's time: setup %s s against %s s, then %s against %s "
                       "iterations at %.0f against %.0f ms each." % (dofs, name, a["over_gamg"], a["setup_s"],
                                                                       g["setup_s"], a["iterations"], g["iterations"],
                                                                       per(a), per(g)))
    out.append("")


def preconditioners_section(rows, out):
    out.append("## Preconditioner choices on the same matrix\n")
    out.append("Command: `benchmarks/run_peer.sh` (the same runs as the peer table). Each row: one of fempd's two "
               "multigrids with one choice changed (benchmarks/peer_petsc.py, CONFIGS). `geometric` is the 2D "
               "default (src/linalg/precond_geometric.cpp: the grid coarsened by two per level, linear "
               "interpolation, Galerkin coarse operators, Chebyshev smoother of degree 2 on [lambda_max / 7, "
               "lambda_max], coarsest level of at most 400 dofs by dense LU), changed through "
               "`solver.multigrid` or `solver.belos`; `muelu` is "
               "src/linalg/precond_muelu.cpp (smoothed aggregation, Chebyshev of degree 2, coarse level "
               "smoothed), changed through `solver.muelu`; `muelu_sgs_1` is its earlier default. Medians of 3. "
               "The same configuration varied by up to 40 % between runs of this study on this VM: read "
               "differences under 15 % as noise.\n")
    machine_lines(out, "peer")
    table(out, ["dofs", "configuration", "iterations", "setup s", "solve s"],
          [[r["dofs"], r["config"], r.get("iterations", ""), r.get("setup_s", ""), r.get("solve_s", "") or r.get("note", "")]
           for r in rows])
    notes = os.path.join(ROOT, "benchmarks", "preconditioner_notes.md")
    if os.path.exists(notes):
        out += ["", open(notes).read().strip(), ""]


def fit_slope(xs, ys):
    """Least-squares slope of log y against log x."""
    lx = [math.log(x) for x in xs]
    ly = [math.log(abs(y)) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    den = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / den if den > 0 else float("nan")


def write_balance(rows):
    """docs/balance.md: the balanced-coupling study."""
    out = ["# Balanced coupling in 2D: out-of-balance error per partial-volume rule", "",
           "Generated by `benchmarks/run_balance.sh` (then `benchmarks/report.py`). The coupled plate of "
           "Table 1 (`inputs/plate2d_table1.yaml`: PD box x in [30, 50], y in [10, 30], plane stress, "
           "GMRES + MueLu to 1e-12 on 2 ranks); e_r = (sum F_y + sum R_y) / |sum F_y|; the displacement "
           "error is that of the deflection w = v(40, 20) - (v(20, 20) + v(60, 20)) / 2 against its converged "
           "elastic value (Richardson's extrapolation of FEM-only runs at dx = 0.0625 and 0.03125; "
           "benchmarks/sweep.py says why not v at one node). "
           "`moment` is the moment-matched rule on PA-HHB (docs/theory.md, \"Balanced coupling\").", ""]
    machine_lines(out, "balance")
    fixed_m = [r for r in rows if r["kind"] == "fixed_m" and r["e_r"]]
    out += ["## e_r against dx at fixed m", "",
            "| m | rule | dx = " + " | dx = ".join(sorted({r["spacing"] for r in fixed_m}, key=float, reverse=True)) +
            " | slope (log-log) | ratio at the finest pair |", "|---|---|" + "---|" * (len({r["spacing"] for r in fixed_m}) + 2)]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), sharey=True)
    for k, m in enumerate(sorted({r["m"] for r in fixed_m}, key=float)):
        ax = axes[min(k, 2)]
        for rule in ["fa", "hhb", "pdlammps", "ac", "moment"]:
            sel = sorted([r for r in fixed_m if r["m"] == m and r["rule"] == rule], key=lambda r: -float(r["spacing"]))
            if not sel:
                continue
            dx = [float(r["spacing"]) for r in sel]
            e = [abs(float(r["e_r"])) for r in sel]
            slope = fit_slope(dx, e)
            ratio = e[-2] / e[-1] if len(e) > 1 else float("nan")
            out.append("| %s | %s | %s | %.2f | %.2f |" % (m, rule, " | ".join("%.3g (%ss)" % (v, r["total_s"]) for v, r in zip(e, sel)),
                                                      slope, ratio))
            ax.loglog(dx, e, "o-" if rule == "moment" else "s--", label="%s (slope %.2f)" % (rule, slope))
        ax.set_xlabel("dx")
        ax.set_title("m = %s" % m)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("|e_r|")
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "balance_er_vs_dx.png"), dpi=110)
    out += ["", "Each cell: |e_r| (run time of the whole run).", "", "![e_r against dx](figures/balance_er_vs_dx.png)", ""]
    fixed_d = [r for r in rows if r["kind"] == "fixed_delta" and r["e_r"]]
    if fixed_d:
        out += ["## e_r against m at fixed delta = 2", "", "| rule | m | dx | e_r | run time s | displacement error |",
                "|---|---|---|---|---|---|"]
        for r in fixed_d:
            out.append("| %s | %s | %s | %.3g | %s | %.3g |" % (r["rule"], r["m"], r["spacing"], float(r["e_r"]),
                                                             r["total_s"], float(r["displacement_error"])))
        out.append("")
    out += ["## Displacement accuracy and run time", "",
            "| m | rule | dx | displacement error | run time s | e_r |", "|---|---|---|---|---|---|"]
    for r in fixed_m:
        out.append("| %s | %s | %s | %.3g | %s | %.3g |" % (r["m"], r["rule"], r["spacing"], float(r["displacement_error"]),
                                                        r["total_s"], float(r["e_r"])))
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for rule in ["hhb", "ac", "moment"]:
        sel = [r for r in fixed_m if r["rule"] == rule and r["m"] == "3"]
        if sel:
            ax.loglog([float(r["total_s"]) for r in sel], [abs(float(r["e_r"])) for r in sel], "o-", label=rule)
    ax.set_xlabel("run time s (2 ranks)")
    ax.set_ylabel("|e_r|")
    ax.set_title("run time against out-of-balance, m = 3")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "balance_time_vs_er.png"), dpi=110)
    out += ["", "![run time against e_r](figures/balance_time_vs_er.png)", ""]
    extra = os.path.join(ROOT, "benchmarks", "balance_notes.md")
    if os.path.exists(extra):
        out += [open(extra).read().strip(), ""]
    with open(os.path.join(ROOT, "docs", "balance.md"), "w") as fh:
        fh.write("\n".join(out) + "\n")
    print("wrote docs/balance.md")


def micro_section(out):
    import json
    path = os.path.join(RES, "micro.json")
    if not os.path.exists(path):
        return
    data = json.load(open(path))
    out.append("## Kernel microbenchmarks\n")
    out.append("Command: `benchmarks/run_micro.sh` (Google Benchmark, one rank, all-PD plates of 1e4 and 2.5e5 "
               "nodes at m = 3; the Coupled ones on the peer study's plate, inputs/plate2d_table1.yaml coupled at "
               "dx = 0.08, 1e6 dofs, half the nonzeros in PD rows: f = K u by Tpetra's product with the stored "
               "matrix, as Belos and the multigrid cycle apply it, and matrix-free; medians of 5 repetitions).\n")
    machine_lines(out, "micro")
    out.append("| kernel | median time ms |")
    out.append("|---|---|")
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        t = b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0}[b["time_unit"]]
        out.append("| %s | %s |" % (b["run_name"], f(t, "%.4g")))
    out.append("")


def lps_section(rows, out):
    out.append("## State-based PD (LPS) beside bond-based\n")
    out.append("Command: `benchmarks/run_lps.sh`. docs/theory.md (\"State-based peridynamics\") derives the rows.\n")
    machine_lines(out, "lps")
    asm = load("lps_assembly")
    if asm:
        out.append("Assembly, all-PD grid of 1e6 nodes, m = 3, PA-HHB, 2 ranks, medians of 5, the STREAM write of the "
                   "same bytes in the same run (`fempd_bench_assembly --set peridynamics.model=...`). State-based rows "
                   "reach two horizons; they are built in one pass (no separate graph phase; after bonds break the "
                   "values-only refill reruns the fill on the same graph).\n")
        table(out, ["model", "bonds", "nonzeros", "matrix MB", "assembly s", "x STREAM", "cold assembly s"],
              [[r["model"], r["bonds"], r["nnz"], f(float(r["matrix_bytes"]) / 1e6, "%.0f"), f(r["assembly_s"]),
                f(r["assembly_over_stream"], "%.2f"), f(r["cold_assembly_s"])] for r in asm])
        if len(asm) == 2:
            out.append("State-based rows hold %.2fx the nonzeros of bond-based ones and take %.1fx their assembly "
                       "time.\n" % (float(asm[1]["nnz"]) / float(asm[0]["nnz"]),
                                     float(asm[1]["assembly_s"]) / float(asm[0]["assembly_s"])))
        out.append("The ratio to STREAM moves with the VM's memory bandwidth more than the assembly does: in "
                   "four runs of this code on 2026-12-16 STREAM wrote the 6.2 GB in 0.13-0.18 s and the state-based "
                   "assembly took 2.5-3.45x that (0.45-0.48 s); earlier builds of the same day, with a slower fill, "
                   "took 0.69-0.79 s, 2.2-3.0x a STREAM then at 0.23-0.36 s. The rows near "
                   "the grid's edges (3 % here) take the general path, |S|^2 work each where a bulk row copies a "
                   "template; how much of the time they take is not measured yet.\n")
    out.append("The Table 1 plate at nu = 0.3 (plane stress), m = 3, 2 ranks, GMRES + MueLu to 1e-12 "
               "(`benchmarks/sweep.py lps`): e_r, and the error of the deflection w (the accuracy study's measure) "
               "against the converged FEM value (Richardson from dx = 0.0625 and 0.03125). `bond` is bond-based PD "
               "(nu = 1/3) coupled to the same FEM: two materials, so its e_r cannot vanish.\n")
    table(out, ["PD model", "rule", "model", "dx", "dofs", "nonzeros", "e_r", "w error", "iterations", "solve s"],
          [[r["pd_model"], r["rule"], r["model"], r["spacing"], r["dofs"], r["nnz"], f(r["e_r"], "%.3e"),
            f(r["displacement_error"], "%.3e"), r["iterations"], f(r["solve_s"])] for r in rows])
    coupled = [r for r in rows if r["pd_model"] == "lps" and r["rule"] == "moment" and r["model"] == "coupled"]
    if len(coupled) > 1:
        ratios = ["%.2f" % (abs(float(a["e_r"])) / abs(float(b["e_r"]))) for a, b in zip(coupled, coupled[1:])]
        out.append("With the moment-matched weights the coupled plate's |e_r| falls by %s per halving of dx (dx^2 "
                   "gives 4). The first halving, from delta = 3 with the PD box under seven horizons wide, is "
                   "short of the dx^2 law for bond-based PD too (2.4, then 3.4 and 3.7: docs/balance.md).\n"
                   % ", ".join(ratios))
    standard = {}
    for r in rows:  # the finest coupled run of each standard rule
        if r["pd_model"] == "lps" and r["model"] == "coupled" and r["rule"] != "moment" and r["e_r"]:
            if r["rule"] not in standard or float(r["spacing"]) < float(standard[r["rule"]]["spacing"]):
                standard[r["rule"]] = r
    if standard:
        out.append("The standard rules plateau, as with bond-based PD (docs/balance.md): |e_r| at the finest dx "
                   "%s.\n" % ", ".join("%s %.2g (dx = %s)" % (k, abs(float(v["e_r"])), v["spacing"])
                                         for k, v in standard.items()))
    notes = os.path.join(ROOT, "benchmarks", "lps_notes.md")  # measurements by hand, kept beside the table
    if os.path.exists(notes):
        out += [open(notes).read().strip(), ""]


def lps_3d_section(rows, out):
    out.append("## 3D: the coupled block with state-based PD\n")
    out.append("Command: `benchmarks/run_lps3d.sh` (inputs/beam3d_coupled.yaml with `parameters.pd_model: lps`: the "
               "block of the section above at nu = 0.3, its PD box state-based (LPS, m = 3), at two spacings, "
               "moment-matched weights against PA-HHB, beside FEM at the same nu; GMRES + MueLu, 2 ranks, one run "
               "each; w: the deflection of the midspan's bottom (20, 7, 0), and its difference from FEM's at the "
               "same dx).\n")
    machine_lines(out, "lps_3d")
    table(out, ["dx", "model", "rule", "dofs", "nonzeros", "iterations", "e_r z", "w", "w - w FEM (rel.)",
                "assembly s", "solve s", "total s", "peak RSS MB per rank"],
          [[r["spacing"], r["model"], r["rule"], r["dofs"], r["nnz"], r["iterations"], f(r["e_r_z"]),
            "%.6f" % float(r["w"]), f(r["w_vs_fem"]), r["assembly_s"], r["solve_s"], r["total_s"], r["peak_rss_mb"]]
           for r in rows])
    coupled = {}
    for r in rows:
        if r["model"] == "coupled":
            coupled.setdefault(r["rule"], []).append(r)
    for rule, rs in coupled.items():
        ratios = ["%.2f" % (float(a["e_r_z"]) / float(b["e_r_z"])) for a, b in zip(rs, rs[1:])]
        out.append("- %s: e_r %s, falling by %s per halving of dx." % (rule, ", ".join(f(r["e_r_z"]) for r in rs),
                                                                    ", ".join(ratios)))
    out.append("- At dx = 1 the PD box, 4 from the surface, lies within two horizons (2 delta = 6) of it: its "
               "partners' horizons are cut (a state-based row reaches two horizons), a surface effect that bond-based "
               "rows do not feel there. At dx = 0.5 (2 delta = 3) they are whole.")
    finest = min(float(r["spacing"]) for r in rows)
    fine = {r["model"] + r["rule"]: r for r in rows if float(r["spacing"]) == finest}
    if "fem-" in fine and "coupledmoment" in fine:
        fem, cpl = fine["fem-"], fine["coupledmoment"]
        out.append("- A state-based PD row holds about 1200 node columns at m = 3 (6.6 times a bond-based row's 179): a PD box of 6 %% of the nodes gives the "
                   "coupled block %.1fx the nonzeros of FEM alone at dx = %g, and %.1fx its solve time (MueLu's "
                   "setup and GMRES on the larger matrix)."
                   % (float(cpl["nnz"]) / float(fem["nnz"]), finest, float(cpl["solve_s"]) / float(fem["solve_s"])))
    out.append("- FEM alone at nu = 0.3 takes 56 GMRES iterations at dx = 0.5, against 26, 31, 40 and 43 at nu = 0.2, "
               "0.28, 0.35 and 0.4 (the same run with material.nu, 2026-12-23): MueLu's aggregation on this block, "
               "not the state-based rows.")
    out.append("")


def main():
    os.makedirs(FIG, exist_ok=True)
    out = ["# Benchmarks", "",
           "Generated by `python3 benchmarks/report.py` from `benchmarks/results/*.csv`; each section names "
           "the command that measured it. Times are medians of repeated runs on a shared 2-core virtual "
           "machine; ratios are measured in the same run.", ""]
    extra = os.path.join(ROOT, "benchmarks", "notes.md")
    if os.path.exists(extra):
        out += [open(extra).read().strip(), ""]
    for name, section in [("assembly", assembly_section), ("solver", solver_section), ("models", models_section),
                          ("scaling", scaling_section), ("accuracy", accuracy_section), ("memory", memory_section), ("estimate", estimate_section),
                          ("output", output_section), ("crack", crack_section), ("resolve", resolve_section), ("round_tolerance", round_tolerance_section), ("fracture_cost", fracture_cost_section),
                          ("growth_dissipation", growth_calibration_section), ("lps_dissipation", lps_dissipation_section),
                          ("lps_lattices", lps_lattices_section),
                          ("threads", threads_section),
                          ("threads_program", threads_program_section),
                          ("peer", peer_section),
                          ("preconditioners", preconditioners_section), ("lps", lps_section),
                          ("three_d", three_d_section), ("lps_3d", lps_3d_section)]:
        rows = load(name)
        if rows:
            section(rows, out)
    micro_section(out)
    balance = load("balance")
    if balance:
        write_balance(balance)
    with open(os.path.join(ROOT, "docs", "benchmarks.md"), "w") as fh:
        fh.write("\n".join(out) + "\n")
    print("wrote docs/benchmarks.md")


if __name__ == "__main__":
    main()
