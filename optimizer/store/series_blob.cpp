#include "store/series_blob.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace shelter {

namespace {

void put(std::vector<unsigned char>& out, double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int b = 0; b < 8; ++b) out.push_back(static_cast<unsigned char>(bits >> (8 * b)));
}

double get(const unsigned char* p) {
  std::uint64_t bits = 0;
  for (int b = 0; b < 8; ++b) bits |= static_cast<std::uint64_t>(p[b]) << (8 * b);
  return std::bit_cast<double>(bits);
}

}  // namespace

std::vector<unsigned char> encode_series(const std::vector<std::vector<double>>& rows,
                                         std::size_t columns) {
  std::vector<unsigned char> out;
  out.reserve(rows.size() * columns * 8);
  for (const auto& row : rows) {
    if (row.size() != columns) throw std::invalid_argument("series row of the wrong width");
    for (double v : row) put(out, v);
  }
  return out;
}

std::vector<std::vector<double>> decode_series(const std::vector<unsigned char>& blob,
                                               std::size_t columns) {
  if (columns == 0 || blob.size() % (8 * columns) != 0)
    throw std::invalid_argument("series blob size does not match its column count");
  std::vector<std::vector<double>> rows(blob.size() / (8 * columns), std::vector<double>(columns));
  const unsigned char* p = blob.data();
  for (auto& row : rows)
    for (double& v : row) {
      v = get(p);
      p += 8;
    }
  return rows;
}

}  // namespace shelter
