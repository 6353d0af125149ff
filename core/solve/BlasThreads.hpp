// The threads of the BLAS under CHOLMOD. Debian's OpenBLAS (OpenMP build) runs every BLAS call
// on omp_get_max_threads() threads; for the many small supernodes of a plate's factorization
// that costs more than it gains, and on a machine whose cores are busy it waits for threads
// that are not scheduled (measured: the 64 × 64 explicit set-up took 2.8 s of wall time for
// 0.3 s of CPU time). So CHOLMOD's calls run with one BLAS thread, unless the environment
// variable ANCF_BLAS_THREADS asks for more; the element loops keep their OpenMP threads.
#pragma once
#include <cstdlib>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace ancf {

/// While it lives, OpenMP regions (and so OpenBLAS calls) of this thread use
/// ANCF_BLAS_THREADS threads (default 1).
class BlasThreads {
 public:
  BlasThreads() {
#ifdef _OPENMP
    saved_ = omp_get_max_threads();
    static const int n = [] {  // read once: a mass solve of a small model takes microseconds
      const char* env = std::getenv("ANCF_BLAS_THREADS");
      const int k = env ? std::atoi(env) : 1;
      return k > 0 ? k : 1;
    }();
    omp_set_num_threads(n);
#endif
  }
  ~BlasThreads() {
#ifdef _OPENMP
    omp_set_num_threads(saved_);
#endif
  }
  BlasThreads(const BlasThreads&) = delete;
  BlasThreads& operator=(const BlasThreads&) = delete;

 private:
  int saved_ = 1;
};

}  // namespace ancf
