#include "io/vtk_writer.hpp"

#include <unistd.h>

#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdio_ext.h>
#include <limits>
#include <set>
#include <stdexcept>
#include <string_view>

#include "core/error.hpp"

namespace bastion::vtk {

static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double),
              "points are written straight from memory as 3 doubles each");
static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "mixed-endian hosts are not supported");

int nodes_per_cell(uint8_t vtk_cell_type) {
  switch (vtk_cell_type) {
    case VTK_VERTEX: return 1;
    case VTK_LINE: return 2;
    case VTK_QUAD: return 4;
    case VTK_HEXAHEDRON: return 8;
    default: return -1;
  }
}

std::size_t DataArray::size() const {
  return std::visit([](const auto& v) { return v.size(); }, values);
}

const char* DataArray::vtk_type() const {
  switch (values.index()) {
    case 0: return "Float64";
    case 1: return "Int32";
    default: return "UInt8";
  }
}

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

/// I/O failure inside a write callback; write_file_atomically adds the path.
[[noreturn]] void io_failure(const char* what) {
  throw std::runtime_error(std::string(what) + ": " + std::strerror(errno));
}

void put(std::FILE* f, const void* data, std::size_t bytes) {
  if (bytes != 0 && std::fwrite(data, 1, bytes, f) != bytes) io_failure("write failed");
}

void put(std::FILE* f, std::string_view s) { put(f, s.data(), s.size()); }

// ---- ASCII formatting (exact: shortest round-trip form for doubles) ----

void append_value(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
void append_value(std::string& out, int32_t v) { out += std::to_string(v); }
void append_value(std::string& out, uint8_t v) { out += std::to_string(unsigned(v)); }

template <class T>
void append_ascii(std::string& out, const T* values, std::size_t n, int per_line) {
  out += "\n          ";
  for (std::size_t i = 0; i < n; ++i) {
    append_value(out, values[i]);
    if (i + 1 < n) out += ((i + 1) % per_line == 0) ? "\n          " : " ";
  }
  out += "\n        ";
}

template <class T> const char* type_name();
template <> const char* type_name<double>() { return "Float64"; }
template <> const char* type_name<int32_t>() { return "Int32"; }
template <> const char* type_name<uint8_t>() { return "UInt8"; }

/// Builds one VTK XML file: the XML text and, for Binary, the appended blocks in order.
class VtkFileBuilder {
 public:
  explicit VtkFileBuilder(Encoding encoding) : encoding_(encoding) {}

  std::string xml;

  /// Adds a <DataArray> element with its values (inline for Ascii, appended for Binary).
  /// `values` must stay alive until write().
  template <class T>
  void data_array(const std::string& name, int components, const T* values, std::size_t n,
                  const char* indent = "        ") {
    xml += indent;
    xml += "<DataArray type=\"";
    xml += type_name<T>();
    xml += '"';
    if (!name.empty()) xml += " Name=\"" + xml_escape(name) + '"';
    xml += " NumberOfComponents=\"" + std::to_string(components) + '"';
    append_component_names(components);
    if (encoding_ == Encoding::Binary) {
      xml += " format=\"appended\" offset=\"" + std::to_string(appended_bytes_) + "\"/>\n";
      blocks_.push_back({values, n * sizeof(T)});
      appended_bytes_ += sizeof(uint64_t) + n * sizeof(T);
    } else {
      xml += " format=\"ascii\">";
      const int per_line = components >= 3 ? components : 10;
      if (n > 0) append_ascii(xml, values, n, per_line);
      xml += "</DataArray>\n";
    }
  }

  void data_array(const DataArray& a) {
    std::visit([&](const auto& v) { data_array(a.name, a.components, v.data(), v.size()); },
               a.values);
  }

  /// Writes the header, the XML so far, the appended data (if any) and the closing tags.
  void write(std::FILE* f) const {
    put(f, xml);
    if (encoding_ == Encoding::Binary) {
      put(f, "  <AppendedData encoding=\"raw\">\n    _");
      for (const auto& b : blocks_) {
        const uint64_t bytes = b.bytes;
        put(f, &bytes, sizeof bytes);
        put(f, b.data, b.bytes);
      }
      // The newline before </AppendedData> ends the data for readers that look for it (meshio).
      put(f, "\n  </AppendedData>\n");
    }
    put(f, "</VTKFile>\n");
  }

  static std::string file_header(const char* type) {
    std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"";
    s += type;
    s += "\" version=\"1.0\" byte_order=\"";
    s += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    s += "\" header_type=\"UInt64\">\n";
    return s;
  }

 private:
  void append_component_names(int components) {
    static const char* sym[6] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};
    static const char* full[9] = {"XX", "XY", "XZ", "YX", "YY", "YZ", "ZX", "ZY", "ZZ"};
    const char** names = components == 6 ? sym : components == 9 ? full : nullptr;
    if (!names) return;
    for (int c = 0; c < components; ++c)
      xml += " ComponentName" + std::to_string(c) + "=\"" + names[c] + '"';
  }

  struct Block {
    const void* data;
    std::size_t bytes;
  };
  Encoding encoding_;
  std::vector<Block> blocks_;
  uint64_t appended_bytes_ = 0;
};

