#!/usr/bin/python3
"""Touch GIB gibibytes of anonymous memory in huge pages, then free it (exit).

Run by benchmarks/peer_petsc.py right before each timed process, fempd's and PETSc's
alike. This VM hands memory a process frees back to its host (the kernel's free page
reporting: /sys/module/page_reporting), and the next process to touch it waits for
the host to supply it again, at about 0.5 GB/s. A process started right after a
large one that freed its memory got it slow; one started right after this script gets
memory that is ready. Measured (benchmarks/notes.md, "The peer study and the memory
the previous process freed"): fempd's 4e5-dof solve took 0.82-0.85 s after another
fempd run, 0.82-0.95 s after this script and 1.04-1.10 s after a PETSc run; PETSc
GAMG's did not change.

usage: settle_memory.py [GIB]   (default 2)
"""
import mmap
import sys

size = int(float(sys.argv[1] if len(sys.argv) > 1 else 2.0) * 2**30)
block = mmap.mmap(-1, size, flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS)
# Huge pages, as fempd asks for them (kokkos_kernels/streaming_alloc.hpp, src/core/runtime.cpp).
block.madvise(mmap.MADV_HUGEPAGE)
for offset in range(0, size, mmap.PAGESIZE):
    block[offset] = 1
block.close()
