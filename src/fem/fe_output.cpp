#include "fem/fe_output.hpp"

#include <set>

#include "io/vtk_writer.hpp"

namespace bastion {

template <int D>
std::pair<std::vector<vtk::DataArray>, std::vector<vtk::DataArray>> write_fe_vtu(const std::string& path,
                                                                               const FeBody<D>& body, bool own_only) {
  const auto& nd = body.nodes;
  // The nodes written: all, or those of this rank's elements, in node order.
  std::vector<int32_t> local(nd.size(), own_only ? -1 : 0);
  if (own_only) {
    for (size_t bi = 0; bi < body.blocks.size(); ++bi) {
      const FeBlock& b = body.blocks[bi];
      for (size_t e = body.own_begin(bi); e < body.own_end(bi); ++e)
        for (int c = 0; c < b.nodes_per(); ++c) local[b.conn[e * b.nodes_per() + c]] = 0;
    }
  }
  std::vector<size_t> kept;
  for (size_t i = 0; i < nd.size(); ++i)
    if (local[i] == 0) {
      local[i] = static_cast<int32_t>(kept.size());
      kept.push_back(i);
    }
  const size_t nn = kept.size();
  std::vector<std::array<double, 3>> pts(nn, {0.0, 0.0, 0.0});
  std::vector<double> vel(3 * nn, 0.0), disp(3 * nn, 0.0);
  for (size_t j = 0; j < nn; ++j)
    for (int k = 0; k < D; ++k) {
      const size_t i = kept[j];
      pts[j][k] = nd.x[i][k];
      vel[3 * j + k] = nd.v[i][k];
      disp[3 * j + k] = nd.x[i][k] - nd.x0[i][k];
    }
  const size_t ne = body.element_count();
  std::vector<int32_t> conn, offsets, part_id;
  std::vector<uint8_t> types, status;
  std::vector<double> stress, pressure, rho, ie, eps_p, damage, axial;
  conn.reserve(ne * (D == 3 ? 8 : 4));
  offsets.reserve(ne);
  std::set<std::string> fields;
  for (const auto& p : body.parts)
    for (const auto& f : p.material->state_fields()) fields.insert(f);
  fields.erase("plastic_strain");
  fields.erase("damage");
  std::vector<std::pair<std::string, std::vector<double>>> extra;
  for (const auto& f : fields) extra.emplace_back(f, std::vector<double>{});
  for (size_t bi = 0; bi < body.blocks.size(); ++bi) {
    const FeBlock& b = body.blocks[bi];
    const int npe = b.nodes_per();
    const uint8_t vt = b.type == ElementType::Truss2 ? vtk::VTK_LINE
                       : b.type == ElementType::Quad4 ? vtk::VTK_QUAD
                                                      : vtk::VTK_HEXAHEDRON;
    const size_t e0 = own_only ? body.own_begin(bi) : 0, e1 = own_only ? body.own_end(bi) : b.size();
    for (size_t e = e0; e < e1; ++e) {
      for (int c = 0; c < npe; ++c) conn.push_back(local[b.conn[e * npe + c]]);
      offsets.push_back(static_cast<int32_t>(conn.size()));
      types.push_back(vt);
      const Sym3 sg = body.element_stress(bi, e);
      for (int k = 0; k < 6; ++k) stress.push_back(sg[k]);
      pressure.push_back(b.pt.p[e]);
      rho.push_back(b.pt.rho[e]);
      ie.push_back(b.pt.e[e]);
      eps_p.push_back(b.pt.eps_p[e]);
      damage.push_back(b.pt.damage[e]);
      axial.push_back(b.type == ElementType::Truss2 ? b.axial[e] : 0.0);
      status.push_back(b.pt.status[e]);
      part_id.push_back(b.part);
      for (auto& [name, vals] : extra) {
        const auto* arr = b.pt.scalar_field(name);
        vals.push_back(arr ? (*arr)[e] : 0.0);
      }
    }
  }
  std::vector<vtk::DataArray> point_data{{"velocity", 3, vel}, {"displacement", 3, disp}};
  std::vector<vtk::DataArray> cell_data{{"stress", 6, stress},       {"pressure", 1, pressure},
                                        {"density", 1, rho},         {"internal_energy", 1, ie},
                                        {"plastic_strain", 1, eps_p}, {"damage", 1, damage},
                                        {"axial_force", 1, axial},   {"status", 1, status},
                                        {"part_id", 1, part_id}};
  for (auto& [name, vals] : extra) cell_data.push_back({name, 1, std::move(vals)});
  vtk::write_vtu(path, pts, conn, offsets, types, point_data, cell_data);
  return {std::move(point_data), std::move(cell_data)};
}

template <int D>
std::vector<std::string> matsum_columns(const FeBody<D>& body) {
  std::vector<std::string> c{"time"};
  static const char* axes[3] = {"x", "y", "z"};
  for (const auto& p : body.parts) {
    for (const char* q : {"kinetic", "internal", "hourglass", "eroded"}) c.push_back(p.name + "_" + q);
    for (int k = 0; k < D; ++k) c.push_back(p.name + "_momentum_" + axes[k]);
    c.push_back(p.name + "_eroded_elements");
  }
  return c;
}

template <int D>
std::vector<double> matsum_row(const FeBody<D>& body, double time) {
  std::vector<double> r{time};
  for (const auto& s : body.part_summary()) {
    r.push_back(s.energy.kinetic);
    r.push_back(s.energy.internal);
    r.push_back(s.energy.hourglass);
    r.push_back(s.energy.eroded);
    for (int k = 0; k < D; ++k) r.push_back(s.momentum[k]);
    r.push_back(static_cast<double>(s.eroded));
  }
  return r;
}

template std::pair<std::vector<vtk::DataArray>, std::vector<vtk::DataArray>> write_fe_vtu<1>(const std::string&, const FeBody<1>&, bool);
template std::vector<std::string> matsum_columns<1>(const FeBody<1>&);
template std::vector<double> matsum_row<1>(const FeBody<1>&, double);
template std::pair<std::vector<vtk::DataArray>, std::vector<vtk::DataArray>> write_fe_vtu<2>(const std::string&, const FeBody<2>&, bool);
template std::pair<std::vector<vtk::DataArray>, std::vector<vtk::DataArray>> write_fe_vtu<3>(const std::string&, const FeBody<3>&, bool);
template std::vector<std::string> matsum_columns<2>(const FeBody<2>&);
template std::vector<std::string> matsum_columns<3>(const FeBody<3>&);
template std::vector<double> matsum_row<2>(const FeBody<2>&, double);
template std::vector<double> matsum_row<3>(const FeBody<3>&, double);

}  // namespace bastion