void check_arrays(const std::string& path, const char* where, const std::vector<DataArray>& arrays,
                  std::size_t tuples) {
  std::set<std::string> names;
  for (const auto& a : arrays) {
    const std::string what = "vtk: " + path + ": " + where + " array '" + a.name + "'";
    if (a.name.empty())
      throw std::invalid_argument("vtk: " + path + ": " + where + " array with an empty name");
    if (!names.insert(a.name).second) throw std::invalid_argument(what + " appears twice");
    if (a.components < 1) throw std::invalid_argument(what + ": components must be >= 1");
    if (a.size() != tuples * std::size_t(a.components))
      throw std::invalid_argument(what + " has " + std::to_string(a.size()) + " values, expected " +
                                  std::to_string(tuples) + " tuples x " +
                                  std::to_string(a.components) + " components");
  }
}

void check_int32_count(const std::string& path, const char* what, std::size_t n) {
  if (n > std::size_t(std::numeric_limits<int32_t>::max()))
    throw std::invalid_argument("vtk: " + path + ": too many " + what + " for Int32 ids (" +
                                std::to_string(n) + ")");
}

void open_section(std::string& xml, const char* tag, const std::vector<DataArray>& arrays) {
  if (arrays.empty()) {
    xml += "      <";
    xml += tag;
    xml += "/>\n";
  } else {
    xml += "      <";
    xml += tag;
    xml += ">\n";
  }
}

void close_section(std::string& xml, const char* tag, const std::vector<DataArray>& arrays) {
  if (arrays.empty()) return;
  xml += "      </";
  xml += tag;
  xml += ">\n";
}

void data_section(VtkFileBuilder& b, const char* tag, const std::vector<DataArray>& arrays) {
  open_section(b.xml, tag, arrays);
  for (const auto& a : arrays) b.data_array(a);
  close_section(b.xml, tag, arrays);
}

void points_section(VtkFileBuilder& b, const std::vector<std::array<double, 3>>& points) {
  b.xml += "      <Points>\n";
  b.data_array("Points", 3, points.empty() ? nullptr : points.front().data(), 3 * points.size());
  b.xml += "      </Points>\n";
}

}  // namespace

void write_parallel_index(const std::string& path, bool unstructured, const std::vector<DataArray>& point_data,
                          const std::vector<DataArray>& cell_data, const std::vector<std::string>& pieces) {
  const char* type = unstructured ? "PUnstructuredGrid" : "PPolyData";
  std::string xml = VtkFileBuilder::file_header(type);
  xml += std::string("  <") + type + " GhostLevel=\"0\">\n";
  auto section = [&](const char* tag, const std::vector<DataArray>& arrays) {
    if (arrays.empty()) return;
    xml += std::string("    <") + tag + ">\n";
    for (const auto& a : arrays)
      xml += std::string("      <PDataArray type=\"") + a.vtk_type() + "\" Name=\"" + xml_escape(a.name) +
             "\" NumberOfComponents=\"" + std::to_string(a.components) + "\"/>\n";
    xml += std::string("    </") + tag + ">\n";
  };
  section("PPointData", point_data);
  section("PCellData", cell_data);
  xml += "    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (const auto& piece : pieces) xml += "    <Piece Source=\"" + xml_escape(piece) + "\"/>\n";
  xml += std::string("  </") + type + ">\n</VTKFile>\n";
  write_file_atomically(path, [&](std::FILE* f) {
    if (std::fwrite(xml.data(), 1, xml.size(), f) != xml.size()) io_failure("write failed");
  });
}

void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw OutputError(path, "cannot open '" + tmp + "': " + std::strerror(errno), errno);
  std::vector<char> buffer(std::size_t(1) << 20);
  std::setvbuf(f, buffer.data(), _IOFBF, buffer.size());
  try {
    write(f);
    if (std::fflush(f) != 0) io_failure("flush failed");
    if (::fsync(::fileno(f)) != 0) io_failure("fsync failed");
    std::FILE* g = f;
    f = nullptr;
    if (std::fclose(g) != 0) io_failure("close failed");
    if (std::rename(tmp.c_str(), path.c_str()) != 0) io_failure("rename failed");
  } catch (const std::exception& e) {
    const int err = errno;  // of the call that failed (before fclose/remove below)
    if (f) {
      __fpurge(f);  // drop what could not be written, or fclose would try again
      std::fclose(f);
    }
    std::remove(tmp.c_str());
    throw OutputError(path, e.what(), err);
  }
}

