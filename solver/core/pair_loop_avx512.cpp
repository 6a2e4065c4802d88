/// The hand-written AVX-512 build of the single-precision pair loop, from before the one SIMD
/// source (pair_loop_simd.cpp): kept only as the old path to measure that source against
/// ("single-avx512-intrinsics", RunOptions::float_build); never the default. 16 candidates scanned
/// and compacted per instruction (a masked compare and a register compress), 16 hits evaluated at a
/// time with gathers. Compiled with AVX-512 flags whatever the build's -march; offered only when
/// the CPU has AVX-512 F/BW/DQ/VL. Uses no inline code from outside this file (see pair_kernel.h).
#include "core/pair_kernel.h"

#if defined(__x86_64__) && defined(__AVX512F__) && defined(__AVX512BW__) && \
    defined(__AVX512DQ__) && defined(__AVX512VL__)
// GCC 12 reports its own intrinsics' "undefined" placeholders (avx512fintrin.h, `__Y = __Y`)
// as maybe uninitialised when they are inlined here; the warning is about the header, not us.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>

#include "core/pair_math.h"

namespace shelter {

namespace {

/// 16 floats.
struct V16 {
  __m512 v;
};
inline V16 operator+(V16 a, V16 b) {
  return {_mm512_add_ps(a.v, b.v)};
}
inline V16 operator-(V16 a, V16 b) {
  return {_mm512_sub_ps(a.v, b.v)};
}
inline V16 operator*(V16 a, V16 b) {
  return {_mm512_mul_ps(a.v, b.v)};
}

/// A lane of 16 floats in one AVX-512 register.
struct LaneAvx512 {
  static constexpr int kWidth = 16;
  using F = V16;
  using M = __mmask16;
  using I = __m512i;
  static F set(float a) { return {_mm512_set1_ps(a)}; }
  static M tail(int n) { return n >= 16 ? static_cast<M>(0xFFFF) : static_cast<M>((1u << n) - 1u); }
  static I index(const std::uint32_t* p, M m) { return _mm512_maskz_loadu_epi32(m, p); }
  static F gather(const float* base, I j, M m) {
    return {_mm512_mask_i32gather_ps(_mm512_setzero_ps(), m, j, base, 4)};
  }
  /// The 8 packed fields of neighbours idx[0..15] (all valid indices), transposed into one
  /// register per field: 16 loads of 32 bytes and an 8 x 8 transpose in each 256-bit half
  /// (lane l holds neighbour l), in place of 8 gathers.
  static void load_packed(const float* packed, const std::uint32_t* idx, F* out) {
    __m512 t[8];
    for (int l = 0; l < 8; ++l) {
      const __m256 lo = _mm256_loadu_ps(packed + kPackedFields * static_cast<std::size_t>(idx[l]));
      const __m256 hi =
          _mm256_loadu_ps(packed + kPackedFields * static_cast<std::size_t>(idx[l + 8]));
      t[l] = _mm512_insertf32x8(_mm512_castps256_ps512(lo), hi, 1);
    }
    const __m512 u0 = _mm512_unpacklo_ps(t[0], t[1]), u1 = _mm512_unpackhi_ps(t[0], t[1]);
    const __m512 u2 = _mm512_unpacklo_ps(t[2], t[3]), u3 = _mm512_unpackhi_ps(t[2], t[3]);
    const __m512 u4 = _mm512_unpacklo_ps(t[4], t[5]), u5 = _mm512_unpackhi_ps(t[4], t[5]);
    const __m512 u6 = _mm512_unpacklo_ps(t[6], t[7]), u7 = _mm512_unpackhi_ps(t[6], t[7]);
    const __m512 s0 = _mm512_shuffle_ps(u0, u2, 0x44), s1 = _mm512_shuffle_ps(u0, u2, 0xEE);
    const __m512 s2 = _mm512_shuffle_ps(u1, u3, 0x44), s3 = _mm512_shuffle_ps(u1, u3, 0xEE);
    const __m512 s4 = _mm512_shuffle_ps(u4, u6, 0x44), s5 = _mm512_shuffle_ps(u4, u6, 0xEE);
    const __m512 s6 = _mm512_shuffle_ps(u5, u7, 0x44), s7 = _mm512_shuffle_ps(u5, u7, 0xEE);
    // 128-bit blocks: (a0, b0, a2, b2) gives fields 0-3, (a1, b1, a3, b3) fields 4-7.
    const __m512i low = _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 8, 9, 10, 11, 24, 25, 26, 27);
    const __m512i high =
        _mm512_setr_epi32(4, 5, 6, 7, 20, 21, 22, 23, 12, 13, 14, 15, 28, 29, 30, 31);
    out[0].v = _mm512_permutex2var_ps(s0, low, s4);
    out[1].v = _mm512_permutex2var_ps(s1, low, s5);
    out[2].v = _mm512_permutex2var_ps(s2, low, s6);
    out[3].v = _mm512_permutex2var_ps(s3, low, s7);
    out[4].v = _mm512_permutex2var_ps(s0, high, s4);
    out[5].v = _mm512_permutex2var_ps(s1, high, s5);
    out[6].v = _mm512_permutex2var_ps(s2, high, s6);
    out[7].v = _mm512_permutex2var_ps(s3, high, s7);
  }
  static F sqrt(F a) { return {_mm512_sqrt_ps(a.v)}; }
  /// 1/a from the 14-bit estimate and one Newton step (about 23 bits).
  static F rcp(F a) {
    const __m512 x = _mm512_rcp14_ps(a.v);
    return {_mm512_mul_ps(x, _mm512_fnmadd_ps(a.v, x, _mm512_set1_ps(2.f)))};
  }
  static M less(F a, F b) { return _mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ); }
  static F select(M m, F a, F b) { return {_mm512_mask_blend_ps(m, b.v, a.v)}; }
  static F zero_unless(M m, F a) { return {_mm512_maskz_mov_ps(m, a.v)}; }
  static float sum(F a) { return _mm512_reduce_add_ps(a.v); }
  /// The 25 rows of a reach-2 search on a grid with no periodic axis, 16 at a time: the same
  /// culling and trimming as search_rows_scalar (pair_math.h), then the kept rows compacted.
  /// Other grids return false (the scalar search serves them).
  static bool search_rows(const PairConstants& c, const int* cell, float x, float y, float z,
                          RowList& out) {
    if (c.reach != 2 || c.periodic_x || c.periodic_y) return false;
    out.shifted = false;
    const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512 r2 = _mm512_set1_ps(c.radius * c.radius * 1.0001f), zero = _mm512_setzero_ps();
    const __m512 big = _mm512_set1_ps(3.0e38f), nbig = _mm512_set1_ps(-3.0e38f);
    const __m512 inv_cell_x = _mm512_set1_ps(1.f / c.cell_x),
                 last_x = _mm512_set1_ps(static_cast<float>(c.nx - 1));
    const __m512 margin = _mm512_set1_ps(1e-4f * c.cell_x);
    const __m512 vx = _mm512_set1_ps(x), vy = _mm512_set1_ps(y), vz = _mm512_set1_ps(z);
    // Distance from v to cell index ci (int lanes) of an axis with n cells of size s.
    auto slab = [&](__m512i ci, int n, float s, __m512 v) {
      const __m512 lo0 = _mm512_mul_ps(_mm512_cvtepi32_ps(ci), _mm512_set1_ps(s));
      const __m512 hi0 = _mm512_add_ps(lo0, _mm512_set1_ps(s));
      const __m512 lo =
          _mm512_mask_blend_ps(_mm512_cmple_epi32_mask(ci, _mm512_setzero_si512()), lo0, nbig);
      const __m512 hi =
          _mm512_mask_blend_ps(_mm512_cmpge_epi32_mask(ci, _mm512_set1_epi32(n - 1)), hi0, big);
      return _mm512_max_ps(_mm512_max_ps(_mm512_sub_ps(lo, v), _mm512_sub_ps(v, hi)), zero);
    };
    int n = 0;
    for (int half = 0; half < 2; ++half) {
      const __m512i l = _mm512_add_epi32(lane, _mm512_set1_epi32(16 * half));  // row number 0..24
      const __mmask16 in_list = _mm512_cmplt_epi32_mask(l, _mm512_set1_epi32(25));
      // l = 5 (dz + 2) + (dy + 2), via l * 13 >> 6 == l / 5 for l < 32.
      const __m512i dz5 = _mm512_srli_epi32(_mm512_mullo_epi32(l, _mm512_set1_epi32(13)), 6);
      const __m512i dy5 = _mm512_sub_epi32(l, _mm512_mullo_epi32(dz5, _mm512_set1_epi32(5)));
      const __m512i zc = _mm512_add_epi32(dz5, _mm512_set1_epi32(cell[2] - 2));
      const __m512i yc = _mm512_add_epi32(dy5, _mm512_set1_epi32(cell[1] - 2));
      __mmask16 keep = in_list & _mm512_cmpge_epi32_mask(zc, _mm512_setzero_si512()) &
                       _mm512_cmplt_epi32_mask(zc, _mm512_set1_epi32(c.nz)) &
                       _mm512_cmpge_epi32_mask(yc, _mm512_setzero_si512()) &
                       _mm512_cmplt_epi32_mask(yc, _mm512_set1_epi32(c.ny));
      const __m512 dzd = slab(zc, c.nz, c.cell_z, vz), dyd = slab(yc, c.ny, c.cell_y, vy);
      const __m512 d2 = _mm512_fmadd_ps(dzd, dzd, _mm512_mul_ps(dyd, dyd));
      keep &= _mm512_cmp_ps_mask(d2, r2, _CMP_LT_OQ);
      const __m512 ext =
          _mm512_add_ps(_mm512_sqrt_ps(_mm512_max_ps(_mm512_sub_ps(r2, d2), zero)), margin);
      auto cell_of = [&](__m512 v) {
        return _mm512_cvttps_epi32(
            _mm512_min_ps(_mm512_max_ps(_mm512_mul_ps(v, inv_cell_x), zero), last_x));
      };
      __m512i x0 = cell_of(_mm512_sub_ps(vx, ext)), x1 = cell_of(_mm512_add_ps(vx, ext));
      x0 = _mm512_max_epi32(x0, _mm512_set1_epi32(cell[0] - 2));
      x1 = _mm512_min_epi32(x1, _mm512_set1_epi32(cell[0] + 2));
      keep &= _mm512_cmple_epi32_mask(x0, x1);
      const __m512i row =
          _mm512_mullo_epi32(_mm512_set1_epi32(c.nx),
                             _mm512_add_epi32(yc, _mm512_mullo_epi32(zc, _mm512_set1_epi32(c.ny))));
      _mm512_storeu_si512(out.c0 + n, _mm512_maskz_compress_epi32(keep, _mm512_add_epi32(row, x0)));
      _mm512_storeu_si512(
          out.c1 + n, _mm512_maskz_compress_epi32(
                          keep, _mm512_add_epi32(row, _mm512_add_epi32(x1, _mm512_set1_epi32(1)))));
      n += __builtin_popcount(keep);
    }
    out.n = n;
    return true;
  }
  /// Indices j in [b, e), j != self, with |p - x_j|^2 < r2max, appended to out (which has room
  /// for 16 more than the hits); returns how many.
  static int scan(const float* x, const float* y, const float* z, std::uint32_t b, std::uint32_t e,
                  float px, float py, float pz, float r2max, std::uint32_t self,
                  std::uint32_t* out) {
    const __m512 vpx = _mm512_set1_ps(px), vpy = _mm512_set1_ps(py), vpz = _mm512_set1_ps(pz);
    const __m512 vr2 = _mm512_set1_ps(r2max);
    const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512i vself = _mm512_set1_epi32(static_cast<int>(self));
    int n = 0;
    for (std::uint32_t j = b; j < e; j += 16) {
      const M valid = tail(static_cast<int>(e - j));
      const __m512 rx = _mm512_sub_ps(vpx, _mm512_maskz_loadu_ps(valid, x + j));
      const __m512 ry = _mm512_sub_ps(vpy, _mm512_maskz_loadu_ps(valid, y + j));
      const __m512 rz = _mm512_sub_ps(vpz, _mm512_maskz_loadu_ps(valid, z + j));
      const __m512 r2 = _mm512_fmadd_ps(rx, rx, _mm512_fmadd_ps(ry, ry, _mm512_mul_ps(rz, rz)));
      const __m512i jv = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(j)), iota);
      M hit = _mm512_mask_cmp_ps_mask(valid, r2, vr2, _CMP_LT_OQ);
      hit = _mm512_mask_cmpneq_epi32_mask(hit, jv, vself);
      _mm512_storeu_si512(out + n, _mm512_maskz_compress_epi32(hit, jv));
      n += __builtin_popcount(hit);
    }
    return n;
  }
};

void pair_loop_avx512(const PairLoopArgs& a) {
  run_pair_loop<LaneAvx512>(a);
}

void adami_pass_avx512(const AdamiArgs& a) {
  run_adami_pass<LaneAvx512>(a);
}

void density_gradient_avx512(const DensityGradientArgs& a) {
  density_gradient_impl<LaneAvx512>(a);
}

}  // namespace

bool avx512_intrinsics_kernels(FloatKernels* out) {
  __builtin_cpu_init();
  if (!(__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl")))
    return false;
  *out = FloatKernels{"single-avx512-intrinsics", pair_loop_avx512, adami_pass_avx512,
                      density_gradient_avx512};
  return true;
}

}  // namespace shelter

#else

namespace shelter {
// Built without AVX-512 support in the compiler (or not on x86-64): no such build.
bool avx512_intrinsics_kernels(FloatKernels*) {
  return false;
}
}  // namespace shelter

#endif
