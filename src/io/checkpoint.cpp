#include "io/checkpoint.hpp"

#include <algorithm>

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>
#include <variant>
#include <stdexcept>

#include "core/error.hpp"
#include "io/vtk_writer.hpp"

namespace bastion {

namespace {
constexpr char kMagic[16] = {'B', 'A', 'S', 'T', 'I', 'O', 'N', '-', 'C', 'K', 'P', 'T', 0, 0, 0, 0};
constexpr size_t kHeader = 40;

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // x86-64 and aarch64 Linux: little endian, as the format says
  out.append(b, sizeof(T));
}
template <class T>
T get(std::string_view in, size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  return v;
}
[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw InputError(SourceLoc{path}, "", "checkpoint refused: " + why);
}
}  // namespace

std::string rank_checkpoint_path(const std::string& path, int rank) {
  if (rank == 0) return path;
  const std::string tag = ".rank" + std::to_string(rank);
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + tag;
  return path.substr(0, dot) + tag + path.substr(dot);
}

uint64_t fnv1a64(std::string_view bytes, uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

namespace {

// A canonical text of a table: "key=<kind>value;" in key order, numbers in hexadecimal floating
// point (exact), sub-tables in braces. `skip`: keys of this table left out.
void canonical(const Params& t, std::string& out, const std::vector<std::string>& skip = {});

void canonical_value(const Params::Value& value, std::string& out) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) out += fmt::format("d{:a}", v);
        else if constexpr (std::is_same_v<T, std::string>) out += fmt::format("s{}:{}", v.size(), v);
        else if constexpr (std::is_same_v<T, bool>) out += v ? "b1" : "b0";
        else if constexpr (std::is_same_v<T, std::vector<double>>) {
          out += "v[";
          for (double x : v) out += fmt::format("{:a},", x);
          out += "]";
        } else if constexpr (std::is_same_v<T, std::shared_ptr<Params>>) {
          out += "t{";
          canonical(*v, out);
          out += "}";
        } else if constexpr (std::is_same_v<T, std::vector<std::shared_ptr<Params>>>) {
          out += "a[";
          for (const auto& p : v) { out += "{"; canonical(*p, out); out += "}"; }
          out += "]";
        } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
          out += "m[";
          for (const auto& row : v) { out += "["; for (double x : row) out += fmt::format("{:a},", x); out += "]"; }
          out += "]";
        } else {  // std::vector<std::string>
          out += "w[";
          for (const auto& x : v) out += fmt::format("{}:{},", x.size(), x);
          out += "]";
        }
      },
      value);
}

void canonical(const Params& t, std::string& out, const std::vector<std::string>& skip) {
  for (const std::string& key : t.keys()) {
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    out += key + "=";
    const Params::Value& v = *t.peek(key);
    const auto* sub = std::get_if<std::shared_ptr<Params>>(&v);
    if (t.path().empty() && key == "run" && sub) {  // [run] without its termination controls
      out += "t{";
      canonical(**sub, out, {"end_time", "max_cycles"});
      out += "}";
    } else {
      canonical_value(v, out);
    }
    out += ";";
  }
}

}  // namespace

uint64_t scenario_hash(const Params& root) {
  std::string text;
  canonical(root, text);
  return fnv1a64(text);
}

void CheckpointWriter::record(std::string_view name, size_t elem_size, size_t count,
                              const std::function<void*(size_t)>& data) {
  put<uint32_t>(buf_, static_cast<uint32_t>(name.size()));
  buf_.append(name);
  put<uint64_t>(buf_, elem_size);
  put<uint64_t>(buf_, count);
  const size_t bytes = elem_size * count;
  if (bytes) buf_.append(static_cast<const char*>(data(count)), bytes);
}

void CheckpointWriter::mismatch(std::string_view, const std::string&, size_t, const std::string&) {
  throw std::logic_error("checkpoint writer: mismatch while saving");
}

std::string checkpoint_bytes(int dimension, uint64_t scenario_hash, const std::string& payload) {
  std::string s(kMagic, sizeof kMagic);
  put<uint32_t>(s, kCheckpointVersion);
  put<uint32_t>(s, static_cast<uint32_t>(dimension));
  put<uint64_t>(s, scenario_hash);
  put<uint64_t>(s, payload.size());
  s += payload;
  put<uint64_t>(s, fnv1a64(s));
  return s;
}

