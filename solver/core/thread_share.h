#pragma once
/// The calling OpenMP thread's contiguous share of n items, for loops whose result must not
/// depend on how the items fall to threads (each thread fills its own block; the blocks are
/// joined in order).
#ifdef _OPENMP
#include <omp.h>
#endif

namespace shelter {

/// One thread's number and its items [lo, hi) of n split into equal contiguous runs.
struct ThreadShare {
  int thread;  ///< the thread's number in the team
  long lo;     ///< its first item
  long hi;     ///< one past its last item
};

/// The share of the calling thread inside a parallel region (the whole range outside one).
inline ThreadShare thread_share(long n) {
#ifdef _OPENMP
  const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
  const int t = 0, nt = 1;
#endif
  return {t, n * t / nt, n * (t + 1) / nt};
}

}  // namespace shelter
