#!/usr/bin/python3
"""Peer study: the very system fempd solves, solved by PETSc 3.18 (python3-petsc4py,
Debian), in the same run as fempd's own solves; and fempd's preconditioner choices
measured on it. Run by benchmarks/run_peer.sh; results in benchmarks/results/peer.csv and
benchmarks/results/preconditioners.csv, tables in docs/benchmarks.md ("Peer solvers",
"Preconditioner choices").

For each grid spacing of the coupled Table 1 plate (inputs/plate2d_table1.yaml,
parameters.model=coupled, one rank, GMRES(200), relative tolerance 1e-8):
  1. fempd writes the constrained system (output.matrix: K with Dirichlet rows,
     F, the rigid-body modes) as MatrixMarket;
  2. fempd solves it REPEATS times per preconditioner configuration (CONFIGS:
     its geometric multigrid and MueLu, with one choice changed each; timing_s.solve:
     the preconditioner setup, the Krylov iterations and fempd's true-residual check);
  3. PETSc solves the same matrix, alternating with fempd's two multigrids, each solve in a
     fresh process as fempd's is (both pay for first-touching the memory their setup
     allocates; the matrix is loaded from PETSc's binary format first), and every timed
     process, fempd's and PETSc's, right after benchmarks/settle_memory.py (on this VM a
     process started after a large one that freed its memory otherwise waits for the
     host to supply it again: --settle-gib): GMRES(200) +
     GAMG with the rigid-body near-null space and block size 2; hypre BoomerAMG
     with nodal coarsening and vector interpolation; MUMPS LU (small sizes only).
     Times: KSPSetUp + KSPSolve; every solution is checked by its true residual.
"""
import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

# Debian's petsc4py is found through PETSC_DIR, read when Python starts.
if "PETSC_DIR" not in os.environ:
    os.environ["PETSC_DIR"] = "/usr/lib/petscdir/petsc3.18/x86_64-linux-gnu-real"
    os.execv(sys.executable, [sys.executable] + sys.argv)
# The environment before PETSc starts MPI in this process: MPI_Init adds OMPI_* and
# PMIX_* variables that would make the mpirun of fempd's runs join this job.
CLEAN_ENV = dict(os.environ)
import petsc4py  # noqa: E402

petsc4py.init([])
from petsc4py import PETSc  # noqa: E402
import numpy as np  # noqa: E402
import scipy.io  # noqa: E402
import scipy.sparse  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FEMPD = os.path.join(ROOT, "build", "bin", "fempd")
RESULTS = os.environ.get("FEMPD_BENCH_RESULTS", os.path.join(ROOT, "benchmarks", "results"))
PLATE = os.path.join(ROOT, "inputs", "plate2d_table1.yaml")
BASE = ["parameters.model=coupled", "solver.type=iterative", "solver.tolerance=1e-8", "solver.restart=200",
        "output.csv=false", "output.vtu=false", "output.exodus=false"]

# fempd's preconditioner configurations: name -> scene overrides. `geometric` is the
# default (src/linalg/precond_geometric.cpp: Chebyshev degree 2 on [lambda_max / 7,
# lambda_max], coarsest level 400 dofs by dense LU); the muelu ones are src/linalg/precond_muelu.cpp's defaults
# (Chebyshev degree 2) with one choice changed; muelu_sgs_1 was its earlier default.
MUELU_ON = ["solver.preconditioner=MueLu"]
CONFIGS = {
    "geometric": [],
    # The default before 2026-12-17: degree 3 on [lambda_max / 20, lambda_max].
    "geometric_cheb_3_ratio_20": ['solver.multigrid={"smoother: params": {"chebyshev: degree": 3, '
                                  '"chebyshev: ratio eigenvalue": 20.0}}'],
    "geometric_cheb_3": ['solver.multigrid={"smoother: params": {"chebyshev: degree": 3}}'],
    "geometric_ratio_20": ['solver.multigrid={"smoother: params": {"chebyshev: ratio eigenvalue": 20.0}}'],
    "geometric_sgs_1": ['solver.multigrid={"smoother: type": RELAXATION, "smoother: params": '
                        '{"relaxation: type": Symmetric Gauss-Seidel}}'],
    "geometric_coarse_100": ['solver.multigrid={"coarse: max size": 100}'],
    "muelu": MUELU_ON,
    "muelu_sgs_1": MUELU_ON + ['solver.muelu={"smoother: type": RELAXATION, "smoother: params": '
                               '{"relaxation: type": Symmetric Gauss-Seidel, "relaxation: sweeps": 1}}'],
    "muelu_unsmoothed": MUELU_ON + ['solver.muelu={"multigrid algorithm": unsmoothed}'],
    "muelu_chebyshev_3": MUELU_ON + ['solver.muelu={"smoother: type": CHEBYSHEV, "smoother: params": '
                                     '{"chebyshev: degree": 3}}'],
    "muelu_drop_0.02": MUELU_ON + ['solver.muelu={"aggregation: drop tol": 0.02}'],
    "muelu_coarse_2000": MUELU_ON + ['solver.muelu={"coarse: max size": 2000}'],
    "geometric_icgs": ['solver.belos={Orthogonalization: ICGS}'],
}
# The fempd rows of the peer table, alternated with PETSc's.
FEMPD_PEERS = {"fempd GMRES + geometric multigrid": [], "fempd GMRES + MueLu": MUELU_ON}


