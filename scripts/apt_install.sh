#!/usr/bin/env bash
# Installs those of the named Debian packages that are missing (as root, or through
# sudo), quietly; does nothing when all are there. Every script that needs a package
# goes through here (scripts/bootstrap.sh, scripts/kokkos_threads.sh, tests/fuzz/,
# benchmarks/).
#   scripts/apt_install.sh WHO PACKAGE...      (WHO names the caller in messages)
set -euo pipefail
who="$1"
shift
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "$who: installing ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then sudo=""; elif command -v sudo >/dev/null; then sudo="sudo"; else
  echo "$who: need root (or sudo) to install: ${missing[*]}" >&2
  exit 1
fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
