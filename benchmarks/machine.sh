#!/usr/bin/env bash
# Prints the machine a benchmark ran on (one "key: value" per line).
echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
echo "cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1)"
echo "cores: $(nproc)"
echo "memory: $(free -g | awk '/^Mem:/ {print $2 " GiB"}')"
echo "kernel: $(uname -r)"
echo "compiler: $(c++ --version | head -1)"
echo "trilinos: $(dpkg-query -W -f='${Version}' trilinos-all-dev 2>/dev/null)"
echo "mpi: $(mpirun --version 2>/dev/null | head -1)"
echo "thp: $(cat /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null)"
echo "commit: $(git rev-parse --short HEAD 2>/dev/null)"
