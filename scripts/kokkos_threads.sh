#!/usr/bin/env bash
# fempd's kernels on host threads. Debian's Trilinos ships Kokkos with the Serial
# space only, so this builds the same Kokkos (3.4, from Debian's source package of
# Trilinos 13.2) with OpenMP and with Threads, then kokkos_kernels/ and its direct
# tests (tests/kokkos_kernels/direct/: no Tpetra, MPI or YAML) against each, and:
#   - runs the direct tests at 1, 2 and 4 threads on both backends and compares the
#     digests they write with the Serial build's (tests/kokkos_kernels/direct/compare_digests.py);
#   - runs them under ThreadSanitizer: Kokkos with OpenMP, built with clang 14 and
#     TSan, on LLVM's OpenMP runtime with Archer (libarcher.so), which tells TSan how
#     OpenMP orders threads. Neither GCC's libgomp nor Kokkos 3.4's Threads backend
#     (volatile spin-waits) can be seen through: TSan reports every kernel there.
#     Suppressions, each argued: tests/kokkos_kernels/direct/tsan.supp. A kernel
#     written to race (race_demo) must be reported, so the check is known to bite.
# Idempotent. The source and the three Kokkos installs depend on Debian's Trilinos
# source package alone, not on this tree, so they are cached outside it, per version, in
# $FEMPD_CACHE (default /var/cache/fempd, or ~/.cache/fempd when that is not writable):
# a clean clone (CI) rebuilds only the kernels. Those builds are under build/threads/.
#
# Usage: scripts/kokkos_threads.sh [kokkos|build|test]   (default: test)
#   kokkos only the source and the three Kokkos installs
#   build  those, and the kernels, their tests and fempd_bench_kernels against each
#          (benchmarks/run_threads.sh times them)
#   test   everything above (what CI runs; a few minutes after the first time)
#   where  fetch the source package if needed, then print the folder that holds it
#          (scripts/trilinos_threads.sh builds the rest of Trilinos from it)
# The Serial reference comes from the main build (built here if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
top=$root/build/threads
mode=${1:-test}
trilinos_version=$(dpkg-query -W -f='${source:Version}' trilinos-all-dev 2>/dev/null || true)
cache_root=${FEMPD_CACHE:-/var/cache/fempd}
mkdir -p "$cache_root" 2>/dev/null && [ -w "$cache_root" ] || cache_root=$HOME/.cache/fempd
cache=$cache_root/kokkos-threads-${trilinos_version:-unknown}
mkdir -p "$cache"
case "$mode" in
  kokkos|build|test|where) ;;
  *) echo "kokkos_threads: unknown mode '$mode' (kokkos, build, test or where)" >&2; exit 2 ;;
esac
jobs=$(nproc)
mkdir -p "$top"

# dpkg-source; the TSan build
bash scripts/apt_install.sh kokkos_threads dpkg-dev patch clang-14 libomp-14-dev libclang-rt-14-dev

# 1. Debian's source package of Trilinos (the one trilinos-all-dev is built from),
#    through a deb-src list of our own: the machine's apt sources are left alone.
src=$cache/src/kokkos
if [ ! -f "$cache/src/.stamp" ]; then
  apt_dir=$cache/apt
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/archives/partial" "$cache/src"
  cat > "$apt_dir/sources.list" <<'EOF'
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main
EOF
  apt_opts=(-o "Dir::Etc::sourcelist=$apt_dir/sources.list" -o "Dir::Etc::sourceparts=-"
            -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache" -o "APT::Sandbox::User=root")
  echo "kokkos_threads: fetching Debian's source package of trilinos"
  apt-get "${apt_opts[@]}" update -qq
  # The version the installed Trilinos was built from (13.2.0-4 on Debian 12).
  (cd "$cache/src" && apt-get "${apt_opts[@]}" source --download-only -qq "trilinos${trilinos_version:+=$trilinos_version}")
  # Only packages/kokkos is needed (the full tree is 1 GB): extract it, with the
  # Debian patches that touch it.
  rm -rf "$cache/src/tree" && mkdir -p "$cache/src/tree"
  tar xzf "$cache"/src/trilinos_*.orig.tar.gz -C "$cache/src/tree" --strip-components=1 --wildcards '*/packages/kokkos/*'
  tar xJf "$cache"/src/trilinos_*.debian.tar.xz -C "$cache/src/tree"
  while read -r p; do
    case "$p" in ''|'#'*) continue;; esac
    if grep -q '^+++ b/packages/kokkos/' "$cache/src/tree/debian/patches/$p"; then
      patch -s -d "$cache/src/tree" -p1 < "$cache/src/tree/debian/patches/$p"
    fi
  done < "$cache/src/tree/debian/patches/series"
  rm -rf "$src" && mv "$cache/src/tree/packages/kokkos" "$src" && rm -rf "$cache/src/tree"
  touch "$cache/src/.stamp"
