#pragma once
// A test system for the sparse solvers: nonsymmetric, diagonally dominant, with a known answer.
#include <cmath>
#include <tuple>

#include "core/sparse_rows.h"

namespace shelter {

/// The 7-point Laplacian with an upwinded convection and a small reaction term on an m^3 grid.
struct TestSystem {
  SparseRowMatrix A;
  Eigen::VectorXd b, exact;
  explicit TestSystem(int m) {
    const int n = m * m * m;
    exact.resize(n);
    for (int k = 0; k < n; ++k) exact[k] = std::sin(0.37 * k) + 2.0;
    auto id = [m](int x, int y, int z) { return x + m * (y + m * z); };
    Eigen::VectorXd unused;
    assemble_rows(
        n, 2,
        [&](int k, RowEntries& e, double& rhs) {
          const int x = k % m, y = (k / m) % m, z = k / (m * m);
          e.add(k, 6.3);
          const int nb[6][3] = {{x - 1, y, z}, {x + 1, y, z}, {x, y - 1, z},
                                {x, y + 1, z}, {x, y, z - 1}, {x, y, z + 1}};
          for (int q = 0; q < 6; ++q) {
            const auto [a, c, d] = std::tuple(nb[q][0], nb[q][1], nb[q][2]);
            if (a < 0 || c < 0 || d < 0 || a >= m || c >= m || d >= m) continue;
            e.add(id(a, c, d), q == 0 ? -1.25 : q == 1 ? -0.75 : -1.0);
          }
          rhs = 0;
        },
        A, unused);
    b = A * exact;
  }
};

}  // namespace shelter
