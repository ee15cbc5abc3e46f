#!/usr/bin/python3
"""Merges the kernel benchmark on threads (fempd_bench_kernels) and the assembly
benchmark on ranks (fempd_bench_assembly) into one table for docs/benchmarks.md:
one row per configuration, the median over rounds of each run's median.

Usage: threads_table.py KERNELS_CSV RANKS_CSV > benchmarks/results/threads.csv"""
import csv
import statistics
import sys

PHASES = ["neighbors_s", "graph_s", "values_s", "refill_s", "stream_s"]


def main():
    groups = {}
    with open(sys.argv[1]) as f:
        for r in csv.DictReader(f):
            groups.setdefault((r["backend"], int(r["threads"]), 1), []).append(
                {p: float(r[p]) for p in PHASES} | {"apply_s": float(r["apply_s"]), "nnz": r["nnz"]})
    with open(sys.argv[2]) as f:
        for r in csv.DictReader(f):
            groups.setdefault(("MPI", 1, int(r["ranks"])), []).append(
                {"neighbors_s": float(r["neighbors_s"]), "graph_s": float(r["graph_s"]),
                 "values_s": float(r["values_s"]), "refill_s": float(r["refill_s"]),
                 "stream_s": float(r["stream_matrix_s"]), "apply_s": float("nan"), "nnz": r["nnz"]})
    w = csv.writer(sys.stdout)
    w.writerow(["backend", "threads", "ranks", "runs", "nnz"] + PHASES + ["apply_s", "assembly_s",
                                                                          "assembly_over_stream"])
    order = {"Serial": 0, "OpenMP": 1, "Threads": 2, "MPI": 3}
    for key in sorted(groups, key=lambda k: (order.get(k[0], 9), k[1], k[2])):
        runs = groups[key]
        med = {p: statistics.median(r[p] for r in runs) for p in PHASES + ["apply_s"]}
        assembly = med["graph_s"] + med["values_s"]
        w.writerow(list(key) + [len(runs), runs[0]["nnz"]] + ["%.5f" % med[p] for p in PHASES + ["apply_s"]] +
                   ["%.5f" % assembly, "%.3f" % (assembly / med["stream_s"])])


if __name__ == "__main__":
    main()
