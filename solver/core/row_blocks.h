#pragma once
/// The vectors of a Krylov solve cut into fixed blocks of rows, whose partial sums are added in
/// block order, and shared among threads as contiguous runs of blocks holding about the same
/// number of coefficients: a dot product is then the same on any thread count.
#include <algorithm>
#include <vector>

namespace shelter {

/// Rows per block of a vector operation.
constexpr long kRowBlock = 2048;

/// Number of blocks of n rows.
inline long row_blocks(long n) {
  return (n + kRowBlock - 1) / kRowBlock;
}

/// Fills first_block (threads + 1 entries) with each thread's first block, so that each runs
/// over about the same number of coefficients (row_start: the n + 1 starts of the rows), and
/// returns the number of threads used (at most one per block).
inline int split_row_blocks(const int* row_start, long n, int threads,
                            std::vector<long>& first_block) {
  const long blocks = row_blocks(n);
  const int T = static_cast<int>(std::max(1L, std::min<long>(threads > 0 ? threads : 1, blocks)));
  first_block.assign(static_cast<std::size_t>(T) + 1, blocks);
  first_block[0] = 0;
  const double per_thread = static_cast<double>(row_start[n] - row_start[0]) / T;
  int t = 1;
  for (long blk = 0; blk < blocks && t < T; ++blk)
    if (row_start[std::min(n, (blk + 1) * kRowBlock)] - row_start[0] >= per_thread * t)
      first_block[static_cast<std::size_t>(t++)] = blk + 1;
  return T;
}

/// The sum of the blocks' partial sums `which` (0 or 1, two per block), in block order.
inline double sum_block_parts(const std::vector<double>& part, int which) {
  double total = 0;
  for (std::size_t k = static_cast<std::size_t>(which); k < part.size(); k += 2) total += part[k];
  return total;
}

}  // namespace shelter
