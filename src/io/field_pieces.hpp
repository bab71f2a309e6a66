#pragma once
// Field frames of a distributed run written a piece per rank ([run] output_pieces = "per_rank",
// for models too large for rank 0 to gather): every rank writes its own particles
// (particles_NNNN_rR.vtp) and its own FE elements with the nodes they use (fe_NNNN_rR.vtu);
// rank 0 writes the indexes particles_NNNN.pvtp and fe_NNNN.pvtu, which result.pvd lists, so
// ParaView opens each frame as one dataset. The default ("one") gathers every frame on rank 0
// and writes one file, the same bytes as a one-rank run's (io/run_output.hpp).
#include <array>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "io/vtk_writer.hpp"
#include "model/build.hpp"
#include "parallel/comm.hpp"

namespace bastion {

/// The particle arrays of a frame for the store's particles [begin, end): points, and the
/// point data (velocity, density, ..., displacement from `x0_by_id`, the materials' state fields).
template <int D>
void particle_frame(const SphSystem<D>& sph, size_t begin, size_t end, const std::vector<Vec<D>>& x0_by_id,
                    std::vector<std::array<double, 3>>& points, std::vector<vtk::DataArray>& arrays);

template <int D>
class FieldPieces {
 public:
  /// Collective. `x0_by_id`: rank 0's start positions of the particles (others: null), sent to
  /// every rank for the displacement.
  FieldPieces(std::string dir, const Model<D>& model, const Comm& comm, const std::vector<Vec<D>>* x0_by_id);
  /// Every rank writes its pieces of frame `frame` (rank 0's number counts), then rank 0 the
  /// indexes. Returns the indexes' names for result.pvd: {FE index or "", particle index or ""}.
  /// A piece that cannot be written throws OutputError on every rank (before any index).
  std::array<std::string, 2> write(int frame);

 private:
  std::string dir_;
  const Model<D>& model_;
  const Comm& comm_;
  std::vector<Vec<D>> x0_by_id_;
};

}  // namespace bastion
