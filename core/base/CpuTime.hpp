// CPU time of the calling thread and of the whole process (POSIX clock_gettime): what a
// measurement on a loaded machine reports, where the wall time is mostly waiting for a core.
#pragma once
#include <ctime>

namespace ancf {

/// CPU time of the calling thread [s].
inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// CPU time of this process, all its threads [s].
inline double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace ancf
