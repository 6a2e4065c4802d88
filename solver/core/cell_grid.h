#pragma once
/// Uniform cell grid of cell size >= 2h for neighbour search; particles are sorted by cell
/// (counting sort) so that neighbours lie close in memory.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/candidate_scan.h"

namespace shelter {

/// Geometry of the grid: origin, cell size per axis, cell counts and periodic axes.
struct GridGeometry {
  Eigen::Vector3d origin{0, 0, 0};                    ///< lower corner
  Eigen::Vector3d cell{1, 1, 1};                      ///< cell size per axis (>= search radius)
  std::array<int, 3> n{1, 1, 1};                      ///< cells per axis
  std::array<bool, 3> periodic{false, false, false};  ///< wrapped axes
  Eigen::Vector3d period{0, 0, 0};                    ///< domain length along periodic axes
  int reach = 1;  ///< cells searched each side (cell >= radius / reach)

  /// Builds a grid covering [lo, hi] with cells of at least radius / reach, so that a search
  /// visits (2 reach + 1)^3 cells; periodic axes span exactly [lo, hi) and need at least
  /// 2 reach + 1 cells.
  static GridGeometry covering(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double radius,
                               std::array<bool, 3> periodic, int reach = 1);
  /// Cell coordinate along `axis` of coordinate x (clamped into the grid, wrapped if periodic).
  int coord(double x, int axis) const;
  /// Linear cell index, x fastest.
  int index(int cx, int cy, int cz) const { return cx + n[0] * (cy + n[1] * cz); }
  /// Linear cell index of a point.
  int cell_of(const Eigen::Vector3d& p) const {
    return index(coord(p.x(), 0), coord(p.y(), 1), coord(p.z(), 2));
  }
  /// Number of cells.
  int cells() const { return n[0] * n[1] * n[2]; }
};

/// Particles of one kind binned in a GridGeometry: cell start offsets into the sorted order.
class CellGrid {
 public:
  /// Bins `pos` (which must already be sorted by cell, see sort_order) into cells.
  void bin_sorted(const GridGeometry& g, const std::vector<Eigen::Vector3d>& pos);
  /// Stable counting-sort permutation: order[k] = old index of the k-th particle by cell.
  static void sort_order(const GridGeometry& g, const std::vector<Eigen::Vector3d>& pos,
                         std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& cell_of,
                         std::vector<std::uint32_t>& counts);
  /// First particle of cell c (cell c holds [start(c), start(c + 1))).
  std::uint32_t start(int c) const { return start_[c]; }
  /// The cell start table (cells + 1 entries; null before the first bin).
  const std::uint32_t* start_data() const { return start_.empty() ? nullptr : start_.data(); }
  /// Geometry this grid was binned with.
  const GridGeometry& geometry() const { return geom_; }

  /// Calls f(j, r_ij, r2) for every particle j of this grid within `radius` of point p
  /// (r_ij = p - x_j, with the periodic image taken into account). Order is fixed.
  template <class F>
  void for_each_near(const Eigen::Vector3d& p, double radius,
                     const std::vector<Eigen::Vector3d>& pos, F&& f) const;

  /// The same search as for_each_near, the hits handed over a block at a time: g(idx, r2, count)
  /// with each hit's index (64-bit) and r^2, in for_each_near's order. Only on a grid with no
  /// periodic axis and a reach of at most 2 (returns false and calls nothing on others).
  template <class G>
  bool for_each_near_block(const Eigen::Vector3d& p, double radius,
                           const std::vector<Eigen::Vector3d>& pos, G&& g) const;

  /// The same visit restricted to the particles j >= first, on a grid without periodic axes:
  /// the cells whose particles all come before `first` are not scanned.
  template <class F>
  void for_each_near_from(const Eigen::Vector3d& p, double radius,
                          const std::vector<Eigen::Vector3d>& pos, std::uint32_t first,
                          F&& f) const;

