/// The SIMD builds of the single-precision pair loop, the boundary pass and the density gradient
/// pass, from one source over Google Highway's portable vectors (libhwy, Debian's libhwy-dev):
/// this file is compiled once per instruction set (Highway's foreach_target: AVX-512, AVX2 on
/// x86-64, NEON on ARM, and the static baseline), each copy in its own namespace, and
/// simd_kernels() hands out the copies this CPU runs, widest first. A lane is a full vector of
/// floats (16, 8 or 4): candidates are scanned and compacted a vector at a time, hits evaluated a
/// vector at a time (each neighbour's packed record loaded and transposed in registers, the
/// boundary's fields gathered). The pair terms are those of core/pair_formulas.h and the loop
/// that of core/pair_math.h, included here once per target.
///
/// Scalable vectors (SVE, RVV) are not compiled: the loop keeps vectors in structures and arrays,
/// which sizeless types forbid; ARM servers with SVE run the NEON copy.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/compact_lanes.h"
#include "core/pair_kernel.h"

// Every target this compiler attains, not only those above the file's baseline: the build
// measures one against another on one machine. SSSE3 and SSE4 are left out (CPUs older than
// 2013, which the portable build serves), so are the scalable ones (see above).
#ifndef HWY_COMPILE_ALL_ATTAINABLE
#define HWY_COMPILE_ALL_ATTAINABLE
#endif
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS \
  (HWY_SSSE3 | HWY_SSE4 | HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/pair_loop_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
#include "core/pair_math.h"  // this target's copy, in shelter::HWY_NAMESPACE

namespace shelter {
namespace HWY_NAMESPACE {

// Highway's scalar target (the file's baseline when no vector target applies) has no block
// operations; the portable build serves such a CPU, so that copy holds nothing.
#if HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
namespace hn = hwy::HWY_NAMESPACE;

/// A lane of one full vector of floats of this target.
struct LaneSimd {
  using D = hn::ScalableTag<float>;
  using DI = hn::RebindToSigned<D>;
  static constexpr int kWidth = static_cast<int>(hn::MaxLanes(D()));
  using F = hn::Vec<D>;
  using M = hn::Mask<D>;
  using I = hn::Vec<DI>;
  using MI = hn::Mask<DI>;

  static F set(float a) { return hn::Set(D(), a); }
  static M tail(int n) { return hn::FirstN(D(), static_cast<std::size_t>(n > 0 ? n : 0)); }
  /// Indices of the hits idx[0 .. kWidth): collect_hits (pair_math.h) pads the buffer past the
  /// last hit with a real one, so every lane holds a valid index and no load is masked.
  static I index(const std::uint32_t* p, M) {
    return hn::LoadU(DI(), reinterpret_cast<const std::int32_t*>(p));
  }
  static F gather(const float* base, I j, M) { return hn::GatherIndex(D(), base, j); }
  /// The 8 packed fields of neighbours idx[0 .. kWidth), one vector per field, by loads and an
  /// in-register transpose instead of 8 gathers. Each neighbour's record is two 128-bit blocks
  /// (fields 0-3, 4-7). Vector t[k] holds in its block b the first block of neighbour 4b + k and
  /// t[k + 4] the second; a 4 x 4 transpose inside every block then leaves field f of neighbours
  /// 4b .. 4b + 3 in block b of out[f]: lane l is neighbour l, as a gather would give.
  static HWY_INLINE void load_packed(const float* packed, const std::uint32_t* idx, F* out) {
    load_packed_in(D(), packed, idx, out);
  }
  /// load_packed for descriptor dv (a template, so that only the branch of this vector's width
  /// is compiled).
  template <class DV>
  static HWY_INLINE void load_packed_in(DV dv, const float* packed, const std::uint32_t* idx,
                                        hn::Vec<DV>* out) {
    static_assert(kPackedFields == 8, "the packed record is two blocks of 4 floats");
    using T = hn::TFromD<DV>;
    constexpr int kBlocks = static_cast<int>(hn::MaxLanes(dv)) / 4;
    static_assert(kBlocks >= 1, "vectors of whole 128-bit blocks");
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
    if constexpr (kBlocks == 4) {  // the only 512-bit targets
      // AVX-512's own order, with half the loads: t[k] = (neighbour k | neighbour k + 4) and
      // t[k + 4] = (k + 8 | k + 12), whole records of 256 bits. After the transpose inside
      // blocks, s[f] holds field f of 0-3, f + 4 of 0-3, f of 4-7, f + 4 of 4-7 (and s[f + 4]
      // the same of 8-15); one shuffle of 128-bit blocks per field puts the lanes in order.
      const hn::Half<DV> dh;
      auto record = [&](int neighbour) {
        return hn::LoadU(dh, packed + kPackedFields * static_cast<std::size_t>(idx[neighbour]));
      };
      hn::Vec<DV> t[8], q[8];
      for (int k = 0; k < 4; ++k) {
        t[k] = hn::Combine(dv, record(k + 4), record(k));
        t[k + 4] = hn::Combine(dv, record(k + 12), record(k + 8));
      }
      transpose_blocks(dv, t, q);
      transpose_blocks(dv, t + 4, q + 4);
      for (int f = 0; f < 4; ++f) {
        out[f] = hn::Vec<DV>{_mm512_shuffle_f32x4(q[f].raw, q[f + 4].raw, _MM_SHUFFLE(2, 0, 2, 0))};
        out[f + 4] =
            hn::Vec<DV>{_mm512_shuffle_f32x4(q[f].raw, q[f + 4].raw, _MM_SHUFFLE(3, 1, 3, 1))};
      }
    } else  // the other widths: the generic transpose below
#endif
    {
      static_assert(kBlocks <= 2, "512-bit vectors take the AVX-512 branch above");
      const hn::FixedTag<T, 4> d4;
      auto block = [&](int neighbour, int half) {
        return hn::LoadU(
            d4, packed + kPackedFields * static_cast<std::size_t>(idx[neighbour]) + 4 * half);
      };
      hn::Vec<DV> t[8];
      for (int k = 0; k < 4; ++k)
        for (int half = 0; half < 2; ++half) {
          if constexpr (kBlocks == 1)
            t[k + 4 * half] = block(k, half);
          else
            t[k + 4 * half] = hn::Combine(dv, block(4 + k, half), block(k, half));
        }
      transpose_blocks(dv, t, out);
      transpose_blocks(dv, t + 4, out + 4);
    }
  }
  /// The 4 x 4 transpose inside every 128-bit block of r[0..3]: block b of o[f] gets lane f of
  /// block b of r[0], r[1], r[2], r[3].
  template <class DV>
  static HWY_INLINE void transpose_blocks(DV dv, const hn::Vec<DV>* r, hn::Vec<DV>* o) {
    const hn::Repartition<std::uint64_t, DV> d64;
    // u0 = (r0 0, r1 0, r0 1, r1 1), u1 = (r0 2, r1 2, r0 3, r1 3), likewise u2, u3 from r2, r3;
    // their 64-bit halves interleaved give one lane each.
    const auto u0 = hn::BitCast(d64, hn::InterleaveLower(r[0], r[1]));
    const auto u1 = hn::BitCast(d64, hn::InterleaveUpper(dv, r[0], r[1]));
    const auto u2 = hn::BitCast(d64, hn::InterleaveLower(r[2], r[3]));
    const auto u3 = hn::BitCast(d64, hn::InterleaveUpper(dv, r[2], r[3]));
    o[0] = hn::BitCast(dv, hn::InterleaveLower(u0, u2));
    o[1] = hn::BitCast(dv, hn::InterleaveUpper(d64, u0, u2));
    o[2] = hn::BitCast(dv, hn::InterleaveLower(u1, u3));
    o[3] = hn::BitCast(dv, hn::InterleaveUpper(d64, u1, u3));
  }
  static F sqrt(F a) {
    return hn::Sqrt(a);
  }
  /// 1/a: on x86 the hardware estimate (12 or 14 bits) and one Newton step (22-23 bits), as the
  /// loop's tolerance allows; elsewhere a division (NEON's estimate has 8 bits).
  static F rcp(F a) {
#if HWY_ARCH_X86
    const F x = hn::ApproximateReciprocal(a);
    return x * hn::NegMulAdd(a, x, set(2.f));
#else
    return hn::Div(set(1.f), a);
#endif
  }
  static M less(F a, F b) {
    return hn::Lt(a, b);
  }
  static F select(M m, F a, F b) {
    return hn::IfThenElse(m, a, b);
  }
  static F zero_unless(M m, F a) {
    return hn::IfThenElseZero(m, a);
  }
  static float sum(F a) {
    return hn::GetLane(hn::SumOfLanes(D(), a));
  }

  /// The lanes of v that m selects, stored from out on (a full vector is written; the buffers
  /// have room); returns how many. Compressed in a register and stored whole: AVX-512's
  /// compress straight to memory (Highway's CompressStore there) is microcoded on AMD Zen 4 and
  /// made the whole loop 3-4 times slower.
  static HWY_INLINE int store_compressed(I v, MI m, std::int32_t* out) {
    const DI di;
#if HWY_TARGET == HWY_AVX2
    std::uint8_t bits = 0;
    hn::StoreMaskBits(di, m, &bits);
    const hn::RebindToUnsigned<DI> du;
    const auto packed = hn::Set(du, kCompactLanes.lanes[bits]);
    const auto lane = hn::And(hn::Shr(packed, hn::ShiftLeft<2>(hn::Iota(du, 0))), hn::Set(du, 7));
    hn::StoreU(hn::TableLookupLanes(v, hn::IndicesFromVec(di, hn::BitCast(di, lane))), di, out);
#else
    hn::StoreU(hn::Compress(v, m), di, out);
#endif
    return static_cast<int>(hn::CountTrue(di, m));
  }

  /// The 25 rows of a reach-2 search on a grid with no periodic axis, a vector of rows at a
  /// time: the same culling and trimming as search_rows_scalar (pair_math.h), then the kept rows
  /// compacted. Other grids return false (the scalar search serves them).
  static HWY_INLINE bool search_rows(const PairConstants& c, const int* cell, float x, float y,
                                     float z, RowList& out) {
    if (c.reach != 2 || c.periodic_x || c.periodic_y) return false;
    out.shifted = false;
    const D d;
    const DI di;
    const F r2 = set(c.radius * c.radius * 1.0001f), zero = hn::Zero(d);
    const F big = set(3.0e38f), nbig = set(-3.0e38f);
    const F inv_cell_x = set(1.f / c.cell_x), last_x = set(static_cast<float>(c.nx - 1));
    const F margin = set(1e-4f * c.cell_x);
    const F vx = set(x), vy = set(y), vz = set(z);
    const I one = hn::Set(di, 1);
    // Distance from v to cell index ci of an axis with n cells of size s; the edge cells reach
    // to infinity (slab_distance).
    auto slab = [&](I ci, int n, float s, F v) {
      const F lo0 = hn::ConvertTo(d, ci) * set(s);
      const F hi0 = lo0 + set(s);
      const F lo = hn::IfThenElse(hn::RebindMask(d, hn::Lt(ci, one)), nbig, lo0);
      const F hi = hn::IfThenElse(hn::RebindMask(d, hn::Gt(ci, hn::Set(di, n - 2))), big, hi0);
      return hn::Max(hn::Max(lo - v, v - hi), zero);
    };
    auto cell_of = [&](F v) {
      return hn::ConvertTo(di, hn::Min(hn::Max(v * inv_cell_x, zero), last_x));
    };
    const I minus_one = hn::Set(di, -1);
    int n = 0;
    for (int first = 0; first < 25; first += kWidth) {
      const I l = hn::Iota(di, first);  // row number: l = 5 (dz + 2) + (dy + 2)
      // l / 5 as l * 13 >> 6, exact for l < 32.
      const I dz5 = hn::ShiftRight<6>(l * hn::Set(di, 13));
      const I dy5 = l - dz5 * hn::Set(di, 5);
      const I zc = dz5 + hn::Set(di, cell[2] - 2), yc = dy5 + hn::Set(di, cell[1] - 2);
      MI keep = hn::And(hn::Lt(l, hn::Set(di, 25)),
                        hn::And(hn::And(hn::Gt(zc, minus_one), hn::Lt(zc, hn::Set(di, c.nz))),
                                hn::And(hn::Gt(yc, minus_one), hn::Lt(yc, hn::Set(di, c.ny)))));
      const F dzd = slab(zc, c.nz, c.cell_z, vz), dyd = slab(yc, c.ny, c.cell_y, vy);
      const F d2 = hn::MulAdd(dzd, dzd, dyd * dyd);
      keep = hn::And(keep, hn::RebindMask(di, hn::Lt(d2, r2)));
      const F ext = hn::Sqrt(hn::Max(r2 - d2, zero)) + margin;
      const I x0 = hn::Max(cell_of(vx - ext), hn::Set(di, cell[0] - 2));
      const I x1 = hn::Min(cell_of(vx + ext), hn::Set(di, cell[0] + 2));
      keep = hn::And(keep, hn::Lt(x0, x1 + one));
      const I row = hn::Set(di, c.nx) * (yc + zc * hn::Set(di, c.ny));
      store_compressed(row + x0, keep, out.c0 + n);
      n += store_compressed(row + x1 + one, keep, out.c1 + n);
    }
    out.n = n;
    return true;
  }

  /// Indices j in [b, e), j != self, with |p - x_j|^2 < r2max, appended to out (which has room
  /// for a vector more than the hits); returns how many.
  static HWY_INLINE int scan(const float* x, const float* y, const float* z, std::uint32_t b,
                             std::uint32_t e, float px, float py, float pz, float r2max,
                             std::uint32_t self, std::uint32_t* out) {
    const D d;
    const DI di;
    const F vpx = set(px), vpy = set(py), vpz = set(pz), vr2 = set(r2max);
    const I iota = hn::Iota(di, 0), vself = hn::Set(di, static_cast<std::int32_t>(self));
    std::int32_t* o = reinterpret_cast<std::int32_t*>(out);
    int n = 0;
    // Whole vectors up to the row's end: the arrays hold kPositionPad readable floats past the
    // last particle, and the lanes past e are masked out.
    for (std::uint32_t j = b; j < e; j += kWidth) {
      const M valid = tail(static_cast<int>(e - j));
      const F rx = vpx - hn::LoadU(d, x + j), ry = vpy - hn::LoadU(d, y + j),
              rz = vpz - hn::LoadU(d, z + j);
      const F r2 = hn::MulAdd(rx, rx, hn::MulAdd(ry, ry, rz * rz));
      const I jv = hn::Set(di, static_cast<std::int32_t>(j)) + iota;
      const MI hit =
          hn::And(hn::RebindMask(di, hn::And(valid, hn::Lt(r2, vr2))), hn::Ne(jv, vself));
      n += store_compressed(jv, hit, o + n);
    }
    return n;
  }
};

void PairLoopSimd(const PairLoopArgs& a) {
  run_pair_loop<LaneSimd>(a);
}

void AdamiPassSimd(const AdamiArgs& a) {
  run_adami_pass<LaneSimd>(a);
}

void DensityGradientSimd(const DensityGradientArgs& a) {
  density_gradient_impl<LaneSimd>(a);
}
#endif  // a vector target

}  // namespace HWY_NAMESPACE
}  // namespace shelter
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace shelter {
namespace {

/// One compiled copy: its Highway target bit and its entry points (null when not compiled).
struct SimdCopy {
  std::int64_t target;
  FloatKernels kernels;
};

#define SHELTER_SIMD_COPY(T, NAME)                                       \
  SimdCopy {                                                             \
    HWY_##T, FloatKernels {                                              \
      NAME, HWY_CHOOSE_##T(PairLoopSimd), HWY_CHOOSE_##T(AdamiPassSimd), \
          HWY_CHOOSE_##T(DensityGradientSimd)                            \
    }                                                                    \
  }

/// Widest first. EMU128 (Highway's scalar emulation) is left out: the portable build serves.
const SimdCopy kCopies[] = {
    SHELTER_SIMD_COPY(AVX3, "single-avx512"),
    SHELTER_SIMD_COPY(AVX2, "single-avx2"),
    SHELTER_SIMD_COPY(NEON, "single-neon"),
};

#undef SHELTER_SIMD_COPY

}  // namespace

int simd_kernels(FloatKernels* out, int capacity) {
  const std::int64_t supported = hwy::SupportedTargets();
  int n = 0;
  for (const SimdCopy& c : kCopies)
    if (c.kernels.pair_loop && (supported & c.target) && n < capacity) out[n++] = c.kernels;
  return n;
}

}  // namespace shelter
#endif  // HWY_ONCE
