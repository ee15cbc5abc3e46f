# Sourced by the build scripts (bootstrap.sh, tests/sanitize.sh, kokkos_threads.sh):
# compile through ccache when it is installed (bootstrap.sh installs it), so that a
# clean clone on a machine that has built the same sources before (CI) recompiles only
# what changed. The cache is keyed on the preprocessed source and the flags; paths are
# taken relative to the clone, so every clone shares it. Sets `launcher` to the CMake
# option (empty without ccache).
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
