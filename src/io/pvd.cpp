#include "io/pvd.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/vtk_writer.hpp"

namespace bastion::vtk {

PvdCollection::PvdCollection(std::string pvd_path) : path_(std::move(pvd_path)) {
  if (path_.empty()) throw std::invalid_argument("pvd: empty collection path");
  write();
}

PvdCollection::PvdCollection(std::string pvd_path, bool write_now) : path_(std::move(pvd_path)) {
  if (path_.empty()) throw std::invalid_argument("pvd: empty collection path");
  if (write_now) write();
}

void PvdCollection::restore(std::vector<Entry> entries) {
  entries_ = std::move(entries);
  write();
}

void PvdCollection::add(double time, const std::string& relative_file, int part) {
  if (!std::isfinite(time))
    throw std::invalid_argument("pvd: " + path_ + ": time of '" + relative_file +
                                "' is not finite");
  if (relative_file.empty()) throw std::invalid_argument("pvd: " + path_ + ": empty file name");
  if (part < 0)
    throw std::invalid_argument("pvd: " + path_ + ": part of '" + relative_file +
                                "' is negative (" + std::to_string(part) + ")");
  entries_.push_back({time, relative_file, part});
  try {
    write();
  } catch (...) {
    entries_.pop_back();  // keep the in-memory list equal to what is on disk
    throw;
  }
}

void PvdCollection::write() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& e : entries_) {
    char t[32];
    auto r = std::to_chars(t, t + sizeof t, e.time);  // shortest form that reads back exactly
    xml += "    <DataSet timestep=\"";
    xml.append(t, r.ptr);
    xml += "\" group=\"\" part=\"" + std::to_string(e.part) + "\" file=\"" + xml_escape(e.file) +
           "\"/>\n";
  }
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path_, [&](std::FILE* f) {
    if (std::fwrite(xml.data(), 1, xml.size(), f) != xml.size())
      throw std::runtime_error("write failed");
  });
}

}  // namespace bastion::vtk
