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
# Free page reporting hands freed memory back to a VM's host, which then supplies it
# slowly on the next touch (benchmarks/settle_memory.py); "none" where it is absent.
if [ -d /sys/module/page_reporting/parameters ]; then
  echo "page_reporting: order $(cat /sys/module/page_reporting/parameters/page_reporting_order 2>/dev/null)," \
       "min_free_ms $(cat /sys/module/page_reporting/parameters/min_free_ms 2>/dev/null)"
else
  echo "page_reporting: none"
fi
