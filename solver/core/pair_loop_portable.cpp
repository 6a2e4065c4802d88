/// The portable build of the single-precision pair loop: one pair at a time, with the
/// candidates compacted without branches (the "is it a neighbour?" test stays out of the branch
/// predictor).
#include <cmath>
#include <cstdint>

#include "core/pair_kernel.h"
#include "core/pair_math.h"

namespace shelter {

namespace {

/// A lane of one float.
struct LaneScalar : LaneOne<float> {
  static float sum(F a) { return a; }
  /// No search of its own: the scalar one serves.
  static bool search_rows(const PairConstants&, const int*, float, float, float, RowList&) {
    return false;
  }
  /// Indices j in [b, e), j != self, with |p - x_j|^2 < r2max, appended to out; returns how many.
  static int scan(const float* x, const float* y, const float* z, std::uint32_t b, std::uint32_t e,
                  float px, float py, float pz, float r2max, std::uint32_t self,
                  std::uint32_t* out) {
    int n = 0;
    for (std::uint32_t j = b; j < e; ++j) {
      const float rx = px - x[j], ry = py - y[j], rz = pz - z[j];
      const float r2 = rx * rx + ry * ry + rz * rz;
      out[n] = j;
      n += (r2 < r2max) & (j != self) ? 1 : 0;
    }
    return n;
  }
};

}  // namespace

void pair_loop_portable(const PairLoopArgs& a) {
  run_pair_loop<LaneScalar>(a);
}

void adami_pass_portable(const AdamiArgs& a) {
  run_adami_pass<LaneScalar>(a);
}

void density_gradient_portable(const DensityGradientArgs& a) {
  density_gradient_impl<LaneScalar>(a);
}

FloatKernels portable_kernels() {
  return FloatKernels{"single-portable", pair_loop_portable, adami_pass_portable,
                      density_gradient_portable};
}

}  // namespace shelter
