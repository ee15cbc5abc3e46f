#!/usr/bin/env python3
"""Compares the digests of the direct kernel tests (tests/kokkos_kernels/direct/digest.hpp)
of other builds with a reference build's: every record present in both, `exact`
records the same hash, `close` records within their tolerance times their scale.

Usage: compare_digests.py REFERENCE OTHER...   (exit 1 on any difference)
"""
import sys


def read(path):
    records = {}
    with open(path) as f:
        for line in f:
            kind, name, *rest = line.split(" ", 5)
            records[name] = (kind, rest)
    if not records:
        sys.exit(f"compare_digests: {path} holds no records")
    return records


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    ref = read(sys.argv[1])
    bad = 0
    for path in sys.argv[2:]:
        other = read(path)
        missing = sorted(set(ref) ^ set(other))
        if missing:
            print(f"{path}: records not in both: {', '.join(missing[:5])}")
            bad += 1
        exact = close = 0
        worst = 0.0
        for name in sorted(set(ref) & set(other)):
            (kind, a), (_, b) = ref[name], other[name]
            if kind == "exact":
                exact += 1
                if a[:2] != b[:2]:
                    print(f"{path}: {name} differs bitwise from the reference")
                    bad += 1
            else:
                close += 1
                va, vb, scale, tol = float(a[0]), float(b[0]), float(a[1]), float(a[2])
                err = abs(va - vb) / scale
                worst = max(worst, err)
                if err > tol:
                    print(f"{path}: {name} {vb!r} vs {va!r}: {err:.2e} of its scale, tolerance {tol:g}")
                    bad += 1
        print(f"{path}: {exact} exact records equal bit for bit, {close} close records within "
              f"{worst:.1e} of their scale")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
