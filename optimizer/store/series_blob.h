#pragma once
/// Series rows as a compact blob: little-endian float64, row-major (rows x columns).
#include <string>
#include <vector>

namespace shelter {

/// Packs rows of `columns` doubles each; throws std::invalid_argument on a ragged row.
std::vector<unsigned char> encode_series(const std::vector<std::vector<double>>& rows,
                                         std::size_t columns);

/// Unpacks a blob made by encode_series; throws std::invalid_argument when the size is wrong.
std::vector<std::vector<double>> decode_series(const std::vector<unsigned char>& blob,
                                               std::size_t columns);

}  // namespace shelter
