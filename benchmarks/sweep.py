#!/usr/bin/python3
"""Whole-run benchmark sweeps: runs fempd as a process (under mpirun) and collects
summary.json into CSV files in benchmarks/results/. Timings are medians of
--repeats runs. Studies:

  solver    GMRES iterations and time versus problem size for MueLu, RILUK, Chebyshev
  models    coupled versus PD-only versus FEM-only on the same plate and grid
  scaling   strong (same plate, 1 -> 2 ranks) and weak (2x the plate on 2 ranks)
  accuracy  run time against error: horizon refinement in 1D (case c) and 2D
  memory    imposed-displacement runs, matrix-free against assembled (bond and lps): time, peak memory
  balance   e_r of the coupled plate per partial-volume rule against dx and m
  output    the coupled plate on 2 ranks: output time against solve time per format
  crack     a centre crack's opening against fracture mechanics, coupled and PD, against dx
  lps       the Table 1 plate at nu = 0.3 with state-based PD: e_r and deflection error against dx
  smoke     every study at a tiny size (a ctest)
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FEMPD = os.environ.get("FEMPD_BIN", os.path.join(ROOT, "build", "bin", "fempd"))  # another build: FEMPD_BIN
RESULTS = os.environ.get("FEMPD_BENCH_RESULTS", os.path.join(ROOT, "benchmarks", "results"))
PLATE = os.path.join(ROOT, "inputs", "plate2d_table1.yaml")
BAR4 = os.path.join(ROOT, "inputs", "bar1d_table4.yaml")


def error_line(p):
    """fempd's own error message from a failed run (or its exit code)."""
    lines = [l for l in (p.stderr + p.stdout).splitlines() if "fempd: error" in l]
    return (lines[0].replace("fempd: error: ", "") if lines else "exit %d" % p.returncode)[:160]


def run(scene, sets, ranks=1, repeats=1):
    """Runs fempd; returns (summary of the last run, median total time, median solve time)."""
    totals, solves, assemblies, summary = [], [], [], None
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as out:
            cmd = ["mpirun", "-np", str(ranks), FEMPD, "run", scene, "--quiet", "--out", out]
            for s in ["output.csv=false", "output.vtu=false", "output.exodus=false"] + sets:
                cmd += ["--set", s]
            p = subprocess.run(cmd, capture_output=True, text=True)
            if p.returncode != 0:
                return {"error": error_line(p)}, None, None
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
        totals.append(summary["timing_s"]["total"])
        solves.append(summary["timing_s"]["solve"])
        assemblies.append(summary["timing_s"]["assembly"] + summary["timing_s"]["neighbors"])
    # The returned summary carries the median assembly time (neighbours included).
    summary["timing_s"]["assembly_median"] = statistics.median(assemblies)
    return summary, statistics.median(totals), statistics.median(solves)