void write_vtp(const std::string& path, const std::vector<std::array<double, 3>>& points,
               const std::vector<DataArray>& point_data, Encoding encoding) {
  const std::size_t n = points.size();
  check_int32_count(path, "points", n);
  check_arrays(path, "point", point_data, n);

  // One vertex cell per point: connectivity 0..n-1, offsets 1..n.
  std::vector<int32_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = int32_t(i);
    offsets[i] = int32_t(i + 1);
  }

  VtkFileBuilder b(encoding);
  b.xml = VtkFileBuilder::file_header("PolyData");
  b.xml += "  <PolyData>\n";
  b.xml += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" +
           std::to_string(n) +
           "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  data_section(b, "PointData", point_data);
  points_section(b, points);
  b.xml += "      <Verts>\n";
  b.data_array("connectivity", 1, connectivity.data(), n);
  b.data_array("offsets", 1, offsets.data(), n);
  b.xml += "      </Verts>\n";
  b.xml += "    </Piece>\n  </PolyData>\n";
  write_file_atomically(path, [&](std::FILE* f) { b.write(f); });
}

void write_vtu(const std::string& path, const std::vector<std::array<double, 3>>& points,
               const std::vector<int32_t>& connectivity, const std::vector<int32_t>& offsets,
               const std::vector<uint8_t>& cell_types, const std::vector<DataArray>& point_data,
               const std::vector<DataArray>& cell_data, Encoding encoding) {
  const std::size_t np = points.size();
  const std::size_t nc = cell_types.size();
  const std::string where = "vtk: " + path + ": ";
  check_int32_count(path, "points", np);
  check_int32_count(path, "connectivity entries", connectivity.size());
  if (offsets.size() != nc)
    throw std::invalid_argument(where + "offsets has " + std::to_string(offsets.size()) +
                                " entries, expected one per cell (" + std::to_string(nc) +
                                "): offsets[i] is the end of cell i in connectivity");
  int32_t begin = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    const int expected = nodes_per_cell(cell_types[c]);
    if (expected < 0)
      throw std::invalid_argument(where + "cell " + std::to_string(c) + " has unsupported type " +
                                  std::to_string(unsigned(cell_types[c])) +
                                  " (supported: 1 vertex, 3 line, 9 quad, 12 hexahedron)");
    const int32_t end = offsets[c];
    if (end < begin || int64_t(end) > int64_t(connectivity.size()))
      throw std::invalid_argument(where + "offsets[" + std::to_string(c) + "] = " +
                                  std::to_string(end) + " is out of order or past connectivity");
    if (end - begin != expected)
      throw std::invalid_argument(where + "cell " + std::to_string(c) + " of type " +
                                  std::to_string(unsigned(cell_types[c])) + " has " +
                                  std::to_string(end - begin) + " nodes, expected " +
                                  std::to_string(expected));
    for (int32_t k = begin; k < end; ++k)
      if (connectivity[k] < 0 || std::size_t(connectivity[k]) >= np)
        throw std::invalid_argument(where + "cell " + std::to_string(c) + " refers to node " +
                                    std::to_string(connectivity[k]) + ", but there are " +
                                    std::to_string(np) + " points");
    begin = end;
  }
  if (std::size_t(begin) != connectivity.size())
    throw std::invalid_argument(where + "connectivity has " + std::to_string(connectivity.size()) +
                                " entries, but the cells use " + std::to_string(begin));
  check_arrays(path, "point", point_data, np);
  check_arrays(path, "cell", cell_data, nc);

  VtkFileBuilder b(encoding);
  b.xml = VtkFileBuilder::file_header("UnstructuredGrid");
  b.xml += "  <UnstructuredGrid>\n";
  b.xml += "    <Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" +
           std::to_string(nc) + "\">\n";
  data_section(b, "PointData", point_data);
  data_section(b, "CellData", cell_data);
  points_section(b, points);
  b.xml += "      <Cells>\n";
  b.data_array("connectivity", 1, connectivity.data(), connectivity.size());
  b.data_array("offsets", 1, offsets.data(), nc);
  b.data_array("types", 1, cell_types.data(), nc);
  b.xml += "      </Cells>\n";
  b.xml += "    </Piece>\n  </UnstructuredGrid>\n";
  write_file_atomically(path, [&](std::FILE* f) { b.write(f); });
}

}  // namespace bastion::vtk
