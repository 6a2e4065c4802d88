#include "core/candidate_scan.h"

// Only the instruction set the build targets (-march), whose fused multiply-adds
// squared_distance uses too: no copies for other CPUs, no dispatch.
#ifndef HWY_COMPILE_ONLY_STATIC
#define HWY_COMPILE_ONLY_STATIC 1
#endif
#include <hwy/highway.h>

#include "core/cell_grid.h"
#include "core/compact_lanes.h"

namespace shelter {

namespace hn = hwy::HWY_NAMESPACE;

std::uint32_t scan_candidates_scalar(const double* xyz, std::uint32_t b, std::uint32_t e, double px,
                                     double py, double pz, double r2max, std::uint64_t* idx,
                                     double* r2) {
  std::uint32_t hits = 0;
  for (std::uint32_t j = b; j < e; ++j) {
    const double* x = xyz + 3 * static_cast<std::size_t>(j);
    const double d2 = squared_distance(px - x[0], py - x[1], pz - x[2]);
    // Written always, kept when a hit: no branch on the unpredictable test.
    idx[hits] = j;
    r2[hits] = d2;
    hits += d2 < r2max ? 1u : 0u;
  }
  return hits;
}

namespace {

/// One point's test, its constants built once for all the runs of candidates it scans.
class PointScan {
 public:
  PointScan(const double* xyz, std::size_t count, double px, double py, double pz, double r2max)
      : xyz_(xyz),
        count_(count),
        px_(px),
        py_(py),
        pz_(pz),
        r2max_(r2max),
        vx_(hn::Set(d_, px)),
        vy_(hn::Set(d_, py)),
        vz_(hn::Set(d_, pz)),
        vmax_(hn::Set(d_, r2max)),
        first_lanes_(hn::Iota(du_, 0)),
        field_shift_(hn::ShiftLeft<2>(first_lanes_)),
        low3_(hn::Set(du_, 7)) {}

  /// The hits of [b, e) written from idx, r2 on (a whole vector may be written past them).
  HWY_INLINE std::uint32_t run(std::uint32_t b, std::uint32_t e, std::uint64_t* idx,
                               double* r2) const {
    const std::size_t lanes = hn::Lanes(d_);
    std::uint32_t hits = 0, j = b;
    // Whole vectors wherever one can be loaded inside the array; the last, partial one masked.
    for (; j < e && j + lanes <= count_; j += static_cast<std::uint32_t>(lanes)) {
      Vd x, y, z;
      hn::LoadInterleaved3(d_, xyz_ + 3 * static_cast<std::size_t>(j), x, y, z);
      const Vd rx = hn::Sub(vx_, x), ry = hn::Sub(vy_, y), rz = hn::Sub(vz_, z);
      // squared_distance's order: rx^2, then ry^2 fused in, then rz^2 (fused where the CPU
      // has fused multiply-adds, as there; Highway's MulAdd is a multiply and an add where it
      // has not).
      const Vd d2 = hn::MulAdd(rz, rz, hn::MulAdd(ry, ry, hn::Mul(rx, rx)));
      auto near = hn::Lt(d2, vmax_);
      if (e - j < lanes) near = hn::And(near, hn::FirstN(d_, e - j));
      // The selected lanes moved to the front by one permutation of each vector, stored whole.
      std::uint8_t bits[8] = {};
      hn::StoreMaskBits(d_, near, bits);
      const Vu fields = hn::Set(du_, kCompactLanes.lanes[bits[0]]);
      const Vu lane = hn::And(hn::Shr(fields, field_shift_), low3_);
      const Vu at = hn::Add(first_lanes_, hn::Set(du_, j));
      hn::StoreU(hn::TableLookupLanes(at, hn::IndicesFromVec(du_, lane)), du_, idx + hits);
      hn::StoreU(hn::TableLookupLanes(d2, hn::IndicesFromVec(d_, hn::BitCast(di_, lane))), d_,
                 r2 + hits);
      hits += static_cast<std::uint32_t>(hn::CountTrue(d_, near));
    }
    if (j < e)
      hits += scan_candidates_scalar(xyz_, j, e, px_, py_, pz_, r2max_, idx + hits, r2 + hits);
    return hits;
  }

 private:
  using D = hn::ScalableTag<double>;
  using Vd = hn::Vec<D>;
  using Vu = hn::Vec<hn::RebindToUnsigned<D>>;
  static_assert(hn::MaxLanes(D()) <= 8, "a mask of at most 8 lanes (kCompactLanes)");
  static_assert(kScanSlack >= 8, "room for a whole vector of doubles past the hits");
  D d_;
  hn::RebindToUnsigned<D> du_;
  hn::RebindToSigned<D> di_;
  const double* xyz_;
  std::size_t count_;
  double px_, py_, pz_, r2max_;
  // Built once: Highway builds Iota(du, j) lane by lane through the stack, and a vector load
  // of it waits for the stores.
  Vd vx_, vy_, vz_, vmax_;
  Vu first_lanes_, field_shift_, low3_;
};

}  // namespace

std::uint32_t scan_candidates(const double* xyz, std::size_t count, std::uint32_t b,
                              std::uint32_t e, double px, double py, double pz, double r2max,
                              std::uint64_t* idx, double* r2) {
  return PointScan(xyz, count, px, py, pz, r2max).run(b, e, idx, r2);
}

std::uint32_t scan_candidate_runs(const double* xyz, std::size_t count, const std::uint32_t* b,
                                  const std::uint32_t* e, int runs, double px, double py, double pz,
                                  double r2max, std::uint64_t* idx, double* r2) {
  const PointScan scan(xyz, count, px, py, pz, r2max);
  std::uint32_t hits = 0;
  for (int k = 0; k < runs; ++k) hits += scan.run(b[k], e[k], idx + hits, r2 + hits);
  return hits;
}

}  // namespace shelter