def write_csv(path, rows):
    """Rows (dicts with the same keys) as a CSV file with a header; the other studies'
    scripts (estimate_study.py, fracture_cost_study.py) write theirs with it too."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def fracture_run(fempd, scene, sets, ranks=2):
    """One fempd run of a fracture scene on `ranks` ranks with --set overrides `sets`, in a
    scratch folder: its summary.json and history.csv rows (the fracture studies:
    fracture_cost_study.py, round_tolerance_study.py)."""
    with tempfile.TemporaryDirectory() as out:
        cmd = ["mpirun", "-np", str(ranks), fempd, "run", scene, "--out", out, "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "summary.json")) as fh:
            summary = json.load(fh)
        with open(os.path.join(out, "history.csv")) as fh:
            history = list(csv.DictReader(fh))
    return summary, history


def write(name, rows):
    path = os.path.join(RESULTS, name + ".csv")
    write_csv(path, rows)
    print("wrote", path)


def plate_row(s, total, solve, **extra):
    row = dict(extra)
    if "error" in s:
        row.update(dofs="", iterations="", solve_s="", total_s="", peak_rss_mb="", e_r_y="", note=s["error"])
        return row
    row.update(dofs=s["model"]["dofs"], iterations=s["solver"]["iterations"] if s["solver"] else 0,
               solve_s=round(solve, 4), total_s=round(total, 4),
               peak_rss_mb=round(max(s["memory"]["peak_rss_mb"]), 1),
               e_r_y=s["equilibrium"]["e_r"][1], note="")
    return row


def plate_deflection(out_dir):
    """The Table 1 plate's deflection measure: w = v(40, 20) - (v(20, 20) + v(60, 20)) / 2,
    the mid-span deflection of the neutral axis relative to its quarter points (the
    mid-span point lies in the PD box). Not v at a single node: the point loads and
    point supports make nodal displacements drift like log(1/dx) (FEM-only v(40, 0):
    -2.99, -3.21, -3.43 at dx = 0.25, 0.125, 0.0625, no limit), a rigid shift of the
    plate that this difference cancels; w converges as dx^2."""
    v = {}
    with open(os.path.join(out_dir, "nodes.csv")) as f:
        for r in csv.DictReader(f):
            x, y = float(r["x"]), float(r["y"])
            if abs(y - 20) < 1e-9 and min(abs(x - 20), abs(x - 40), abs(x - 60)) < 1e-9:
                v[round(x)] = float(r["v"])
    if len(v) != 3:
        raise RuntimeError("the plate has no nodes at (20, 20), (40, 20) and (60, 20)")
    return v[40] - 0.5 * (v[20] + v[60])


def run_reading_nodes(scene, sets, ranks, read):
    """One run of a scene with nodes.csv; returns (summary, read(output folder)), or
    ({"error": message}, None) when the run fails."""
    with tempfile.TemporaryDirectory() as out:
        cmd = ["mpirun", "-np", str(ranks), FEMPD, "run", scene, "--quiet", "--out", out]
        for s in sets + ["output.vtu=false", "output.exodus=false", "output.csv=true"]:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            return {"error": error_line(p)}, None
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        return summary, read(out)


def plate_run(sets, ranks):
    """One run of the Table 1 plate with nodes.csv; returns (summary, w)."""
    return run_reading_nodes(PLATE, sets, ranks, plate_deflection)


def plate_reference(spacings, extra=()):
    """The converged elastic w: Richardson's extrapolation of FEM-only runs at two
    spacings (Q4: error ~ dx^2), on 2 ranks."""
    it = ["solver.type=iterative", "solver.preconditioner=MueLu", "solver.tolerance=1e-11"] + list(extra)
    coarse, fine = spacings
    w = [plate_run(["parameters.model=fem", "domain.spacing=%g" % dx] + it, 2)[1] for dx in (coarse, fine)]
    ref = w[1] + (w[1] - w[0]) / ((coarse / fine) ** 2 - 1)
    print("reference w = %.12g (FEM %.12g at dx %g, %.12g at dx %g)" % (ref, w[0], coarse, w[1], fine), flush=True)
    return ref


def study_solver(args):
    rows = []
    for dx in args.spacings:
        for prec in ["MueLu", "RILUK", "CHEBYSHEV"]:
            dofs = 2 * (80 / dx + 1) * (40 / dx + 1)
            if prec != "MueLu" and dofs > args.one_level_max_dofs:
                continue
            sets = ["parameters.model=coupled", "solver.type=iterative", "solver.preconditioner=" + prec,
                    "solver.tolerance=1e-8", "solver.max_iterations=3000", "domain.spacing=%g" % dx]
            s, total, solve = run(PLATE, sets, 1, args.repeats)
            rows.append(plate_row(s, total, solve, spacing=dx, preconditioner=prec, ranks=1))
            print(rows[-1], flush=True)
    write("solver" + args.suffix, rows)


def study_models(args):
    rows = []
    for model in ["fem", "coupled", "pd"]:
        sets = ["parameters.model=" + model, "solver.type=iterative", "solver.preconditioner=MueLu",
                "solver.tolerance=1e-8", "domain.spacing=%g" % args.models_spacing]
        s, total, solve = run(PLATE, sets, 1, args.repeats)
        rows.append(plate_row(s, total, solve, model=model, spacing=args.models_spacing))
        if "error" not in s:
            rows[-1].update(nnz=s["model"]["nnz"], bonds=s["model"]["bonds"],
                            assembly_s=round(s["timing_s"]["assembly_median"], 4))
        print(rows[-1], flush=True)
    write("models" + args.suffix, rows)


def study_scaling(args):
    rows = []
    base = ["parameters.model=coupled", "solver.type=iterative", "solver.preconditioner=MueLu",
            "solver.tolerance=1e-8"]
    dx = args.scaling_spacing
    for ranks in [1, 2]:
        s, total, solve = run(PLATE, base + ["domain.spacing=%g" % dx], ranks, args.repeats)
        rows.append(plate_row(s, total, solve, kind="strong", ranks=ranks, spacing=dx))
        if "error" not in s:
            rows[-1]["assembly_s"] = round(s["timing_s"]["assembly_median"], 4)
        print(rows[-1], flush=True)
    # Weak: twice the plate length (and loads, supports, PD box scaled) on 2 ranks.
    weak = base + ["domain.spacing=%g" % dx, "domain.x=[0, 160]", "regions.pd=[{x: [60, 100], y: [10, 30]}]",
                   "job.constraints=[{point: [20, 0], v: 0}, {point: [140, 0], v: 0}, {point: [80, 0], u: 0}]",
                   "job.loads=[{point: [60, 40], fy: -0.5}, {point: [100, 40], fy: -0.5}]"]
    s, total, solve = run(PLATE, weak, 2, args.repeats)
    rows.append(plate_row(s, total, solve, kind="weak", ranks=2, spacing=dx))
    if "error" not in s:
        rows[-1]["assembly_s"] = round(s["timing_s"]["assembly_median"], 4)
    print(rows[-1], flush=True)
    write("scaling" + args.suffix, rows)


def study_accuracy(args):
    rows = []
    # 1D case (c): delta = 0.06 / 2^k at m = 3.
    for k in range(args.bar_levels):
        dx = 0.02 / 2 ** k
        s, total, _ = run(BAR4, ["domain.spacing=%.12g" % dx], 1, args.repeats)
        rows.append(dict(case="bar1d_c", spacing=dx, horizon=3 * dx, m=3, total_s=round(total, 4),
                         e_r=s["equilibrium"]["e_r"][0], displacement_error="", dofs=s["model"]["dofs"]))
        print(rows[-1], flush=True)
    # 2D plate, every model: the error of the deflection measure w (plate_deflection)
    # against the converged elastic value.
    it = ["solver.type=iterative", "solver.preconditioner=MueLu", "solver.tolerance=1e-10"]
    w_ref = plate_reference(args.reference_spacings)
    models = [("plate2d_coupled_moment", ["parameters.model=coupled", "peridynamics.partial_volume=moment"]),
              ("plate2d_coupled_hhb", ["parameters.model=coupled", "peridynamics.partial_volume=hhb"]),
              ("plate2d_pd_moment", ["parameters.model=pd", "peridynamics.partial_volume=moment"]),
              ("plate2d_pd_moment_corrected", ["parameters.model=pd", "peridynamics.partial_volume=moment",
                                               "peridynamics.surface_correction=energy"]),
              ("plate2d_fem", ["parameters.model=fem"])]
    for case, sets in models:
        for dx in args.plate_spacings:
            if case.startswith("plate2d_pd") and dx < args.pd_min_spacing:
                continue
            s, w = plate_run(sets + ["domain.spacing=%g" % dx, "peridynamics.m=3"] + it, 1)
            if "error" in s:
                print(case, dx, s["error"], flush=True)
                continue
            rows.append(dict(case=case, spacing=dx, horizon="" if case == "plate2d_fem" else 3 * dx,
                             m="" if case == "plate2d_fem" else 3, total_s=round(s["timing_s"]["total"], 4),
                             e_r=s["equilibrium"]["e_r"][1], displacement_error=abs(w - w_ref) / abs(w_ref),
                             dofs=s["model"]["dofs"]))
            print(rows[-1], flush=True)
    write("accuracy" + args.suffix, rows)


def study_memory(args):
    """Imposed-displacement runs, matrix-free against assembled, for bond-based and
    state-based PD, on the coupled patch plate and with PD everywhere."""
    rows = []
    patch = os.path.join(ROOT, "inputs", "plate2d_patch.yaml")
    for pd_model in ["bond", "lps"]:
        for region in ["coupled", "pd"]:
            for mf in ["true", "false"]:
                sets = ["parameters.field=quadratic", "domain.spacing=%g" % args.memory_spacing,
                        "job.matrix_free=" + mf, "peridynamics.model=" + pd_model]
                if region == "pd":
                    sets.append("regions.pd=all")
                s, total, _ = run(patch, sets, 1, args.repeats)
                rows.append(dict(pd_model=pd_model, region=region, matrix_free=mf, dofs=s["model"]["dofs"],
                                 bonds=s["model"]["bonds"], nnz=s["model"]["nnz"], total_s=round(total, 4),
                                 peak_rss_mb=round(max(s["memory"]["peak_rss_mb"]), 1),
                                 e_r_x=s["equilibrium"]["e_r"][0]))
                print(rows[-1], flush=True)
    write("memory" + args.suffix, rows)


def study_balance(args):
    """e_r of the coupled Table 1 plate against dx at fixed m, and against m at fixed
    delta, per partial-volume rule; with run time and the error of the deflection w
    (plate_deflection) against its converged value (plate_reference)."""
    rules = [("fa", []), ("hhb", []), ("pdlammps", []), ("ac", []),
             ("moment", ["peridynamics.partial_volume=moment"])]
    it = ["solver.type=iterative", "solver.preconditioner=MueLu", "solver.tolerance=1e-12",
          "solver.max_iterations=2000"]

    def plate(sets, ranks=2):
        return plate_run(sets + it, ranks)

    w_ref = plate_reference(args.reference_spacings)
    rows = []

    def record(kind, rule, m, dx, sets):
        s, v = plate(["parameters.model=coupled", "domain.spacing=%g" % dx, "peridynamics.m=%g" % m] + sets)
        row = dict(kind=kind, rule=rule, m=m, spacing=dx, horizon=m * dx)
        if "error" in s:
            row.update(e_r="", total_s="", displacement_error="", note=s["error"][:120])
        else:
            row.update(e_r=s["equilibrium"]["e_r"][1], total_s=round(s["timing_s"]["total"], 4),
                       displacement_error=abs(v - w_ref) / abs(w_ref), note="")
        rows.append(row)
        print(row, flush=True)

    for m in args.balance_m:
        for rule, extra in rules:
            sets = extra if rule == "moment" else ["peridynamics.partial_volume=" + rule]
            for dx in args.balance_spacings:
                record("fixed_m", rule, m, dx, sets)
    for rule, extra in rules:
        sets = extra if rule == "moment" else ["peridynamics.partial_volume=" + rule]
        for m, dx in args.fixed_delta:
            record("fixed_delta", rule, m, dx, sets)
    write("balance" + args.suffix, rows)


def study_output(args):
    """Output time against solve time, per format, on the same coupled plate."""
    rows = []
    base = ["parameters.model=coupled", "solver.type=iterative", "domain.spacing=%g" % args.output_spacing]
    for fmt, sets in [("exodus", ["output.exodus=true"]), ("vtu", ["output.vtu=true"]),
                      ("exodus+vtu", ["output.exodus=true", "output.vtu=true"]), ("csv", ["output.csv=true"])]:
        outs, solves, summary = [], [], None
        for _ in range(args.repeats):
            summary, _, solve = run(PLATE, base + sets, 2, 1)
            if "error" in summary:
                break
            outs.append(summary["timing_s"]["output"])
            solves.append(solve)
        if "error" in summary:
            rows.append(dict(format=fmt, dofs="", ranks=2, solve_s="", output_s="", output_over_solve="",
                             note=summary["error"]))
        else:
            o, sv = statistics.median(outs), statistics.median(solves)
            rows.append(dict(format=fmt, dofs=summary["model"]["dofs"], ranks=2, solve_s=round(sv, 3),
                             output_s=round(o, 3), output_over_solve=round(o / sv, 4) if sv > 0 else "", note=""))
        print(rows[-1], flush=True)
    write("output" + args.suffix, rows)


CRACK = os.path.join(ROOT, "inputs", "plate2d_precrack.yaml")


def crack_sets(dx, model):
    """inputs/plate2d_precrack.yaml at spacing dx: node rows half a spacing off the crack line
    y = 0 (the domain's y edges at +-(10 + dx/2)), the PD box a horizon-and-more around the
    crack, the supports and tractions on the moved edges."""
    h, p = 10 + dx / 2, 0.5 + dx / 2
    # The box only for the coupled model: a --set wins over the variant's regions.pd: all.
    box = ["regions.pd=[{x: [-1.5, 1.5], y: [-%r, %r]}]" % (p, p)] if model == "coupled" else []
    return ["parameters.model=" + model, "domain.spacing=%r" % dx, "domain.y=[-%r, %r]" % (h, h)] + box + [
            "job.constraints=[{point: [-10, -%r], u: 0, v: 0}, {point: [10, -%r], v: 0}]" % (h, h),
            "job.tractions=[{segment: [[-10, %r], [10, %r]], ty: 1}, {segment: [[-10, -%r], [10, -%r]], ty: -1}]"
            % (h, h, h, h)]


def crack_opening(out_dir, dx):
    """v(0, dx/2) - v(0, -dx/2) from nodes.csv: the opening at the crack's centre."""
    v = {}
    with open(os.path.join(out_dir, "nodes.csv")) as f:
        for r in csv.DictReader(f):
            if abs(float(r["x"])) < 1e-9 and abs(abs(float(r["y"])) - dx / 2) < 1e-9:
                v[float(r["y"]) > 0] = float(r["v"])
    return v[True] - v[False]


def study_crack(args):
    """Crack opening at the centre against Westergaard's 4 sigma a / E (times Tada's finite-width
    factor 1.0056 at a / b = 0.1), per spacing at m = 3, coupled and all-PD."""
    lefm = 4.0 * 1.0056
    rows = []
    for model, spacings in [("coupled", args.crack_spacings), ("pd", args.crack_spacings[:args.crack_pd_levels])]:
        for dx in spacings:
            totals, solves, opening, summary = [], [], None, None
            for _ in range(args.repeats):
                with tempfile.TemporaryDirectory() as out:
                    cmd = ["mpirun", "-np", "2", FEMPD, "run", CRACK, "--quiet", "--out", out,
                           "--set", "output.csv=true", "--set", "output.vtu=false", "--set", "output.exodus=false"]
                    for x in crack_sets(dx, model):
                        cmd += ["--set", x]
                    p = subprocess.run(cmd, capture_output=True, text=True)
                    if p.returncode != 0:
                        summary = {"error": error_line(p)}
                        break
                    with open(os.path.join(out, "summary.json")) as f:
                        summary = json.load(f)
                    opening = crack_opening(out, dx)
                totals.append(summary["timing_s"]["total"])
                solves.append(summary["timing_s"]["solve"])
            if "error" in summary:
                rows.append(dict(model=model, dx=dx, dofs="", broken_bonds="", opening="", lefm=lefm,
                                 rel_error="", solve_s="", total_s="", note=summary["error"]))
            else:
                rows.append(dict(model=model, dx=dx, dofs=summary["model"]["dofs"],
                                 broken_bonds=summary["model"]["cracks"]["broken_bonds"], opening=opening,
                                 lefm=lefm, rel_error=opening / lefm - 1, solve_s=statistics.median(solves),
                                 total_s=statistics.median(totals), note=""))
            print(rows[-1], flush=True)
    write("crack" + args.suffix, rows)


def study_lps(args):
    """The Table 1 plate at nu = 0.3 (plane stress) with state-based PD (peridynamics.model:
    lps): per partial-volume rule and dx at m = 3, the coupled plate's e_r and the error of
    its deflection w against the converged FEM value; PD only likewise (PA-HHB and moment); and bond-based PD
    coupled to the same FEM (nu = 1/3 in its PD region), whose e_r cannot vanish. With the
    assembly time and nonzeros of each."""
    nu = ["material.nu=0.3"]
    it = ["solver.type=iterative", "solver.preconditioner=MueLu", "solver.tolerance=1e-12",
          "solver.max_iterations=3000"]
    w_ref = plate_reference(args.reference_spacings, nu)
    rows = []
    runs = [("lps", rule, "coupled") for rule in ("fa", "hhb", "pdlammps", "ac", "moment")]
    runs += [("lps", rule, "pd") for rule in ("hhb", "moment")]
    runs += [("bond", "moment", "coupled")]
    for pd_model, rule, model in runs:
        for dx in args.lps_spacings:
            if model == "pd" and dx < args.lps_pd_min_spacing:
                continue
            sets = nu + it + ["parameters.model=" + model, "domain.spacing=%g" % dx, "peridynamics.m=3",
                              "peridynamics.model=" + pd_model, "peridynamics.partial_volume=" + rule]
            s, w = plate_run(sets, 2)
            row = dict(pd_model=pd_model, rule=rule, model=model, spacing=dx)
            if "error" in s:
                row.update(dofs="", nnz="", e_r="", displacement_error="", assembly_s="", solve_s="",
                           iterations="", note=s["error"][:120])
            else:
                row.update(dofs=s["model"]["dofs"], nnz=s["model"]["nnz"], e_r=s["equilibrium"]["e_r"][1],
                           displacement_error=abs(w - w_ref) / abs(w_ref),
                           assembly_s=round(s["timing_s"]["assembly"], 4), solve_s=round(s["timing_s"]["solve"], 4),
                           iterations=s["solver"]["iterations"], note="")
            rows.append(row)
            print(row, flush=True)
    write("lps" + args.suffix, rows)


def study_three_d(args):
    """The 3D block of inputs/beam3d_coupled.yaml (hexahedra, bond-based PD, GMRES + MueLu
    with six rigid-body modes) refined twice, moment-matched weights against PA-HHB, on
    2 ranks: e_r, iterations, time per phase and peak memory."""
    rows = []
    beam = os.path.join(ROOT, "inputs", "beam3d_coupled.yaml")
    for dx in args.three_d_spacings:
        for rule in ["moment", "hhb"]:
            s, total, solve = run(beam, ["domain.spacing=%g" % dx, "peridynamics.partial_volume=" + rule], 2,
                                  args.repeats)
            if "error" in s:
                raise SystemExit("3D study, dx = %g, %s: %s" % (dx, rule, s["error"]))
            rows.append(dict(spacing=dx, rule=rule, dofs=s["model"]["dofs"], nnz=s["model"]["nnz"],
                             iterations=s["solver"]["iterations"], e_r_z=s["equilibrium"]["e_r"][2],
                             assembly_s=round(s["timing_s"]["assembly_median"], 3), solve_s=round(solve, 3),
                             total_s=round(total, 3), peak_rss_mb=round(max(s["memory"]["peak_rss_mb"]), 1)))
            print(rows[-1], flush=True)
    write("three_d" + args.suffix, rows)


def beam_midspan(out_dir):
    """w at the bottom of the 3D block's midspan, (20, 7, 0), from nodes.csv."""
    with open(os.path.join(out_dir, "nodes.csv")) as f:
        for r in csv.DictReader(f):
            if (float(r["x"]), float(r["y"]), float(r["z"])) == (20.0, 7.0, 0.0):
                return float(r["w"])
    raise RuntimeError("the block has no node at (20, 7, 0)")


def beam_run(sets, ranks=2):
    """One run of inputs/beam3d_coupled.yaml; returns (summary, w at (20, 7, 0))."""
    s, w = run_reading_nodes(os.path.join(ROOT, "inputs", "beam3d_coupled.yaml"), sets, ranks, beam_midspan)
    if "error" in s:
        raise SystemExit("3D state-based study, %s: %s" % (" ".join(sets), s["error"]))
    return s, w


def study_lps_3d(args):
    """The 3D block with state-based PD (parameters.pd_model: lps, nu = 0.3) at two
    spacings, moment-matched weights against PA-HHB, beside FEM at the same nu, on 2
    ranks: e_r, the midspan deflection against FEM's, iterations, time and memory."""
    rows = []
    for dx in args.lps_3d_spacings:
        base = ["domain.spacing=%g" % dx, "parameters.pd_model=lps"]
        fem, w_fem = beam_run(base + ["parameters.model=fem"])
        for model, rule in [("fem", "-"), ("coupled", "moment"), ("coupled", "hhb")]:
            s, w = (fem, w_fem) if model == "fem" else beam_run(base + ["peridynamics.partial_volume=" + rule])
            rows.append(dict(spacing=dx, model=model, rule=rule, dofs=s["model"]["dofs"], nnz=s["model"]["nnz"],
                             iterations=s["solver"]["iterations"], e_r_z=s["equilibrium"]["e_r"][2], w=w,
                             w_vs_fem=(w - w_fem) / abs(w_fem), assembly_s=round(s["timing_s"]["assembly"], 3),
                             solve_s=round(s["timing_s"]["solve"], 3), total_s=round(s["timing_s"]["total"], 3),
                             peak_rss_mb=round(max(s["memory"]["peak_rss_mb"]), 1)))
            print(rows[-1], flush=True)
    write("lps_3d" + args.suffix, rows)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", choices=["solver", "models", "scaling", "accuracy", "memory", "balance", "output",
                                     "crack", "lps", "3d", "lps3d", "smoke"])
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    args.suffix = ""
    # Full sizes (docs/benchmarks.md); the smoke study shrinks every one.
    args.spacings = [1, 0.5, 0.25, 0.125, 0.08]
    args.one_level_max_dofs = 120000
    args.models_spacing = 0.125
    args.scaling_spacing = 0.08
    args.bar_levels = 7
    args.memory_spacing = 0.02
    args.balance_m = [2, 3, 4]
    args.balance_spacings = [1, 0.5, 0.25, 0.125]
    args.fixed_delta = [(2, 1), (4, 0.5), (8, 0.25)]
    args.plate_spacings = [1, 0.5, 0.25, 0.125, 0.0625]
    args.pd_min_spacing = 0.0625
    args.reference_spacings = [0.0625, 0.03125]
    args.output_spacing = 0.08
    args.crack_spacings, args.crack_pd_levels = [0.1, 0.05, 0.025], 2
    args.lps_spacings, args.lps_pd_min_spacing = [1, 0.5, 0.25, 0.125, 0.0625], 0.25
    args.three_d_spacings = [1, 0.5, 0.25]
    args.lps_3d_spacings = [1, 0.5]
    os.makedirs(RESULTS, exist_ok=True)
    if args.study == "smoke":
        args.suffix, args.repeats = "_smoke", 1
        args.spacings, args.one_level_max_dofs = [2], 1e9
        args.models_spacing = args.scaling_spacing = 2
        args.bar_levels, args.plate_spacings = 2, [2]
        args.reference_spacings, args.pd_min_spacing = [2, 1], 2
        args.memory_spacing = args.output_spacing = 1
        args.balance_m, args.balance_spacings, args.fixed_delta = [3], [2], [(2, 2)]
        args.crack_spacings, args.crack_pd_levels = [0.2], 1
        args.lps_spacings, args.lps_pd_min_spacing = [2], 2
        args.three_d_spacings = args.lps_3d_spacings = [1]
        for study in (study_solver, study_models, study_scaling, study_accuracy, study_memory, study_balance,
                      study_output, study_crack, study_lps, study_three_d, study_lps_3d):
            study(args)
        return 0
    {"solver": study_solver, "models": study_models, "scaling": study_scaling,
     "accuracy": study_accuracy, "memory": study_memory, "balance": study_balance,
     "output": study_output, "crack": study_crack, "lps": study_lps, "3d": study_three_d,
     "lps3d": study_lps_3d}[args.study](args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
