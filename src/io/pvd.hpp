#pragma once
// ParaView collection file (.pvd): the list of output files and their times, so ParaView
// opens a whole run as one time series (File > Open result.pvd).
//
//   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="1e-05" group="" part="0" file="particles_000001.vtp"/>
//       <DataSet timestep="1e-05" group="" part="1" file="plate_000001.vtu"/>
//     </Collection>
//   </VTKFile>
//
// Several files (parts) can share one time: by convention particles are part 0 and FE bodies
// parts 1..n. The whole file is rewritten atomically (tmp + fsync + rename) on construction
// and after every add(), so the .pvd on disk is valid after every output even if the run
// dies later.
#include <string>
#include <vector>

namespace bastion::vtk {

class PvdCollection {
 public:
  struct Entry {
    double time;
    std::string file;  ///< relative to the directory of the .pvd
    int part;
  };

  /// Starts an empty collection and writes it (a valid .pvd listing no files).
  explicit PvdCollection(std::string pvd_path);
  /// A collection that continues a run (restart): nothing is written until restore() or add().
  PvdCollection(std::string pvd_path, bool write_now);
  /// Replace the entries (those of a checkpoint) and rewrite the .pvd.
  void restore(std::vector<Entry> entries);

  /// Appends one file at `time` (seconds) and rewrites the .pvd. `relative_file` is relative
  /// to the .pvd's directory. Throws std::invalid_argument for a non-finite time, an empty
  /// file name or a negative part, std::runtime_error if the file cannot be written.
  void add(double time, const std::string& relative_file, int part = 0);

  const std::string& path() const { return path_; }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void write() const;

  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace bastion::vtk
