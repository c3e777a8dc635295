#include "vtu.hpp"

#include "atomic_file.hpp"

namespace spheronizer {

dem::Status write_vtu(const std::string& path, const dem::ParticleView& p) {
  dem_tools::AtomicFile f(path);
  f.stream().precision(9);
  const std::size_t n = p.size();
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << " <UnstructuredGrid>\n  <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n";
  f << "   <Points>\n    <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) f << p.pos_x[i] << " " << p.pos_y[i] << " " << p.pos_z[i] << "\n";
  f << "    </DataArray>\n   </Points>\n   <Cells>\n    <DataArray type=\"Int64\" Name=\"connectivity\" "
       "format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) f << i << "\n";
  f << "    </DataArray>\n    <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) f << i + 1 << "\n";
  f << "    </DataArray>\n    <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) f << "1\n";  // VTK_VERTEX
  f << "    </DataArray>\n   </Cells>\n   <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  f << "    <DataArray type=\"UInt32\" Name=\"id\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) f << p.id[i] << "\n";
  f << "    </DataArray>\n    <DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) f << p.radius[i] << "\n";
  f << "    </DataArray>\n    <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) f << p.vel_x[i] << " " << p.vel_y[i] << " " << p.vel_z[i] << "\n";
  f << "    </DataArray>\n    <DataArray type=\"Float64\" Name=\"angular_velocity\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) f << p.omega_x[i] << " " << p.omega_y[i] << " " << p.omega_z[i] << "\n";
  f << "    </DataArray>\n   </PointData>\n  </Piece>\n </UnstructuredGrid>\n</VTKFile>\n";
  return f.commit();
}

dem::Status PvdSeries::add(double time, const std::string& file) {
  entries_.emplace_back(time, file);
  dem_tools::AtomicFile f(path_);
  f.stream().precision(9);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n <Collection>\n";
  for (const auto& [t, name] : entries_)
    f << "  <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << name << "\"/>\n";
  f << " </Collection>\n</VTKFile>\n";
  return f.commit();
}

}  // namespace spheronizer
