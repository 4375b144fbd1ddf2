#include "sph/scene/particle_output.hpp"

#include <fmt/format.h>

namespace tsesim::sph {

namespace {
template <class Fn>
void data_array(std::string& out, const char* name, int components, std::size_t n, Fn&& value) {
  out += fmt::format("<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n", name,
                     components);
  for (std::size_t i = 0; i < n; ++i) out += value(i);
  out += "</DataArray>\n";
}
}  // namespace

std::string vtp_text(const Particles& p) {
  const std::size_t n = p.size();
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += fmt::format("<PolyData><Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n<Points>\n", n, n);
  data_array(out, "position", 3, n, [&](std::size_t i) { return fmt::format("{} {} {}\n", p.x[i], p.y[i], p.z[i]); });
  out += "</Points>\n<PointData Vectors=\"velocity\" Scalars=\"pressure\">\n";
  data_array(out, "velocity", 3, n, [&](std::size_t i) { return fmt::format("{} {} {}\n", p.vx[i], p.vy[i], p.vz[i]); });
  data_array(out, "pressure", 1, n, [&](std::size_t i) { return fmt::format("{}\n", p.p[i]); });
  data_array(out, "density", 1, n, [&](std::size_t i) { return fmt::format("{}\n", p.rho[i]); });
  out += "<DataArray type=\"Int32\" Name=\"label\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{}\n", p.label[i]);
  out += "</DataArray>\n</PointData>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{}\n", i);
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{}\n", i + 1);
  out += "</DataArray>\n</Verts>\n</Piece></PolyData>\n</VTKFile>\n";
  return out;
}

std::string pvd_text(const std::vector<std::string>& files, const std::vector<double>& times) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (std::size_t i = 0; i < files.size(); ++i)
    out += fmt::format("<DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n", times[i], files[i]);
  out += "</Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace tsesim::sph
