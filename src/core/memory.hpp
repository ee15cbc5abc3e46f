// Peak resident memory of this process (getrusage), for the run summary.
#pragma once

#include <sys/resource.h>

namespace fempd {

inline double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

}  // namespace fempd
