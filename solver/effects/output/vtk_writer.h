#pragma once
/// VTK XML PolyData (.vtp, raw appended binary) and ParaView collections (.pvd), written by
/// hand so the solver needs no VTK library (VTK file formats, Kitware, "XML File Formats").
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace shelter {

/// A named per-point scalar array.
struct VtkScalars {
  std::string name;                 ///< array name in ParaView
  const std::vector<double>* data;  ///< one value per point
};

/// A named per-point vector array.
struct VtkVectors {
  std::string name;                          ///< array name in ParaView
  const std::vector<Eigen::Vector3d>* data;  ///< one vector per point
};

/// Writes points as vertices with the given arrays; throws std::runtime_error on I/O failure.
void write_vtp(const std::string& file, const std::vector<Eigen::Vector3d>& points,
               const std::vector<VtkScalars>& scalars, const std::vector<VtkVectors>& vectors);

/// Writes a .pvd collection of (time, file relative to the .pvd) entries.
void write_pvd(const std::string& file, const std::vector<std::pair<double, std::string>>& steps);

}  // namespace shelter