 private:
  GridGeometry geom_;
  std::vector<std::uint32_t> start_;
};

/// rx^2 + ry^2 + rz^2 formed the same way wherever it is inlined. Left to itself the compiler
/// may fuse either product into the sum, and chooses by the code around it; spelled out as fused
/// multiply-adds (on CPUs that have them) the bits cannot depend on the call site, so a pass that
/// forms r^2 again from r_ij (PairList::for_each) reads what the search found.
inline double squared_distance(double rx, double ry, double rz) {
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
  return std::fma(rz, rz, std::fma(ry, ry, rx * rx));
#else
  return rx * rx + ry * ry + rz * rz;  // no fused multiply-add to choose
#endif
}

/// Scans candidates [b, e) against point (px, py, pz) a vector at a time (scan_candidates),
/// then calls f on the hits in increasing index, with r_ij and the r^2 the test formed.
template <class F>
inline void scan_range(std::uint32_t b, std::uint32_t e, double px, double py, double pz,
                       double r2max, const std::vector<Eigen::Vector3d>& pos, F& f) {
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "positions packed as x, y, z");
  constexpr std::uint32_t kChunk = 128;
  std::uint64_t idx[kChunk + kScanSlack];
  double r2s[kChunk + kScanSlack];
  const double* xyz = pos.data()->data();
  for (std::uint32_t c = b; c < e; c += kChunk) {
    const std::uint32_t end = c + kChunk < e ? c + kChunk : e;
    const std::uint32_t hits =
        scan_candidates(xyz, pos.size(), c, end, px, py, pz, r2max, idx, r2s);
    for (std::uint32_t k = 0; k < hits; ++k) {
      const auto j = static_cast<std::uint32_t>(idx[k]);
      f(j, Eigen::Vector3d(px - pos[j].x(), py - pos[j].y(), pz - pos[j].z()), r2s[k]);
    }
  }
}

template <class G>
bool CellGrid::for_each_near_block(const Eigen::Vector3d& p, double radius,
                                   const std::vector<Eigen::Vector3d>& pos, G&& g) const {
  const GridGeometry& geo = geom_;
  const int k = geo.reach;
  if (geo.periodic[0] || geo.periodic[1] || k > 2) return false;
  if (start_.empty()) return true;
  const double r2max = radius * radius;
  const int cx = geo.coord(p.x(), 0), cy = geo.coord(p.y(), 1), cz = geo.coord(p.z(), 2);
  // Every row of cells of the box in one scan (one call per point, not per row), z then y
  // as for_each_near visits them.
  constexpr int kRows = 25;
  constexpr std::uint32_t kCandidates = 1024;
  std::uint32_t b[kRows], e[kRows], candidates = 0;
  int rows = 0;
  const int x0 = cx - k > 0 ? cx - k : 0, x1 = cx + k < geo.n[0] ? cx + k : geo.n[0] - 1;
  for (int z = cz - k > 0 ? cz - k : 0; z <= cz + k && z < geo.n[2]; ++z)
    for (int y = cy - k > 0 ? cy - k : 0; y <= cy + k && y < geo.n[1]; ++y) {
      b[rows] = start_[geo.index(x0, y, z)];
      e[rows] = start_[geo.index(x1, y, z) + 1];
      candidates += e[rows] - b[rows];
      ++rows;
    }
  std::uint64_t idx[kCandidates + kScanSlack];
  double r2s[kCandidates + kScanSlack];
  const double* xyz = pos.data()->data();
  if (candidates <= kCandidates) {
    g(static_cast<const std::uint64_t*>(idx), static_cast<const double*>(r2s),
      scan_candidate_runs(xyz, pos.size(), b, e, rows, p.x(), p.y(), p.z(), r2max, idx, r2s));
    return true;
  }
  for (int r = 0; r < rows; ++r)  // a crowded box: its rows a buffer at a time
    for (std::uint32_t c = b[r]; c < e[r]; c += kCandidates) {
      const std::uint32_t end = e[r] - c > kCandidates ? c + kCandidates : e[r];
      g(static_cast<const std::uint64_t*>(idx), static_cast<const double*>(r2s),
        scan_candidates(xyz, pos.size(), c, end, p.x(), p.y(), p.z(), r2max, idx, r2s));
    }
  return true;
}

