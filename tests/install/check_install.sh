#!/usr/bin/env bash
# Installs the build tree BUILD into a fresh prefix, builds tests/install/consumer
# against it with find_package(fempd), and runs it.
# Usage: check_install.sh BUILD WORK MPIRUN...
set -euo pipefail
build=$1 work=$2
shift 2
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/fempd"
test -f "$work/prefix/include/fempd/app/run_scene.hpp"
cmake -S "$(dirname "$0")/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$@" "$work/consumer/consumer"
