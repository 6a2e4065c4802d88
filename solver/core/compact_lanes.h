#pragma once
/// The permutations that compact the selected lanes of a vector of up to 8 lanes to its front:
/// for each 8-bit mask, the lanes it selects in order, one per 4-bit field. Highway 1.0.3 keeps
/// its own such tables as local constexpr arrays, which GCC 12 copies (1-2 KiB) onto the stack at
/// every call, and AVX-512's compress straight to memory is microcoded on AMD's cores; this table
/// is static, for the SIMD loops that compact hits (core/pair_loop_simd.cpp,
/// core/candidate_scan.cpp).
#include <cstdint>

namespace shelter {

/// The packed lane order of each of the 256 masks of 8 lanes.
struct CompactLanes {
  std::uint32_t lanes[256];  ///< lane k of the result comes from field k (bits 4k..4k+3)
};

/// Builds the table at compile time.
constexpr CompactLanes compact_lanes() {
  CompactLanes t{};
  for (int m = 0; m < 256; ++m) {
    std::uint32_t packed = 0;
    int k = 0;
    for (int i = 0; i < 8; ++i)
      if (m >> i & 1) packed |= static_cast<std::uint32_t>(i) << (4 * k++);
    t.lanes[m] = packed;
  }
  return t;
}

/// The table, one copy for the program.
inline constexpr CompactLanes kCompactLanes = compact_lanes();

}  // namespace shelter
