#include "effects/output/vtk_writer.h"

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace shelter {

namespace {

void put_block(std::ofstream& out, const void* data, std::uint64_t bytes) {
  out.write(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

}  // namespace

void write_vtp(const std::string& file, const std::vector<Eigen::Vector3d>& points,
               const std::vector<VtkScalars>& scalars, const std::vector<VtkVectors>& vectors) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + file);
  const std::uint64_t n = points.size();
  std::uint64_t offset = 0;
  auto next = [&](std::uint64_t bytes) {
    const std::uint64_t at = offset;
    offset += sizeof(std::uint64_t) + bytes;
    return at;
  };
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\""
      << "LittleEndian\" header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"" << n
      << "\" NumberOfVerts=\"" << n << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out << "<PointData>\n";
  for (const auto& s : scalars)
    out << "<DataArray type=\"Float64\" Name=\"" << s.name << "\" format=\"appended\" offset=\""
        << next(8 * n) << "\"/>\n";
  for (const auto& v : vectors)
    out << "<DataArray type=\"Float64\" Name=\"" << v.name
        << "\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" << next(24 * n) << "\"/>\n";
  out << "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
      << "format=\"appended\" offset=\"" << next(24 * n) << "\"/>\n</Points>\n<Verts>\n"
      << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\""
      << next(8 * n) << "\"/>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\""
      << next(8 * n) << "\"/>\n</Verts>\n</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  for (const auto& s : scalars) put_block(out, s.data->data(), 8 * n);
  std::vector<double> flat(3 * n);
  auto put_vectors = [&](const std::vector<Eigen::Vector3d>& v) {
    for (std::uint64_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) flat[3 * i + a] = v[i][a];
    put_block(out, flat.data(), 24 * n);
  };
  for (const auto& v : vectors) put_vectors(*v.data);
  put_vectors(points);
  std::vector<std::int64_t> ids(n);
  for (std::uint64_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i);
  put_block(out, ids.data(), 8 * n);
  for (std::uint64_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i + 1);
  put_block(out, ids.data(), 8 * n);
  out << "\n</AppendedData>\n</VTKFile>\n";
  if (!out) throw std::runtime_error("error while writing " + file);
}

void write_pvd(const std::string& file, const std::vector<std::pair<double, std::string>>& steps) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, name] : steps)
    out << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << name << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
}

}  // namespace shelter