void write_checkpoint(const std::string& path, int dimension, uint64_t scenario_hash, const std::string& payload) {
  const std::string bytes = checkpoint_bytes(dimension, scenario_hash, payload);
  vtk::write_file_atomically(path, [&](std::FILE* f) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size())
      throw std::runtime_error("write failed (disk full?)");
  });
}

CheckpointFile read_checkpoint(const std::string& path, int dimension, uint64_t expected_hash,
                               const std::string& scenario) {
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse(path, "cannot open the file");
  return parse_checkpoint(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), path,
                          dimension, expected_hash, scenario);
}

CheckpointFile parse_checkpoint(std::string s, const std::string& path, int dimension, uint64_t expected_hash,
                                const std::string& scenario) {
  if (s.size() < sizeof kMagic || std::memcmp(s.data(), kMagic, sizeof kMagic) != 0)
    refuse(path, "not a Bastion checkpoint (no BASTION-CKPT header)");
  if (s.size() < kHeader) refuse(path, fmt::format("truncated: {} bytes, the header alone is {}", s.size(), kHeader));
  const auto version = get<uint32_t>(s, 16);
  // Versions 2 to 4 lack the SPH split among ranks or the rank count (a restart reads every
  // record in order, so it refuses them), and version 2's scenario hash was of the file's bytes; start_from takes
  // records by name and serves all three.
  if (version < 2 || version > kCheckpointVersion)
    refuse(path, fmt::format("format version {}, this bastion reads versions 2 to {}", version, kCheckpointVersion));
  CheckpointFile f;
  f.path = path;
  f.dimension = static_cast<int>(get<uint32_t>(s, 20));
  f.scenario_hash = get<uint64_t>(s, 24);
  const auto len = get<uint64_t>(s, 32);
  const uint64_t want = len > s.size() ? UINT64_MAX : kHeader + len + 8;
  if (s.size() < want)
    refuse(path, fmt::format("truncated: {} bytes, the header announces {}", s.size(), kHeader + len + 8));
  if (s.size() > want) refuse(path, fmt::format("{} bytes, the header announces {} (trailing bytes)", s.size(), want));
  const uint64_t sum = fnv1a64(std::string_view(s).substr(0, kHeader + len));
  if (sum != get<uint64_t>(s, kHeader + len)) refuse(path, "corrupt: the checksum does not match the contents");
  if (f.dimension != dimension)
    refuse(path, fmt::format("written by a {}D run, the scenario is {}D", f.dimension, dimension));
  if (expected_hash != 0 && version == 2)
    refuse(path, fmt::format("format version 2, whose scenario identity was the file's bytes: a restart cannot check it "
                             "against {}; use [run] start_from = \"{}\" in a scenario to go on from it",
                             scenario, path));
  if (expected_hash != 0 && version > 2 && version < kCheckpointVersion)
    refuse(path, fmt::format("format version {}, written by an earlier bastion: a restart reads version {} only; use "
                             "[run] start_from = \"{}\" in a scenario to go on from it",
                             version, kCheckpointVersion, path));
  if (expected_hash != 0 && f.scenario_hash != expected_hash)
    refuse(path, fmt::format("written by a different scenario than {} (scenario hash {:016x}, the file's {:016x}); "
                             "to start a changed scenario from it use [run] start_from",
                             scenario, expected_hash, f.scenario_hash));
  f.payload = s.substr(kHeader, len);
  return f;
}

std::string CheckpointReader::peek_name() const {
  const std::string_view p = f_.payload;
  if (pos_ + 4 > p.size()) return "";
  const auto n = get<uint32_t>(p, pos_);
  if (pos_ + 4 + n > p.size()) return "";
  return std::string(p.substr(pos_ + 4, n));
}

