#pragma once
/// \file
/// \brief The pipe as VTK XML polylines (.vtu, one line cell per element) with a .pvd time
/// collection: node positions, displacement, and per node the mean of the adjacent element ends'
/// axial force, bending moments, crown and invert strains.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "pipedem/beam/pipe_profile.hpp"
#include "pipedem/io/atomic_file.hpp"
#include "pipedem/io/pvd.hpp"

namespace pipedem::io {

class PipeVtkSeries : public PvdCollection {
 public:
  PipeVtkSeries(std::filesystem::path directory, std::string stem) : PvdCollection(std::move(directory), std::move(stem)) {}

  template <class P>
  void write(const P& pipe, double time_s) {
    const auto& m = pipe.model();
    const auto profile = beam::pipe_profile(pipe);
    const std::size_t n = m.nodes();
    enum { axial, my, mz, crown, invert, fields };
    std::vector<std::array<double, fields>> node(n, std::array<double, fields>{});
    std::vector<int> count(n, 0);
    for (const auto& pt : profile) {
      if (pt.s != 0.0 && pt.s != 1.0) continue;
      const auto k = m.elements[pt.element][pt.s == 0.0 ? 0 : 1];
      node[k][axial] += pt.axial_force_n;
      node[k][my] += pt.moment_y_nm;
      node[k][mz] += pt.moment_z_nm;
      node[k][crown] += pt.crown_strain;
      node[k][invert] += pt.invert_strain;
      ++count[k];
    }
    const std::string name = next_file();
    {
      AtomicFile f(directory() / name);
      auto& o = f.stream();
      o.precision(9);
      o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<UnstructuredGrid><Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << m.elements.size() << "\">\n<PointData>\n";
      const char* names[fields] = {"axial_force_n", "moment_y_nm", "moment_z_nm", "crown_strain", "invert_strain"};
      for (int q = 0; q < fields; ++q) {
        o << "<DataArray type=\"Float64\" Name=\"" << names[q] << "\" format=\"ascii\">\n";
        for (std::size_t k = 0; k < n; ++k) o << (count[k] ? node[k][q] / count[k] : 0.0) << ' ';
        o << "\n</DataArray>\n";
      }
      o << "<DataArray type=\"Float64\" Name=\"displacement_m\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < n; ++k) {
        const auto d = pipe.displacements().template segment<3>(static_cast<Eigen::Index>(6 * k));
        o << d.x() << ' ' << d.y() << ' ' << d.z() << ' ';
      }
      o << "\n</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3 x = pipe.node_position_m(static_cast<index_t>(k));
        o << x.x() << ' ' << x.y() << ' ' << x.z() << ' ';
      }
      o << "\n</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (const auto& e : m.elements) o << e[0] << ' ' << e[1] << ' ';
      o << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t e = 0; e < m.elements.size(); ++e) o << 2 * (e + 1) << ' ';
      o << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
      for (std::size_t e = 0; e < m.elements.size(); ++e) o << "3 ";  // VTK_LINE
      o << "\n</DataArray>\n</Cells>\n</Piece></UnstructuredGrid>\n</VTKFile>\n";
      f.commit();
    }
    add(time_s);
  }
};

}  // namespace pipedem::io
