#pragma once
// Output of an FeBody: one VTK UnstructuredGrid (.vtu) per output time, and the per-part rows of
// matsum.csv. io/run_output.cpp calls these; they only read the body.
//
// .vtu fields (2D meshes lie in z = 0; axisymmetric: x = r, y = z):
//   point data  velocity (3, m/s), displacement (3, m)
//   cell data   stress (6: xx yy zz xy yz zx, Pa; sigma = s - p I; trusses: sigma_axial n n),
//               pressure (Pa), density (kg/m3), internal_energy (J/kg), plastic_strain (-),
//               damage (-), axial_force (N, trusses; N/m planar 2D), status (PointStatus bits:
//               4 = eroded; eroded cells are kept), part_id (index in [[parts]] order), and
//               the state fields the parts' materials declare (distension, temperature...)
// matsum.csv: time, then per part <part>_kinetic, _internal, _hourglass, _eroded (J; J/m
// planar 2D; whole ring axisymmetric), _momentum_x/_y(/_z) (kg m/s), _eroded_elements.
#include <string>
#include <vector>

#include "fem/fe_body.hpp"
#include "io/vtk_writer.hpp"

namespace bastion {

/// The body as a .vtu; `own_only`: this rank's elements only (a distributed run's piece) with
/// the nodes they use. Returns the point and cell arrays written (a piece index lists them).
template <int D>
std::pair<std::vector<vtk::DataArray>, std::vector<vtk::DataArray>> write_fe_vtu(const std::string& path,
                                                                               const FeBody<D>& body,
                                                                               bool own_only = false);

template <int D>
std::vector<std::string> matsum_columns(const FeBody<D>& body);

template <int D>
std::vector<double> matsum_row(const FeBody<D>& body, double time);

}  // namespace bastion
