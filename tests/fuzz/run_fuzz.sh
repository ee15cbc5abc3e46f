#!/usr/bin/env bash
# Fuzzes scene parsing and validation with libFuzzer under ASan + UBSan for
# SECONDS (default 60), from a seed corpus of the shipped scenes. Needs clang and
# libclang-rt-14-dev (installed here when missing). Exit status non-zero on a crash.
#   tests/fuzz/run_fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-60}"
bash scripts/bootstrap.sh >/dev/null
bash scripts/apt_install.sh run_fuzz clang libclang-rt-14-dev
inc="-Isrc -I. -isystem /usr/include/trilinos"
mkdir -p build-fuzz/corpus
# Every file of the scene reader (src/scene/ needs nothing but yaml-cpp and muparser).
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined $inc \
  tests/fuzz/fuzz_scene.cpp src/scene/*.cpp \
  -lyaml-cpp -lmuparser -o build-fuzz/fuzz_scene
cp inputs/*.yaml tests/fuzz/regressions/* build-fuzz/corpus/
# -rss_limit_mb and -timeout turn memory blow-ups and hangs into failures too.
ASAN_OPTIONS=detect_leaks=1 build-fuzz/fuzz_scene build-fuzz/corpus -max_total_time="$seconds" \
  -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 2>&1 | tee build-fuzz/last_run.log | tail -25
