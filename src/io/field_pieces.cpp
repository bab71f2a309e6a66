#include "io/field_pieces.hpp"

#include <fmt/format.h>

#include <cstring>
#include <set>

#include "core/error.hpp"
#include "fem/fe_output.hpp"

namespace bastion {

template <int D>
void particle_frame(const SphSystem<D>& sph, size_t begin, size_t end, const std::vector<Vec<D>>& x0_by_id,
                    std::vector<std::array<double, 3>>& pts, std::vector<vtk::DataArray>& arrays) {
  const auto& p = sph.p;
  const size_t n = end - begin;
  pts.assign(n, {0.0, 0.0, 0.0});
  std::vector<double> vel(3 * n, 0.0), disp(3 * n, 0.0), stress(6 * n), rho(n), pr(n), ie(n), h(n), c(n), mass(n);
  std::vector<int32_t> mat(n), body(n), id(n);
  std::vector<uint8_t> status(n);
  for (size_t j = 0; j < n; ++j) {
    const size_t i = begin + j;
    for (int k = 0; k < D; ++k) {
      pts[j][k] = p.x[i][k];
      vel[3 * j + k] = p.v[i][k];
      if (p.id[i] < x0_by_id.size()) disp[3 * j + k] = p.x[i][k] - x0_by_id[p.id[i]][k];
    }
    mass[j] = p.m[i];
    for (int k = 0; k < 6; ++k) stress[6 * j + k] = p.pt.s[i][k] - (k < 3 ? p.pt.p[i] : 0.0);
    rho[j] = p.pt.rho[i]; pr[j] = p.pt.p[i]; ie[j] = p.pt.e[i]; h[j] = p.h[i]; c[j] = p.pt.c[i];
    mat[j] = p.material[i]; body[j] = p.body[i]; id[j] = static_cast<int32_t>(p.id[i]);
    status[j] = p.pt.status[i];
  }
  arrays = {{"velocity", 3, vel}, {"density", 1, rho}, {"pressure", 1, pr}, {"internal_energy", 1, ie},
            {"smoothing_length", 1, h}, {"sound_speed", 1, c}, {"stress", 6, stress}, {"material_id", 1, mat},
            {"body_id", 1, body}, {"particle_id", 1, id}, {"status", 1, status},
            {"mass", 1, mass}, {"displacement", 3, disp}};
  std::set<std::string> fields;
  for (const auto& m : sph.materials())
    for (const auto& f : m->state_fields()) fields.insert(f);
  for (const auto& f : fields) {
    const auto* arr = p.pt.scalar_field(f);
    if (!arr) continue;
    arrays.push_back({f, 1, std::vector<double>(arr->begin() + begin, arr->begin() + end)});
  }
}

template <int D>
FieldPieces<D>::FieldPieces(std::string dir, const Model<D>& model, const Comm& comm,
                            const std::vector<Vec<D>>* x0_by_id)
    : dir_(std::move(dir)), model_(model), comm_(comm) {
  std::vector<uint8_t> bytes;
  if (comm.rank() == 0 && x0_by_id) {
    bytes.resize(x0_by_id->size() * sizeof(Vec<D>));
    if (!bytes.empty()) std::memcpy(bytes.data(), x0_by_id->data(), bytes.size());
  }
  comm.broadcast(bytes, 0);
  x0_by_id_.resize(bytes.size() / sizeof(Vec<D>));
  if (!bytes.empty()) std::memcpy(x0_by_id_.data(), bytes.data(), bytes.size());
}

template <int D>
std::array<std::string, 2> FieldPieces<D>::write(int frame) {
  std::vector<uint8_t> number(sizeof frame);
  std::memcpy(number.data(), &frame, sizeof frame);
  comm_.broadcast(number, 0);  // rank 0's frame count (the output folder's counters are its)
  std::memcpy(&frame, number.data(), sizeof frame);
  const int R = comm_.size(), me = comm_.rank();
  auto piece = [&](const char* stem, int r, const char* ext) { return fmt::format("{}_{:04d}_r{}.{}", stem, frame, r, ext); };
  std::vector<vtk::DataArray> fe_points, fe_cells, particle_arrays;
  std::string failed;  // this rank's OutputError, if any
  int err = 0;
  try {
    if constexpr (D >= 2) {
      if (model_.fe) std::tie(fe_points, fe_cells) = write_fe_vtu(dir_ + "/" + piece("fe", me, "vtu"), *model_.fe, true);
    }
    if (const auto* sph = model_.sim->sph.get()) {
      std::vector<std::array<double, 3>> pts;
      particle_frame(*sph, sph->own_begin(), sph->own_end(), x0_by_id_, pts, particle_arrays);
      vtk::write_vtp(dir_ + "/" + piece("particles", me, "vtp"), pts, particle_arrays);
    }
  } catch (const OutputError& e) {
    failed = e.what();
    err = e.error_number();
  }
  // Every piece is written before an index names it; a failed one stops every rank alike.
  const auto all = comm_.allgather(std::vector<uint8_t>(failed.begin(), failed.end()));
  for (int r = 0; r < R; ++r)
    if (!all[r].empty())
      throw OutputError(NumericalError::Verbatim{}, fmt::format("rank {}: {}", r, std::string(all[r].begin(), all[r].end())),
                        r == me ? err : 0);
  std::array<std::string, 2> index;
  if (model_.fe) index[0] = fmt::format("fe_{:04d}.pvtu", frame);
  if (model_.sim->sph) index[1] = fmt::format("particles_{:04d}.pvtp", frame);
  if (me != 0) return index;
  auto names = [&](const char* stem, const char* ext) {
    std::vector<std::string> v;
    for (int r = 0; r < R; ++r) v.push_back(piece(stem, r, ext));
    return v;
  };
  if (!index[0].empty()) vtk::write_parallel_index(dir_ + "/" + index[0], true, fe_points, fe_cells, names("fe", "vtu"));
  if (!index[1].empty()) vtk::write_parallel_index(dir_ + "/" + index[1], false, particle_arrays, {}, names("particles", "vtp"));
  return index;
}

#define BASTION_FIELD_PIECES(D)                                                                                        \
  template void particle_frame<D>(const SphSystem<D>&, size_t, size_t, const std::vector<Vec<D>>&,                   \
                                  std::vector<std::array<double, 3>>&, std::vector<vtk::DataArray>&);                \
  template class FieldPieces<D>;
BASTION_FIELD_PIECES(1)
BASTION_FIELD_PIECES(2)
BASTION_FIELD_PIECES(3)
#undef BASTION_FIELD_PIECES

}  // namespace bastion
