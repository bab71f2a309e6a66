#pragma once
// ParaView output: VTK XML PolyData (.vtp, particles) and UnstructuredGrid (.vtu, FE meshes),
// written by hand (no libvtk). Independent of the solver's data structures: callers hand over
// plain arrays.
//
// Format (VTK XML file format, "VTK File Formats", Kitware, VTK 9 User's Guide ch. 19):
//   Binary (default): version="1.0", header_type="UInt64", native byte order (declared in
//     byte_order), every array in one <AppendedData encoding="raw"> block as
//     [UInt64 byte count][raw values]. Exact (values are the bytes in memory) and fast.
//   Ascii: every array inline as text, for debugging. Doubles are printed in the shortest form
//     that reads back to the same bits, so an ASCII file is exact too (NaN and Inf print as
//     "nan"/"inf", which VTK's ASCII parser may not accept: use Binary for such fields).
//
// Tensors. A 6-component Float64 array is a symmetric tensor in the order
//     xx yy zz xy yz zx
// ParaView takes a 6-component array as a symmetric tensor in the order XX YY ZZ XY YZ XZ;
// ours is the same, because the 6th component zx equals xz for a symmetric tensor.
// A 9-component array is a full tensor, row major: xx xy xz yx yy yz zx zy zz (VTK's order).
// Both are written with ComponentName attributes (XX, YY, ...) so ParaView labels them.
//
// Atomic files: each writer writes `path + ".tmp"`, flushes it to disk (fsync) and renames it
// onto `path`; a crash mid-write never leaves a half-written file under `path`, and files
// written before stay valid. Errors (bad sizes, bad cell types, I/O failures) throw
// std::invalid_argument or std::runtime_error naming the file and the array.
#include <array>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace bastion::vtk {

/// VTK cell type ids (vtkCellType.h) that Bastion writes.
inline constexpr uint8_t VTK_VERTEX = 1;
inline constexpr uint8_t VTK_LINE = 3;
inline constexpr uint8_t VTK_QUAD = 9;
inline constexpr uint8_t VTK_HEXAHEDRON = 12;

/// Number of nodes of a cell type, or -1 for a type this writer does not support.
int nodes_per_cell(uint8_t vtk_cell_type);

enum class Encoding {
  Binary,  ///< raw appended data, UInt64 headers (default)
  Ascii,   ///< inline text, for debugging
};

/// One named field on points or cells: tuples * components values, tuple-major
/// (x0 y0 z0 x1 y1 z1 ...). The value type picks the VTK type: double -> Float64,
/// int32_t -> Int32 (ids, part numbers), uint8_t -> UInt8 (status flags such as eroded).
struct DataArray {
  using Values = std::variant<std::vector<double>, std::vector<int32_t>, std::vector<uint8_t>>;
  std::string name;
  int components = 1;  ///< 1 scalar, 3 vector, 6 symmetric tensor (see above), 9 full tensor
  Values values;

  /// Number of values (all components), whatever the type.
  std::size_t size() const;
  /// VTK type name: "Float64", "Int32" or "UInt8".
  const char* vtk_type() const;
};

/// Particles as PolyData with one vertex cell (Verts) per point.
/// Each point_data array must hold points.size() tuples.
void write_vtp(const std::string& path, const std::vector<std::array<double, 3>>& points,
               const std::vector<DataArray>& point_data, Encoding encoding = Encoding::Binary);

/// An FE mesh as an UnstructuredGrid; cells may mix VTK_VERTEX, VTK_LINE, VTK_QUAD and
/// VTK_HEXAHEDRON (VTK node order). Cell i has the nodes connectivity[offsets[i-1] ..
/// offsets[i]) with offsets[-1] = 0, i.e. offsets holds the END of each cell (VTK's
/// convention): offsets.size() == cell_types.size() and offsets.back() == connectivity.size().
/// point_data arrays hold points.size() tuples, cell_data arrays cell_types.size() tuples.
void write_vtu(const std::string& path, const std::vector<std::array<double, 3>>& points,
               const std::vector<int32_t>& connectivity, const std::vector<int32_t>& offsets,
               const std::vector<uint8_t>& cell_types, const std::vector<DataArray>& point_data,
               const std::vector<DataArray>& cell_data, Encoding encoding = Encoding::Binary);

/// The index of a distributed run's frame (.pvtp for particles, .pvtu for FE meshes): the arrays
/// every piece holds (names, types and components of `point_data` and `cell_data`; their values
/// are not read) and the pieces' file names, relative to the index. ParaView opens it as one
/// dataset. `unstructured`: a PUnstructuredGrid of .vtu pieces, else a PPolyData of .vtp.
void write_parallel_index(const std::string& path, bool unstructured, const std::vector<DataArray>& point_data,
                          const std::vector<DataArray>& cell_data, const std::vector<std::string>& pieces);

/// Writes a file atomically: `write` fills `path + ".tmp"` (an open binary FILE*), which is
/// then flushed, fsync'ed, closed and renamed onto `path`. On any failure the .tmp file is
/// removed and OutputError (a std::runtime_error) names the path and the reason. Shared by the VTK, PVD and other writers.
void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& write);

/// Escapes & < > " ' for an XML attribute value.
std::string xml_escape(const std::string& text);

}  // namespace bastion::vtk
