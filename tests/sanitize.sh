#!/usr/bin/env bash
# The quick test tier under AddressSanitizer + UndefinedBehaviorSanitizer (fempd's
# own code instrumented; Trilinos and MPI are not), in build-asan/. Leak checking is
# off: Open MPI keeps allocations alive until exit by design. Tests labelled
# no_sanitize (a SIGTERM campaign, the Python benchmark sweeps) are left to scripts/test.sh.
# To keep CI short, the scenes run here on two ranks only (their one-rank runs take the
# same code paths; plate2d_fracture alone took 80 s under ASan) and test_app runs at two
# and three ranks, the crack-growth tests (test_fracture) at two only (four oversubscribe
# two cores, three already splits unevenly; one rank takes the paths of two without their
# ghosts, and runs unsanitized in scripts/test.sh), and test_fracture_growth's likewise,
# without the state-based strip, whose code paths the state-based centre crack takes in
# a fifth of its time.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh >/dev/null   # packages (and the normal build)
source scripts/mpi_env.sh
source scripts/ccache_env.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFEMPD_SANITIZE=ON "${launcher[@]}" >/dev/null
cmake --build build-asan -j "$(nproc)"
cd build-asan
export ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1
ctest --output-on-failure -j "$(nproc)" -LE "stress|no_sanitize" -E '^scene\..*\.np1$|^test_app\.np[14]$|^test_fracture(_growth)?\.'
ctest --output-on-failure -R '^test_fracture\.np2$'
GTEST_FILTER='-Fracture/TaperedStrip.GrowsItsCrackStablyAndStraight/lps' ctest --output-on-failure -R '^test_fracture_growth\.np2$'
