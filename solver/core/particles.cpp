#include "core/particles.h"

#include <sstream>
#include <type_traits>

namespace shelter {

namespace {

/// Zero of a field's element type (Eigen's default constructor leaves a vector uninitialised).
template <class T>
T zero_of() {
  if constexpr (std::is_arithmetic_v<T>)
    return T(0);
  else
    return T::Zero();
}

template <class V>
using element_t = typename std::decay_t<V>::value_type;

}  // namespace

void FluidParticles::resize(std::size_t n) {
  for_each_field([n](auto& v) { v.resize(n, zero_of<element_t<decltype(v)>>()); });
}

void FluidParticles::permute(const std::vector<std::uint32_t>& order, std::size_t keep,
                             int threads) {
  const long n = static_cast<long>(keep);
  for_each_field([&](auto& v) {
    std::decay_t<decltype(v)> out(keep);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long k = 0; k < n; ++k) out[k] = v[order[k]];
    v.swap(out);
  });
}

std::size_t FluidParticles::bytes_per_particle() {
  std::size_t bytes = 0;
  FluidParticles none;
  none.for_each_field([&](auto& v) { bytes += sizeof(element_t<decltype(v)>); });
  return bytes;
}

std::size_t WallParticles::bytes() const {
  return pos.capacity() * sizeof(Eigen::Vector3d) +
         (p.capacity() + rho.capacity()) * sizeof(double) +
         (vel.capacity() + motion.capacity() + accel.capacity() + ghost.capacity()) *
             sizeof(Eigen::Vector3d);
}

std::string describe_fluid_particle(const FluidParticles& f, std::size_t i) {
  std::ostringstream m;
  m << "fluid particle " << i << " of " << f.size() << " at (" << f.pos[i].x() << ", "
    << f.pos[i].y() << ", " << f.pos[i].z() << ") m";
  return m.str();
}

}  // namespace shelter