fi
if [ "$mode" = where ]; then echo "$cache/src"; exit 0; fi

# 2. Kokkos installs: <name> <extra cmake options...>
build_kokkos() {
  local name=$1; shift
  local prefix=$cache/kokkos-$name
  [ -f "$prefix/.stamp" ] && return 0
  echo "kokkos_threads: building Kokkos ($name)"
  local t0=$SECONDS
  cmake -S "$src" -B "$cache/kokkos-build-$name" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
        -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_SERIAL=ON "$@" >/dev/null
  cmake --build "$cache/kokkos-build-$name" -j "$jobs" >/dev/null
  cmake --install "$cache/kokkos-build-$name" >/dev/null
  echo "kokkos_threads: Kokkos ($name) built in $((SECONDS - t0)) s"
  touch "$prefix/.stamp"
}
tsan=(-DCMAKE_CXX_COMPILER=clang++-14 "-DCMAKE_CXX_FLAGS=-fsanitize=thread -g -O1"
      -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread)
build_kokkos openmp -DKokkos_ENABLE_OPENMP=ON
build_kokkos threads -DKokkos_ENABLE_PTHREAD=ON
build_kokkos tsan -DKokkos_ENABLE_OPENMP=ON "${tsan[@]}"
[ "$mode" = kokkos ] && exit 0

# 3. kokkos_kernels/ with its direct tests and the kernel benchmark, against each.
source scripts/ccache_env.sh
build_kernels() {
  local name=$1; shift
  cmake -S "$root/kokkos_kernels/standalone" -B "$top/kernels-$name" -DCMAKE_BUILD_TYPE=Release \
        -DKokkos_ROOT="$cache/kokkos-$name" "${launcher[@]}" "$@" >/dev/null
  cmake --build "$top/kernels-$name" -j "$jobs" >/dev/null
}
build_kernels openmp
build_kernels threads
build_kernels tsan "${tsan[@]}"

if [ "$mode" = test ]; then
  # The Serial reference: the same tests in the main build (Debian's Kokkos).
  FEMPD_TARGETS=test_kernels_direct bash scripts/bootstrap.sh >/dev/null
  digests=$top/digests
  rm -rf "$digests" && mkdir -p "$digests"
  run() {  # run <label> <binary> [args]: the direct tests, their digest to digests/<label>
    local label=$1 bin=$2; shift 2
    FEMPD_KERNEL_DIGEST="$digests/$label.txt" "$bin" --gtest_brief=1 "$@" > "$digests/$label.log" 2>&1 || {
      echo "kokkos_threads: direct kernel tests failed ($label):" >&2; tail -40 "$digests/$label.log" >&2; exit 1; }
    echo "kokkos_threads: direct kernel tests passed ($label)"
  }
  run serial build/bin/test_kernels_direct
  for n in 1 2 4; do
    OMP_NUM_THREADS=$n OMP_PROC_BIND=false run "openmp-$n" "$top/kernels-openmp/bin/test_kernels_direct" --kokkos-threads=$n
    run "threads-$n" "$top/kernels-threads/bin/test_kernels_direct" --kokkos-threads=$n
  done
  /usr/bin/python3 tests/kokkos_kernels/direct/compare_digests.py "$digests/serial.txt" "$digests"/openmp-*.txt "$digests"/threads-*.txt

  # The race check. halt_on_error: the first report fails the run.
  export TSAN_OPTIONS="halt_on_error=1 suppressions=$root/tests/kokkos_kernels/direct/tsan.supp"
  export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so OMP_PROC_BIND=false
  for n in 2 4; do
    OMP_NUM_THREADS=$n run "tsan-$n" "$top/kernels-tsan/bin/test_kernels_direct"
  done
  # The check must be able to fail: a kernel that scatters without an atomic.
  if OMP_NUM_THREADS=2 "$top/kernels-tsan/bin/race_demo" > "$digests/race_demo.log" 2>&1; then
    echo "kokkos_threads: race_demo ran clean under TSan - the race check sees nothing" >&2; exit 1
  fi
  grep -q "SUMMARY: ThreadSanitizer: data race .*race_demo.cpp" "$digests/race_demo.log" || {
    echo "kokkos_threads: race_demo failed without a TSan report of its race:" >&2; tail -20 "$digests/race_demo.log" >&2; exit 1; }
  echo "kokkos_threads: TSan reports the race planted in race_demo, and none in the kernels"
fi