# Memory touched and freed before each timed process (benchmarks/settle_memory.py);
# 0: none (the protocol before 2026-12-18).
SETTLE_GIB = 2.0


def settle():
    if SETTLE_GIB > 0:
        subprocess.run([sys.executable, os.path.join(ROOT, "benchmarks", "settle_memory.py"), str(SETTLE_GIB)],
                       check=True, env=CLEAN_ENV)


def fempd(spacing, sets, out=None):
    """One fempd run; returns its summary.json."""
    settle()
    with tempfile.TemporaryDirectory() as tmp:
        out = out or tmp
        cmd = ["mpirun", "-np", "1", FEMPD, "run", PLATE, "--quiet", "--out", out]
        for s in BASE + ["domain.spacing=%g" % spacing] + sets:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True, env=CLEAN_ENV)
        if p.returncode != 0:
            lines = [l for l in (p.stderr + p.stdout).splitlines() if "error" in l]
            return {"error": (lines[0] if lines else "exit %d" % p.returncode)[:160]}
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)


def load_system(folder):
    """fempd's MatrixMarket files -> (PETSc matrix with its near-null space, rhs)."""
    A = scipy.io.mmread(os.path.join(folder, "matrix.mtx")).tocsr()
    b = np.asarray(scipy.io.mmread(os.path.join(folder, "rhs.mtx"))).ravel()
    Z = np.asarray(scipy.io.mmread(os.path.join(folder, "near_null_space.mtx")))
    M = PETSc.Mat().createAIJ(size=A.shape, csr=(A.indptr.astype(PETSc.IntType), A.indices.astype(PETSc.IntType),
                                                 A.data), bsize=2)
    M.assemble()
    set_near_null_space(M, Z)
    return M, b, Z


def set_near_null_space(M, Z):
    vecs = []
    for k in range(Z.shape[1]):
        v = M.createVecLeft()
        v.setArray(Z[:, k].copy())
        vecs.append(v)
    # GAMG wants an orthonormal near-null space.
    for k, v in enumerate(vecs):
        for w in vecs[:k]:
            v.axpy(-v.dot(w), w)
        v.scale(1.0 / v.norm())
    M.setNearNullSpace(PETSc.NullSpace().create(vectors=vecs))


def save_system(M, b, Z, cache):
    """PETSc's binary format (fast to load) for the solves in fresh processes."""
    viewer = PETSc.Viewer().createBinary(os.path.join(cache, "matrix.petsc"), "w")
    M.view(viewer)
    viewer.destroy()
    np.save(os.path.join(cache, "rhs.npy"), b)
    np.save(os.path.join(cache, "near_null_space.npy"), Z)


def solve_one(kind, cache):
    """One PETSc solve in this (fresh) process, as fempd's run is one: both pay for
    the first touch of the memory their setup allocates. Prints a JSON line."""
    viewer = PETSc.Viewer().createBinary(os.path.join(cache, "matrix.petsc"), "r")
    M = PETSc.Mat().create()
    M.setType("aij")
    M.setBlockSize(2)
    M.load(viewer)
    viewer.destroy()
    set_near_null_space(M, np.load(os.path.join(cache, "near_null_space.npy")))
    print(json.dumps(petsc_solve(M, np.load(os.path.join(cache, "rhs.npy")), kind)), flush=True)


def petsc_solve_fresh(kind, cache):
    env = dict(CLEAN_ENV, PETSC_DIR=os.environ["PETSC_DIR"])
    settle()
    p = subprocess.run([sys.executable, os.path.abspath(__file__), "--solve-one", kind, cache],
                       capture_output=True, text=True, env=env)
    if p.returncode != 0:
        raise RuntimeError("%s failed: %s" % (kind, (p.stderr or p.stdout)[-400:]))
    return json.loads(p.stdout.strip().splitlines()[-1])


def petsc_solve(M, b, kind):
    opts = PETSc.Options()
    for k in list(opts.getAll().keys()):
        opts.delValue(k)
    ksp = PETSc.KSP().create()
    ksp.setOperators(M)
    ksp.setType("gmres")
    ksp.setGMRESRestart(200)
    ksp.setTolerances(rtol=1e-8, max_it=5000)
    # Right preconditioning: GMRES then stops on the true residual, as fempd's does.
    ksp.setPCSide(PETSc.PC.Side.RIGHT)
    pc = ksp.getPC()
    if kind == "PETSc GAMG":
        pc.setType("gamg")
    elif kind == "PETSc BoomerAMG":
        pc.setType("hypre")
        opts["pc_hypre_type"] = "boomeramg"
        opts["pc_hypre_boomeramg_nodal_coarsen"] = 6
        opts["pc_hypre_boomeramg_vec_interp_variant"] = 3
        opts["pc_hypre_boomeramg_strong_threshold"] = 0.5
    elif kind == "PETSc MUMPS":
        ksp.setType("preonly")
        pc.setType("lu")
        pc.setFactorSolverType("mumps")
    ksp.setFromOptions()
    x, rhs = M.createVecRight(), M.createVecLeft()
    rhs.setArray(b.copy())
    t0 = time.perf_counter()
    ksp.setUp()
    t1 = time.perf_counter()
    ksp.solve(rhs, x)
    t2 = time.perf_counter()
    r = M.createVecLeft()
    M.mult(x, r)
    r.aypx(-1.0, rhs)
    rel = r.norm() / rhs.norm()
    its = ksp.getIterationNumber()
    reason = ksp.getConvergedReason()
    ksp.destroy()
    return dict(setup_s=t1 - t0, solve_s=t2 - t0, iterations=its, relative_residual=rel, reason=reason)


