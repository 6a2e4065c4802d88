#include "core/float_mirror.h"

namespace shelter {

namespace {

template <class... V>
std::size_t bytes_of(const V&... v) {
  return ((v.capacity() * sizeof(typename V::value_type)) + ...);
}

}  // namespace

std::size_t FloatFluid::bytes() const {
  return bytes_of(x, y, z, packed, cell, near, grad_x, grad_y, grad_z);
}

std::size_t FloatBoundary::bytes() const {
  return bytes_of(x, y, z, cell, p, rel, inv_rho, vx, vy, vz, mx, my, mz);
}

}  // namespace shelter
