#include "core/coarse_space.h"

#include <algorithm>
#include <cmath>

namespace shelter {

std::size_t CoarseSpace::bytes() const {
  auto held = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t threads = 0;
  for (const auto& v : thread_cols) threads += held(v);
  for (const auto& v : thread_values) threads += held(v);
  return held(aggregate) + held(member_start) + held(members) + held(ap_start) + held(ap_col) +
         held(ap_value) + held(scratch) + held(first_step) + held(smoothed_residual) + threads +
         static_cast<std::size_t>(coarse.nonZeros()) * (sizeof(double) + sizeof(int)) +
         static_cast<std::size_t>(restricted.size() + correction.size()) * sizeof(double);
}

void build_aggregates(const CoarseRows& A, CoarseSpace& c) {
  const long n = A.n;
  const long joined_from = n - A.separate;  // rows from here on stand alone
  std::vector<int>& agg = c.aggregate;
  agg.assign(static_cast<std::size_t>(n), -1);
  // 1 where a row was placed by the first step (a root or its neighbour).
  std::vector<unsigned char>& first = c.first_step;
  first.assign(static_cast<std::size_t>(n), 0);
  int count = 0;
  auto neighbour = [&](long i, int k) {
    const int j = A.inner[k];
    return j != i && j < joined_from && A.values[k] != 0.0f;
  };
  // Step 1: a row whose neighbours are all free takes them.
  for (long i = 0; i < joined_from; ++i) {
    if (agg[i] >= 0) continue;
    bool free = true;
    for (int k = A.outer[i]; k < A.outer[i + 1] && free; ++k)
      if (neighbour(i, k) && agg[A.inner[k]] >= 0) free = false;
    if (!free) continue;
    agg[i] = count;
    first[i] = 1;
    for (int k = A.outer[i]; k < A.outer[i + 1]; ++k)
      if (neighbour(i, k)) {
        agg[A.inner[k]] = count;
        first[A.inner[k]] = 1;
      }
    ++count;
  }
  // Step 2: a row left over joins the aggregate of its first neighbour (in its row's order) that
  // the first step placed; one with none (and the separate rows) stands alone. Choosing the most
  // strongly coupled of them instead took eight times as long and the same iterations.
  for (long i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    int to = -1;
    if (i < joined_from)
      for (int k = A.outer[i]; k < A.outer[i + 1] && to < 0; ++k) {
        const int j = A.inner[k];
        if (j != i && j < joined_from && first[j] != 0 && A.values[k] != 0.0f) to = agg[j];
      }
    agg[i] = to >= 0 ? to : count++;
  }
  c.count = count;
  // The members of each aggregate, in index order (a counting sort).
  c.member_start.assign(static_cast<std::size_t>(count) + 1, 0);
  for (long i = 0; i < n; ++i) ++c.member_start[static_cast<std::size_t>(agg[i]) + 1];
  for (int I = 0; I < count; ++I) c.member_start[I + 1] += c.member_start[I];
  c.members.resize(static_cast<std::size_t>(n));
  std::vector<int>& next = c.scratch;
  next.assign(c.member_start.begin(), c.member_start.end() - 1);
  for (long i = 0; i < n; ++i) c.members[next[agg[i]]++] = static_cast<int>(i);
  c.restricted.resize(count);
  c.correction.resize(count);
}

int append_coarse_row(const CoarseRows& A, const CoarseSpace& c, long i, CoarseRowMarks& m,
                      std::vector<int>& cols, std::vector<double>& values) {
  const std::size_t first = cols.size();
  for (int k = A.outer[i]; k < A.outer[i + 1]; ++k) {
    const int J = c.aggregate[A.inner[k]];
    const double v = static_cast<double>(A.values[k]);
    if (m.row[J] == i) {
      values[static_cast<std::size_t>(m.slot[J])] += v;
      continue;
    }
    m.row[J] = static_cast<int>(i);
    m.slot[J] = static_cast<int>(cols.size());
    cols.push_back(J);
    values.push_back(v);
  }
  return static_cast<int>(cols.size() - first);
}

void factorise_coarse(CoarseSpace& c, const double* inv_diag) {
  const int count = c.count;
  // Row I of A_c is the sum of the rows of D^-1 A P over I's members; its entries are merged by
  // a mark for each column, in the order they come (members, then A P's entries).
  std::vector<int>& mark = c.scratch;
  mark.assign(static_cast<std::size_t>(count), -1);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(count) * 8);
  std::vector<int> cols;
  std::vector<double> acc(static_cast<std::size_t>(count), 0.0);
  for (int I = 0; I < count; ++I) {
    cols.clear();
    for (int m = c.member_start[I]; m < c.member_start[I + 1]; ++m) {
      const int i = c.members[m];
      for (int k = c.ap_start[i]; k < c.ap_start[i + 1]; ++k) {
        const int J = c.ap_col[k];
        if (mark[J] != I) {
          mark[J] = I;
          acc[J] = 0;
          cols.push_back(J);
        }
        acc[J] += inv_diag[i] * static_cast<double>(c.ap_value[k]);
      }
    }
    for (int J : cols) entries.emplace_back(I, J, acc[J]);
  }
  c.coarse.resize(count, count);
  c.coarse.setFromTriplets(entries.begin(), entries.end());
  c.lu.analyzePattern(c.coarse);
  c.lu.factorize(c.coarse);
  c.factorised = c.lu.info() == Eigen::Success;
}

}  // namespace shelter
