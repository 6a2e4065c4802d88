#include "core/pair_list.h"

#include <algorithm>
#include <cmath>

#include "core/thread_share.h"

namespace shelter {

namespace {

/// F(r) of every pair of a block in one loop over the r^2 the search stored there, in place,
/// which vectorises (the square root and the kernel are a long chain when taken one hit at a
/// time inside the search).
void gradients_over_r(std::vector<double>& r2_then_fr, const KernelWendland& kernel) {
  const std::size_t m = r2_then_fr.size();
  double* v = r2_then_fr.data();
  for (std::size_t k = 0; k < m; ++k) v[k] = kernel.gradient_over_r(std::sqrt(v[k]));
}

/// The whole periods, -1, 0 or 1, by which the grid shifted a point along one axis.
int image_of(double unshifted, double shifted, double period) {
  if (period <= 0) return 0;
  return static_cast<int>(std::lround((unshifted - shifted) / period));
}

}  // namespace

void PairList::build(const std::vector<Eigen::Vector3d>& points, const CellGrid& grid,
                     const std::vector<Eigen::Vector3d>& pos, const KernelWendland& kernel,
                     int threads) {
  const GridGeometry& g = grid.geometry();
  periodic_ = g.periodic[0] || g.periodic[1];
  period_ =
      Eigen::Vector3d(g.periodic[0] ? g.period.x() : 0.0, g.periodic[1] ? g.period.y() : 0.0, 0.0);
  const long n = static_cast<long>(points.size());
  const double radius = kernel.support();
  // Each thread finds the neighbours of a contiguous run of points into its own block; which
  // block holds a point does not change what a pass over the list sees.
  const int T = use_blocks(points.size(), threads);
#pragma omp parallel num_threads(T)
  {
    const auto [t, lo, hi] = thread_share(n);
    Block& B = blocks_[static_cast<std::size_t>(t)];
    B.first = static_cast<std::size_t>(lo);
    B.start.assign(static_cast<std::size_t>(hi - lo) + 1, 0);
    B.image.clear();
    // The hits written into arrays kept at their largest size (filled up to `used`, cut to it
    // at the end), a search's block at a time where the grid hands them so: no push_back a hit.
    std::size_t used = 0;
    B.index.resize(B.index.capacity());
    B.fr.resize(B.index.size());
    auto make_room = [&](std::size_t hits) {
      if (used + hits <= B.index.size()) return;
      const std::size_t grown = std::max<std::size_t>(2 * B.index.size(), used + hits + 1024);
      B.index.resize(grown);
      B.fr.resize(grown);
    };
    auto append = [&](const std::uint64_t* idx, const double* r2, std::uint32_t hits) {
      make_room(hits);
      for (std::uint32_t h = 0; h < hits; ++h) {
        B.index[used + h] = static_cast<std::uint32_t>(idx[h]);
        B.fr[used + h] = r2[h];
      }
      used += hits;
    };
    for (long i = lo; i < hi; ++i) {
      const Eigen::Vector3d p = points[static_cast<std::size_t>(i)];
      if (periodic_ || !grid.for_each_near_block(p, radius, pos, append))
        grid.for_each_near(
            p, radius, pos, [&](std::uint32_t j, const Eigen::Vector3d& r, double d2) {
              make_room(1);
              B.index[used] = j;
              B.fr[used++] = d2;
              if (periodic_) {
                const int sx = image_of(p.x() - pos[j].x(), r.x(), period_.x());
                const int sy = image_of(p.y() - pos[j].y(), r.y(), period_.y());
                B.image.push_back(static_cast<std::uint8_t>((sx + 1) + 3 * (sy + 1)));
              }
            });
      B.start[static_cast<std::size_t>(i - lo) + 1] = used;
    }
    B.index.resize(used);
    B.fr.resize(used);
    gradients_over_r(B.fr, kernel);
  }
}

int PairList::use_blocks(std::size_t points, int threads) {
  points_ = points;
  const int T = threads > 0 ? threads : 1;
  if (blocks_.size() < static_cast<std::size_t>(T)) blocks_.resize(static_cast<std::size_t>(T));
  blocks_used_ = static_cast<std::size_t>(T);
  return T;
}

bool PairList::build_own(const CellGrid& grid, const std::vector<Eigen::Vector3d>& pos,
                         const KernelWendland& kernel, int threads) {
  const GridGeometry& g = grid.geometry();
  if (g.periodic[0] || g.periodic[1] || g.periodic[2]) return false;
  periodic_ = false;
  period_ = Eigen::Vector3d::Zero();
  const long n = static_cast<long>(pos.size());
  const double radius = kernel.support();
  const int T = use_blocks(pos.size(), threads);
#pragma omp parallel num_threads(T)
  {
    const auto [t, lo, hi] = thread_share(n);
    Block& B = blocks_[static_cast<std::size_t>(t)];
    B.first = static_cast<std::size_t>(lo);
    B.image.clear();
    // Each pair once, from its lower index (the point itself included, as a search finds it).
    B.half_start.assign(static_cast<std::size_t>(hi - lo) + 1, 0);
    B.half_index.clear();
    B.half_fr.clear();
    for (long i = lo; i < hi; ++i) {
      grid.for_each_near_from(pos[static_cast<std::size_t>(i)], radius, pos,
                              static_cast<std::uint32_t>(i),
                              [&](std::uint32_t j, const Eigen::Vector3d&, double d2) {
                                B.half_index.push_back(j);
                                B.half_fr.push_back(d2);
                              });
      B.half_start[static_cast<std::size_t>(i - lo) + 1] = B.half_index.size();
    }
    gradients_over_r(B.half_fr, kernel);
#pragma omp barrier
    // The other side: the pairs (j, i) with j < i whose i is this thread's, from this block and
    // the ones before it, in increasing j, so each row's lower part comes out sorted.
    auto each_lower = [&](auto&& visit) {
      for (int s = 0; s <= t; ++s) {
        const Block& S = blocks_[static_cast<std::size_t>(s)];
        const std::size_t rows = S.half_start.size() - 1;
        for (std::size_t r = 0; r < rows; ++r) {
          std::size_t a = S.half_start[r];
          const std::size_t e = S.half_start[r + 1];
          if (a == e || S.half_index[e - 1] < static_cast<std::uint32_t>(lo)) continue;
          const std::uint32_t j = static_cast<std::uint32_t>(S.first + r);
          while (a < e &&
                 (S.half_index[a] <= j || S.half_index[a] < static_cast<std::uint32_t>(lo)))
            ++a;
          for (; a < e && S.half_index[a] < static_cast<std::uint32_t>(hi); ++a) visit(S, a, j);
        }
      }
    };
    B.lower.assign(static_cast<std::size_t>(hi - lo), 0);
    each_lower([&](const Block& S, std::size_t a, std::uint32_t) {
      ++B.lower[S.half_index[a] - static_cast<std::size_t>(lo)];
    });
    B.start.assign(static_cast<std::size_t>(hi - lo) + 1, 0);
    for (long i = 0; i < hi - lo; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      B.start[k + 1] = B.start[k] + B.lower[k] + (B.half_start[k + 1] - B.half_start[k]);
    }
    const std::size_t total = B.start.back();
    B.index.resize(total);
    B.fr.resize(total);
    // lower[k] becomes the next free slot of row k's lower part.
    for (std::size_t k = 0; k < B.lower.size(); ++k) B.lower[k] = B.start[k];
    each_lower([&](const Block& S, std::size_t a, std::uint32_t j) {
      const std::size_t at = B.lower[S.half_index[a] - static_cast<std::size_t>(lo)]++;
      B.index[at] = j;
      B.fr[at] = S.half_fr[a];
    });
    for (std::size_t k = 0; k + 1 < B.start.size(); ++k) {
      const std::size_t from = B.half_start[k], count = B.half_start[k + 1] - from;
      std::copy_n(B.half_index.begin() + static_cast<long>(from), count,
                  B.index.begin() + static_cast<long>(B.lower[k]));
      std::copy_n(B.half_fr.begin() + static_cast<long>(from), count,
                  B.fr.begin() + static_cast<long>(B.lower[k]));
    }
  }
  return true;
}

bool PairList::build_transposed(const PairList& list, std::size_t points) {
  if (list.periodic_) return false;
  periodic_ = false;
  period_ = Eigen::Vector3d::Zero();
  points_ = points;
  if (blocks_.empty()) blocks_.resize(1);
  blocks_used_ = 1;
  Block& B = blocks_[0];
  B.first = 0;
  B.image.clear();
  B.start.assign(points + 1, 0);
  for (std::size_t t = 0; t < list.blocks_used_; ++t)
    for (std::uint32_t j : list.blocks_[t].index) ++B.start[j + 1];
  for (std::size_t j = 0; j < points; ++j) B.start[j + 1] += B.start[j];
  const std::size_t total = B.start[points];
  B.index.resize(total);
  B.fr.resize(total);
  // A counting sort by the neighbour, visiting the points in increasing order: each row comes
  // out sorted by point.
  fill_.assign(B.start.begin(), B.start.end() - 1);
  for (std::size_t t = 0; t < list.blocks_used_; ++t) {
    const Block& L = list.blocks_[t];
    for (std::size_t k = 0; k + 1 < L.start.size(); ++k)
      for (std::size_t m = L.start[k]; m < L.start[k + 1]; ++m) {
        const std::size_t at = fill_[L.index[m]]++;
        B.index[at] = static_cast<std::uint32_t>(L.first + k);
        B.fr[at] = L.fr[m];
      }
  }
  return true;
}

std::size_t PairList::pairs() const {
  std::size_t total = 0;
  for (std::size_t t = 0; t < blocks_used_; ++t) total += blocks_[t].index.size();
  return total;
}

std::size_t PairList::bytes() const {
  std::size_t total = fill_.capacity() * sizeof(std::size_t);
  for (const Block& b : blocks_)
    total +=
        (b.start.capacity() + b.half_start.capacity() + b.lower.capacity()) * sizeof(std::size_t) +
        (b.index.capacity() + b.half_index.capacity()) * sizeof(std::uint32_t) +
        (b.fr.capacity() + b.half_fr.capacity()) * sizeof(double) + b.image.capacity();
  return total;
}

}  // namespace shelter
