#pragma once
/// The particles of one set that lie within the kernel support of each point of another,
/// found once by a CellGrid search and then read by every pass that sums over them at the
/// same positions (a Verlet list without a skin, Allen & Tildesley, Computer Simulation of
/// Liquids, 2nd ed. 2017, §5.3). A grid search tests every candidate of (2 reach + 1)^3 cells,
/// about six for each neighbour at h = 1.3 dp; a pass over the list visits the neighbours only.
///
/// A pass sees the neighbours in the grid's order with the same r_ab = x_a - x_b (the periodic
/// image included), r^2 and F(r) = W'(r) / r as CellGrid::for_each_near and the kernel give,
/// so its sums are bit for bit those of a pass over the grid.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/cell_grid.h"
#include "core/kernel_wendland.h"

namespace shelter {

/// Neighbours within the kernel support, per point, in compressed rows.
class PairList {
 public:
  /// Finds, for each of `points`, the particles of `grid` (positions `pos`) within the
  /// kernel's support, on `threads` threads.
  void build(const std::vector<Eigen::Vector3d>& points, const CellGrid& grid,
             const std::vector<Eigen::Vector3d>& pos, const KernelWendland& kernel, int threads);

  /// Finds the neighbours of each particle of `grid` (positions `pos`, sorted by cell) among
  /// the same particles: the list build(pos, grid, pos, ...) gives, bit for bit, with each pair
  /// searched once (from its lower index; the other side by turning the pair round, as
  /// build_transposed does), on `threads` threads. Returns false (and builds nothing) on a grid
  /// with a periodic axis.
  bool build_own(const CellGrid& grid, const std::vector<Eigen::Vector3d>& pos,
                 const KernelWendland& kernel, int threads);

  /// Makes this the list of the other side of `list`'s pairs: for each of `points` particles j
  /// of the set `list` searched, the points i whose neighbour j is, in increasing i. When
  /// `list` was built from a grid without periodic axes over points sorted by cell, that is
  /// exactly the list a search of the points' grid would give: a grid search visits cells,
  /// and so particles sorted by cell, in increasing order, and r^2 does not depend on the
  /// side. Returns false (and builds nothing) for a periodic list.
  bool build_transposed(const PairList& list, std::size_t points);

  /// Calls f(j, r_ij, r2, F(r)) for every neighbour j of point i (at position p, the point
  /// the list was built with), in the order the grid gave them.
  template <class F>
  void for_each(std::size_t i, const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& pos,
                F&& f) const;

  /// Number of neighbours of point i.
  std::size_t count(std::size_t i) const {
    const Block& B = block_of(i);
    return B.start[i - B.first + 1] - B.start[i - B.first];
  }
  /// Number of points the list was built for.
  std::size_t points() const { return points_; }
  /// Number of (point, neighbour) pairs.
  std::size_t pairs() const;
  /// Bytes held by the list.
  std::size_t bytes() const;

 private:
  // One thread's points and their neighbours: the points [first, first + count.size()), the
  // neighbours of point first + k at [start[k], start[k + 1]) of its arrays.
  struct Block {
    std::size_t first = 0;
    std::vector<std::size_t> start;
    std::vector<std::uint32_t> index;  // neighbour
    std::vector<double> fr;            // F(r); r^2 is formed again from r_ij as the search did
    // Periodic grids only: the image of each pair, (sx + 1) + 3 (sy + 1) for shifts sx, sy
    // in {-1, 0, 1} periods (z is never periodic); empty otherwise.
    std::vector<std::uint8_t> image;
    // build_own only: each point's neighbours j >= i (rows at half_start), and the count of its
    // neighbours j < i.
    std::vector<std::size_t> half_start;
    std::vector<std::uint32_t> half_index;
    std::vector<double> half_fr;  // r^2 as searched, then F(r) in place
    std::vector<std::size_t> lower;
  };
  /// Sets the point count and one block per thread (kept from earlier builds); returns the
  /// thread count.
  int use_blocks(std::size_t points, int threads);
  /// The block that holds point i.
  const Block& block_of(std::size_t i) const {
    std::size_t t = 0;
    while (t + 1 < blocks_used_ && blocks_[t + 1].first <= i) ++t;
    return blocks_[t];
  }
  std::vector<Block> blocks_;  // kept from one build to the next, so a step allocates nothing
  std::size_t blocks_used_ = 0, points_ = 0;
  bool periodic_ = false;
  Eigen::Vector3d period_{0, 0, 0};
  std::vector<std::size_t> fill_;  // next free slot of each row while transposing
};

template <class F>
void PairList::for_each(std::size_t i, const Eigen::Vector3d& p,
                        const std::vector<Eigen::Vector3d>& pos, F&& f) const {
  const Block& B = block_of(i);
  const std::size_t b = B.start[i - B.first], e = B.start[i - B.first + 1];
  // r^2 formed again as the search formed it (squared_distance), so the bits the grid gave.
  auto visit = [&](std::uint32_t j, double rx, double ry, double rz, double fr) {
    f(j, Eigen::Vector3d(rx, ry, rz), squared_distance(rx, ry, rz), fr);
  };
  if (!periodic_) {
    for (std::size_t k = b; k < e; ++k) {
      const std::uint32_t j = B.index[k];
      visit(j, p.x() - pos[j].x(), p.y() - pos[j].y(), p.z() - pos[j].z(), B.fr[k]);
    }
    return;
  }
  for (std::size_t k = b; k < e; ++k) {
    const std::uint32_t j = B.index[k];
    const int sx = B.image[k] % 3 - 1, sy = B.image[k] / 3 - 1;
    // The shifted point as CellGrid::for_each_near forms it: p - shift, then minus x_j.
    const double px = sx == 0 ? p.x() : p.x() - sx * period_.x();
    const double py = sy == 0 ? p.y() : p.y() - sy * period_.y();
    visit(j, px - pos[j].x(), py - pos[j].y(), p.z() - pos[j].z(), B.fr[k]);
  }
}

/// The lists a pass over the fluid reads for each set of neighbours; a null list means that the
/// pass searches that set's grid.
struct FluidPairLists {
  const PairList* fluid = nullptr;  ///< fluid neighbours of each fluid particle
  const PairList* wall = nullptr;   ///< wall particles near each fluid particle
  const PairList* body = nullptr;   ///< hull particles near each fluid particle
};

/// Calls f(j, r_ij, r2, F(r)) for the neighbours of point i at p: from `list` when there is
/// one, else by searching `grid` (the same neighbours, order and values either way).
template <class F>
void for_each_neighbour(const PairList* list, const CellGrid& grid, const KernelWendland& kernel,
                        std::size_t i, const Eigen::Vector3d& p,
                        const std::vector<Eigen::Vector3d>& pos, F&& f) {
  if (list) return list->for_each(i, p, pos, f);
  grid.for_each_near(p, kernel.support(), pos,
                     [&](std::uint32_t j, const Eigen::Vector3d& r, double r2) {
                       f(j, r, r2, kernel.gradient_over_r(std::sqrt(r2)));
                     });
}

}  // namespace shelter