def write(name, rows):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, name + ".csv")
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    print("wrote", path, flush=True)


def main():
    global SETTLE_GIB
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--spacings", type=float, nargs="+", default=[0.125, 0.08])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--mumps-max-dofs", type=float, default=5e5)
    p.add_argument("--boomeramg-max-dofs", type=float, default=5e5)
    p.add_argument("--configs", nargs="*", default=list(CONFIGS), help="fempd configurations to measure")
    p.add_argument("--suffix", default="")
    p.add_argument("--settle-gib", type=float, default=SETTLE_GIB,
                   help="memory touched and freed before each timed process (0: none)")
    p.add_argument("--solve-one", nargs=2, metavar=("KIND", "CACHE"), help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.solve_one:
        solve_one(*args.solve_one)
        return 0
    SETTLE_GIB = args.settle_gib
    peer_rows, config_rows = [], []
    for dx in args.spacings:
        cache = tempfile.mkdtemp()
        with tempfile.TemporaryDirectory() as folder:
            s = fempd(dx, ["output.matrix=true"], out=folder)
            if "error" in s:
                print("fempd failed:", s["error"])
                return 1
            dofs = s["model"]["dofs"]
            M, b, Z = load_system(folder)
        print("dx %g: %d dofs, %d nonzeros" % (dx, dofs, M.getInfo()["nz_used"]), flush=True)
        save_system(M, b, Z, cache)
        M.destroy()
        # fempd's preconditioner configurations.
        for name in args.configs:
            if name == "muelu_unsmoothed" and dofs > args.mumps_max_dofs:
                continue  # 5-7x the default's time at every size measured; once is enough
            runs = [fempd(dx, CONFIGS[name]) for _ in range(args.repeats)]
            ok = [r for r in runs if "error" not in r]
            row = dict(spacing=dx, dofs=dofs, config=name)
            if not ok:
                row.update(note=runs[0]["error"])
            else:
                row.update(iterations=ok[0]["solver"]["iterations"],
                           setup_s=round(statistics.median(r["solver"]["setup_s"] for r in ok), 3),
                           solve_s=round(statistics.median(r["timing_s"]["solve"] for r in ok), 3),
                           relative_residual=ok[0]["solver"]["relative_residual"], note="")
            config_rows.append(row)
            print(row, flush=True)
        # fempd's default and each PETSc solver, alternating, in the same run.
        # The slow ones (tens of times GAMG's time) once, and only where they finish.
        once = (["PETSc BoomerAMG"] if dofs <= args.boomeramg_max_dofs else []) + \
               (["PETSc MUMPS"] if dofs <= args.mumps_max_dofs else [])
        times = {k: [] for k in list(FEMPD_PEERS) + ["PETSc GAMG"] + once}
        detail = {}
        for rep in range(args.repeats):
            for k, sets in FEMPD_PEERS.items():
                s = fempd(dx, sets)
                times[k].append(s["timing_s"]["solve"])
                detail[k] = dict(iterations=s["solver"]["iterations"], setup_s=s["solver"]["setup_s"],
                                 relative_residual=s["solver"]["relative_residual"])
            for k in ["PETSc GAMG"] + (once if rep == 0 else []):
                r = petsc_solve_fresh(k, cache)
                times[k].append(r["solve_s"])
                detail[k] = r
        fempd_t = statistics.median(times["fempd GMRES + geometric multigrid"])
        gamg_t = statistics.median(times["PETSc GAMG"])
        for k, ts in times.items():
            d = detail[k]
            peer_rows.append(dict(spacing=dx, dofs=dofs, solver=k, iterations=d["iterations"],
                                  setup_s=round(d["setup_s"], 3), solve_s=round(statistics.median(ts), 3),
                                  relative_residual="%.2e" % d["relative_residual"],
                                  over_gamg=round(statistics.median(ts) / gamg_t, 3)))
            print(peer_rows[-1], flush=True)
        print("dx %g: fempd / PETSc GAMG = %.3f" % (dx, fempd_t / gamg_t), flush=True)
        shutil.rmtree(cache)
    write("peer" + args.suffix, peer_rows)
    write("preconditioners" + args.suffix, config_rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