template <class F>
void CellGrid::for_each_near(const Eigen::Vector3d& p, double radius,
                             const std::vector<Eigen::Vector3d>& pos, F&& f) const {
  const bool blocks = for_each_near_block(
      p, radius, pos, [&](const std::uint64_t* idx, const double* r2s, std::uint32_t hits) {
        for (std::uint32_t h = 0; h < hits; ++h) {
          const auto j = static_cast<std::uint32_t>(idx[h]);
          f(j, Eigen::Vector3d(p.x() - pos[j].x(), p.y() - pos[j].y(), p.z() - pos[j].z()), r2s[h]);
        }
      });
  if (blocks) return;
  const GridGeometry& g = geom_;
  if (start_.empty()) return;
  const double r2max = radius * radius;
  const int cx = g.coord(p.x(), 0), cy = g.coord(p.y(), 1), cz = g.coord(p.z(), 2);
  const int k = g.reach;
  for (int dz = -k; dz <= k; ++dz) {
    int z = cz + dz;
    if (z < 0 || z >= g.n[2]) continue;  // z is never periodic
    for (int dy = -k; dy <= k; ++dy) {
      int y = cy + dy;
      double shift_y = 0;
      if (y < 0 || y >= g.n[1]) {
        if (!g.periodic[1]) continue;
        shift_y = y < 0 ? -g.period.y() : g.period.y();
        y = y < 0 ? y + g.n[1] : y - g.n[1];
      }
      if (!g.periodic[0]) {
        const int x0 = cx - k > 0 ? cx - k : 0;
        const int x1 = cx + k < g.n[0] ? cx + k : g.n[0] - 1;
        scan_range(start_[g.index(x0, y, z)], start_[g.index(x1, y, z) + 1], p.x(), p.y() - shift_y,
                   p.z(), r2max, pos, f);
      } else {
        for (int dx = -k; dx <= k; ++dx) {
          int x = cx + dx;
          double shift_x = 0;
          if (x < 0) {
            x += g.n[0];
            shift_x = -g.period.x();
          } else if (x >= g.n[0]) {
            x -= g.n[0];
            shift_x = g.period.x();
          }
          const int c = g.index(x, y, z);
          scan_range(start_[c], start_[c + 1], p.x() - shift_x, p.y() - shift_y, p.z(), r2max, pos,
                     f);
        }
      }
    }
  }
}

template <class F>
void CellGrid::for_each_near_from(const Eigen::Vector3d& p, double radius,
                                  const std::vector<Eigen::Vector3d>& pos, std::uint32_t first,
                                  F&& f) const {
  const GridGeometry& g = geom_;
  if (start_.empty()) return;
  const double r2max = radius * radius;
  const int cx = g.coord(p.x(), 0), cy = g.coord(p.y(), 1), cz = g.coord(p.z(), 2);
  const int k = g.reach;
  const int x0 = cx - k > 0 ? cx - k : 0;
  const int x1 = cx + k < g.n[0] ? cx + k : g.n[0] - 1;
  for (int z = cz - k > 0 ? cz - k : 0; z <= cz + k && z < g.n[2]; ++z)
    for (int y = cy - k > 0 ? cy - k : 0; y <= cy + k && y < g.n[1]; ++y) {
      const std::uint32_t e = start_[g.index(x1, y, z) + 1];
      if (e <= first) continue;
      const std::uint32_t b = start_[g.index(x0, y, z)];
      scan_range(b > first ? b : first, e, p.x(), p.y(), p.z(), r2max, pos, f);
    }
}

}  // namespace shelter
