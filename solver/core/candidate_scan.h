#pragma once
/// The inner loop of every cell-grid search: which candidates of a run of particles lie within
/// the search radius of a point, a SIMD vector of candidates at a time (Google Highway, the
/// build's own instruction set), with r^2 formed exactly as squared_distance forms it, so that
/// the hits and their r^2 are bit for bit those of the scalar test.
#include <cstddef>
#include <cstdint>

namespace shelter {

/// Extra entries a scan may write past its hits (a vector's width, at most 8 doubles).
constexpr std::uint32_t kScanSlack = 8;

/// Tests the particles j in [b, e) of `xyz` (x, y, z of `count` particles, interleaved) against
/// the point (px, py, pz): writes each j with r^2 < r2max, in increasing j, into idx and its r^2
/// into r2, and returns how many. idx and r2 need room for e - b + kScanSlack entries.
std::uint32_t scan_candidates(const double* xyz, std::size_t count, std::uint32_t b,
                              std::uint32_t e, double px, double py, double pz, double r2max,
                              std::uint64_t* idx, double* r2);

/// The same test over the runs [b[k], e[k]) of candidates, k < runs, one after the other (the
/// rows of cells of one search): idx and r2 need room for every candidate + kScanSlack.
std::uint32_t scan_candidate_runs(const double* xyz, std::size_t count, const std::uint32_t* b,
                                  const std::uint32_t* e, int runs, double px, double py, double pz,
                                  double r2max, std::uint64_t* idx, double* r2);

/// The scalar test scan_candidates replaces (the same hits and r^2), kept for the ratio in
/// bench_pair_list and for the tests that compare the two.
std::uint32_t scan_candidates_scalar(const double* xyz, std::uint32_t b, std::uint32_t e, double px,
                                     double py, double pz, double r2max, std::uint64_t* idx,
                                     double* r2);

}  // namespace shelter