void CheckpointReader::record(std::string_view name, size_t elem_size, size_t,
                              const std::function<void*(size_t)>& data) {
  const std::string_view p = f_.payload;
  auto overrun = [&] { refuse(f_.path, fmt::format("record '{}' runs past the end of the payload", name)); };
  if (pos_ + 4 > p.size()) overrun();
  const auto n = get<uint32_t>(p, pos_);
  if (pos_ + 4 + n + 16 > p.size()) overrun();
  const std::string_view found = p.substr(pos_ + 4, n);
  if (found != name)
    refuse(f_.path, fmt::format("record '{}' expected, found '{}' (a checkpoint of another model?)", name, found));
  const auto es = get<uint64_t>(p, pos_ + 4 + n);
  const auto count = get<uint64_t>(p, pos_ + 12 + n);
  if (es != elem_size)
    refuse(f_.path, fmt::format("record '{}' has {}-byte elements, expected {}", name, es, elem_size));
  const size_t at = pos_ + 20 + n;
  if (count > (p.size() - at) / (es ? es : 1)) overrun();
  const size_t bytes = es * count;
  void* dst = data(count);
  if (bytes) std::memcpy(dst, p.data() + at, bytes);
  pos_ = at + bytes;
}

void CheckpointReader::mismatch(std::string_view name, const std::string& expected, size_t count,
                                const std::string& found) {
  refuse(f_.path, found.empty() ? fmt::format("record '{}' should hold {}, holds {} elements", name, expected, count)
                                : fmt::format("{} {} expected, found '{}'", name, expected, found));
}

CheckpointSections::CheckpointSections(const CheckpointFile& f) : f_(f) {
  const std::string_view p = f.payload;
  size_t pos = 0;
  std::string section;
  while (pos < p.size()) {
    if (pos + 4 > p.size()) refuse(f.path, "a record runs past the end of the payload");
    const auto n = get<uint32_t>(p, pos);
    if (pos + 20 + n > p.size()) refuse(f.path, "a record runs past the end of the payload");
    const std::string name(p.substr(pos + 4, n));
    const auto es = get<uint64_t>(p, pos + 4 + n);
    const auto count = get<uint64_t>(p, pos + 12 + n);
    const size_t at = pos + 20 + n;
    if (count > (p.size() - at) / (es ? es : 1)) refuse(f.path, fmt::format("record '{}' runs past the end", name));
    if (name == "section") {
      section = std::string(p.substr(at, count * es));
      order_.push_back(section);
    } else {
      recs_[{section, name}] = Rec{es, count, at};
    }
    pos = at + es * count;
  }
}

bool CheckpointSections::has(const std::string& section) const {
  for (const auto& s : order_)
    if (s == section) return true;
  return false;
}

const CheckpointSections::Rec* CheckpointSections::find(const std::string& section, const std::string& name) const {
  auto it = recs_.find({section, name});
  return it == recs_.end() ? nullptr : &it->second;
}

namespace {
class SectionReader final : public StateVisitor {
 public:
  SectionReader(const CheckpointSections& s, std::string section) : s_(s), section_(std::move(section)) {}
  bool loading() const override { return true; }
  size_t max_records() const override { return s_.file().payload.size(); }
  void record(std::string_view name, size_t elem_size, size_t, const std::function<void*(size_t)>& data) override {
    if (name == "section") {  // the section check of StateVisitor::section
      void* dst = data(section_.size());
      std::memcpy(dst, section_.data(), section_.size());
      return;
    }
    const auto* r = s_.find(section_, std::string(name));
    const std::string& path = s_.file().path;
    if (!r) refuse(path, fmt::format("section '{}' has no record '{}'", section_, name));
    if (r->elem_size != elem_size)
      refuse(path, fmt::format("record '{}' of '{}' has {}-byte elements, expected {}", name, section_, r->elem_size,
                               elem_size));
    void* dst = data(r->count);
    if (r->count) std::memcpy(dst, s_.file().payload.data() + r->offset, r->count * r->elem_size);
  }

 protected:
  [[noreturn]] void mismatch(std::string_view name, const std::string& expected, size_t count,
                             const std::string& found) override {
    refuse(s_.file().path, fmt::format("record '{}' of '{}': {} expected ({} {})", name, section_, expected, count, found));
  }

 private:
  const CheckpointSections& s_;
  std::string section_;
};
}  // namespace

std::unique_ptr<StateVisitor> CheckpointSections::reader(const std::string& section) const {
  return std::make_unique<SectionReader>(*this, section);
}

}  // namespace bastion
