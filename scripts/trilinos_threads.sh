#!/usr/bin/env bash
# The Trilinos packages fempd uses, built with OpenMP from Debian's own source
# package of Trilinos 13.2 (the one trilinos-all-dev comes from), into
# build/trilinos-openmp/prefix; then fempd against it in build-openmp/. Long: see
# README ("On threads") for how long it took here. Not part of CI.
#   scripts/trilinos_threads.sh            # Trilinos (once), then fempd in build-openmp/
#   OMP_NUM_THREADS=2 mpirun -np 1 build-openmp/bin/fempd run inputs/...
# Only Kokkos, KokkosKernels, Teuchos, Tpetra, Xpetra, Belos, Ifpack2, Amesos2 and
# MueLu, instantiated for double, int/long long and the OpenMP node only (fempd's types,
# src/linalg/tpetra_types.hpp), no tests: everything else costs build time for nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
top=$root/build/trilinos-openmp
jobs=$(nproc)
# The source package (scripts/kokkos_threads.sh fetches it the same way).
package=$(bash scripts/kokkos_threads.sh where | tail -1)
src=$top/src
if [ ! -f "$src/.stamp" ]; then
  rm -rf "$src" && mkdir -p "$src"
  echo "trilinos_threads: unpacking the source package"
  tar xzf "$package"/trilinos_*.orig.tar.gz -C "$src" --strip-components=1
  tar xJf "$package"/trilinos_*.debian.tar.xz -C "$src"
  while read -r p; do
    case "$p" in ''|'#'*) continue;; esac
    patch -s -d "$src" -p1 < "$src/debian/patches/$p" || echo "trilinos_threads: patch $p not applied"
  done < "$src/debian/patches/series"
  touch "$src/.stamp"
fi

prefix=$top/prefix
if [ ! -f "$prefix/.stamp" ]; then
  t0=$SECONDS
  echo "trilinos_threads: configuring Trilinos (OpenMP)"
  cmake -S "$src" -B "$top/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
    -DCMAKE_C_COMPILER=mpicc -DCMAKE_CXX_COMPILER=mpicxx -DCMAKE_CXX_STANDARD=17 \
    -DBUILD_SHARED_LIBS=ON -DTPL_ENABLE_MPI=ON -DTrilinos_ENABLE_Fortran=OFF \
    -DTrilinos_ASSERT_MISSING_PACKAGES=OFF \
    -DTrilinos_ENABLE_ALL_PACKAGES=OFF -DTrilinos_ENABLE_ALL_OPTIONAL_PACKAGES=OFF \
    -DTrilinos_ENABLE_TESTS=OFF -DTrilinos_ENABLE_EXAMPLES=OFF \
    -DTrilinos_ENABLE_EXPLICIT_INSTANTIATION=ON \
    -DTrilinos_ENABLE_Teuchos=ON -DTrilinos_ENABLE_Kokkos=ON -DTrilinos_ENABLE_KokkosKernels=ON \
    -DTrilinos_ENABLE_Tpetra=ON -DTrilinos_ENABLE_Xpetra=ON -DTrilinos_ENABLE_Belos=ON \
    -DTrilinos_ENABLE_Ifpack2=ON -DTrilinos_ENABLE_Amesos2=ON -DTrilinos_ENABLE_MueLu=ON \
    -DTrilinos_ENABLE_Epetra=OFF -DTrilinos_ENABLE_Zoltan2=OFF -DTrilinos_ENABLE_Galeri=OFF \
    -DTrilinos_ENABLE_OpenMP=ON -DKokkos_ENABLE_OPENMP=ON -DKokkos_ENABLE_SERIAL=ON \
    -DTpetra_INST_OPENMP=ON -DTpetra_INST_SERIAL=OFF \
    -DTpetra_INST_DOUBLE=ON -DTpetra_INST_FLOAT=OFF -DTpetra_INST_COMPLEX_DOUBLE=OFF -DTpetra_INST_COMPLEX_FLOAT=OFF \
    -DTpetra_INST_INT_LONG_LONG=ON -DTpetra_INST_INT_INT=OFF -DTpetra_INST_INT_LONG=OFF \
    -DKokkosKernels_INST_COMPLEX_DOUBLE=OFF -DKokkosKernels_INST_COMPLEX_FLOAT=OFF \
    -DKokkosKernels_INST_EXECSPACE_SERIAL=OFF -DKokkosKernels_INST_OFFSET_INT=OFF \
    -DAmesos2_ENABLE_KLU2=ON -DTPL_ENABLE_BLAS=ON -DTPL_ENABLE_LAPACK=ON > "$top/configure.log"
  echo "trilinos_threads: building Trilinos (OpenMP) on $jobs cores - this takes long"
  cmake --build "$top/build" -j "$jobs" > "$top/build.log" 2>&1 || {
    echo "trilinos_threads: the build failed; see $top/build.log" >&2; tail -20 "$top/build.log" >&2; exit 1; }
  cmake --install "$top/build" > /dev/null
  echo "trilinos_threads: Trilinos (OpenMP) built in $(( (SECONDS - t0) / 60 )) min"
  echo "$(( SECONDS - t0 ))" > "$prefix/build_seconds"
  touch "$prefix/.stamp"
fi

# fempd against it (the Exodus, YAML, JSON, CLI11, muparser libraries stay Debian's).
cmake -S . -B build-openmp -DCMAKE_BUILD_TYPE=Release -DTrilinos_DIR="$prefix/lib/cmake/Trilinos" \
      -DCMAKE_CXX_COMPILER=mpicxx -DFEMPD_INSTALL_RULES=OFF -DFEMPD_BUILD_TESTS=OFF > /dev/null
cmake --build build-openmp -j "$jobs" --target fempd
echo "trilinos_threads: build-openmp/bin/fempd ($(build-openmp/bin/fempd --version))"
