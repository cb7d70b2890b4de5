// Front door of src/io: format by extension, files mapped into memory and handed to the
// format parsers (vtk.cpp, msh.cpp, medit.cpp), writers through atomic_write.
#include "io/mesh_io.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "io/face_labels.hpp"
#include "io/raw_mesh.hpp"

namespace funsheet::io {
namespace {

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

/// A whole file in memory: mapped when it is a regular file, read otherwise.
class FileBytes {
 public:
  explicit FileBytes(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(path + ": cannot open: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
      int e = errno;
      ::close(fd);
      throw Error(path + ": cannot open: " + std::strerror(e));
    }
    if (S_ISDIR(st.st_mode)) {
      ::close(fd);
      throw Error(path + ": is a directory, not a mesh file");
    }
    if (S_ISREG(st.st_mode) && st.st_size > 0) {
      void* p = ::mmap(nullptr, static_cast<size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
      if (p != MAP_FAILED) {
        ::madvise(p, static_cast<size_t>(st.st_size), MADV_SEQUENTIAL);
        map_ = p;
        size_ = static_cast<size_t>(st.st_size);
        ::close(fd);
        return;
      }
    }
    char buf[1 << 16];
    for (;;) {
      ssize_t k = ::read(fd, buf, sizeof buf);
      if (k < 0 && errno == EINTR) continue;
      if (k < 0) {
        int e = errno;
        ::close(fd);
        throw Error(path + ": read error: " + std::strerror(e));
      }
      if (k == 0) break;
      copy_.append(buf, static_cast<size_t>(k));
    }
    ::close(fd);
  }
  ~FileBytes() {
    if (map_) ::munmap(map_, size_);
  }
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  std::string_view bytes() const {
    return map_ ? std::string_view(static_cast<const char*>(map_), size_) : std::string_view(copy_);
  }

 private:
  void* map_ = nullptr;
  size_t size_ = 0;
  std::string copy_;
};

detail::RawMesh parse_raw(std::string_view bytes, Format format, const std::string& name, Fields* fields) {
  detail::Text text{bytes, name};
  if (bytes.empty()) text.fail("empty file");
  switch (format) {
    case Format::Vtk: return detail::parse_vtk(text, fields);
    case Format::Msh: return detail::parse_msh(text);
    case Format::Medit: return detail::parse_medit(text);
    case Format::Exo: text.fail("Exodus II is read from a file, not from memory");
  }
  text.fail("unknown format");
}

}  // namespace

Format format_from_path(const std::string& path) {
  std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".vtk") return Format::Vtk;
  if (ext == ".msh") return Format::Msh;
  if (ext == ".mesh") return Format::Medit;
  if (ext == ".exo") return Format::Exo;
  if (ext.empty()) throw Error(path + ": no file extension (expected .vtk, .msh, .mesh or .exo)");
  throw Error(path + ": unknown extension '" + ext + "' (expected .vtk, .msh, .mesh or .exo)");
}

HexMesh parse_hex_mesh(std::string_view bytes, Format format, const std::string& name, Warnings* warnings,
                       Fields* fields, MeshTags* tags) {
  if (fields) *fields = {};
  std::vector<Index> renumbered;
  HexMesh m = detail::to_hex_mesh(parse_raw(bytes, format, name, fields), name, warnings, tags, &renumbered);
  // A renumbered hex's local faces 4 and 5 trade places: so do its face labels (face_labels.hpp).
  if (fields && !renumbered.empty()) {
    Field *f4 = nullptr, *f5 = nullptr;
    for (Field& f : fields->cell) {
      if (f.name == face_label_field_name(4)) f4 = &f;
      if (f.name == face_label_field_name(5)) f5 = &f;
    }
    if (f4 && f5 && f4->values.size() == m.hexes.size() && f5->values.size() == m.hexes.size())
      for (Index h : renumbered) std::swap(f4->values[h], f5->values[h]);
  }
  return m;
}

TetMesh parse_tet_mesh(std::string_view bytes, Format format, const std::string& name, Warnings* warnings) {
  return detail::to_tet_mesh(parse_raw(bytes, format, name, nullptr), name, warnings);
}

HexMesh read_hex_mesh(const std::string& path, Warnings* warnings, Fields* fields, MeshTags* tags) {
  Format f = format_from_path(path);
  if (f == Format::Exo) {
    if (fields) *fields = {};
    FileBytes file(path);  // the same one-line errors for a missing file or a folder
    if (file.bytes().empty()) throw Error(path + ": empty file");
    return detail::to_hex_mesh(detail::read_exodus(path), path, warnings, tags);
  }
  FileBytes file(path);
  return parse_hex_mesh(file.bytes(), f, path, warnings, fields, tags);
}

HexMesh read_hex_mesh(const std::string& path, Warnings* warnings, Fields* fields) {
  return read_hex_mesh(path, warnings, fields, nullptr);
}

HexMesh read_hex_mesh(const std::string& path, Warnings* warnings) {
  return read_hex_mesh(path, warnings, nullptr);
}

TetMesh read_tet_mesh(const std::string& path, Warnings* warnings) {
  Format f = format_from_path(path);
  if (f == Format::Exo) throw Error(path + ": Exodus II is read as a hex mesh only");
  FileBytes file(path);
  return parse_tet_mesh(file.bytes(), f, path, warnings);
}

void atomic_write_file(const std::string& path, const std::function<void(const std::string&)>& body) {
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data());
  if (fd < 0) throw Error(path + ": cannot write: " + std::strerror(errno));
  // mkstemp creates the file 0600; give it the usual permissions.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  const std::string tmp(name.data());
  try {
    body(tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw Error(path + ": cannot write: " + std::strerror(errno));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

void atomic_write(const std::string& path, const std::function<void(std::ostream&)>& body) {
  atomic_write_file(path, [&](const std::string& tmp) {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw Error(path + ": cannot write: " + std::strerror(errno));
    body(os);
    os.flush();
    if (!os) throw Error(path + ": write failed: " + std::strerror(errno));
  });
}

/// A writer refuses what no reader would accept back: node indices out of range, non-finite
/// coordinates (checked before the output file is created).
template <class Cells>
void check_writable(const std::string& path, const std::vector<Vec3>& nodes, const Cells& cells, const char* kind) {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (!std::isfinite(nodes[i].x) || !std::isfinite(nodes[i].y) || !std::isfinite(nodes[i].z))
      throw Error(path + ": cannot write: node " + std::to_string(i) + " has a non-finite coordinate");
  for (size_t c = 0; c < cells.size(); ++c)
    for (Index v : cells[c])
      if (v < 0 || static_cast<size_t>(v) >= nodes.size())
        throw Error(path + ": cannot write: " + kind + " " + std::to_string(c) + " has node " + std::to_string(v) +
                    " out of range (" + std::to_string(nodes.size()) + " nodes)");
}

namespace {
void write_hex(const std::string& path, const HexMesh& mesh, const Fields& fields, const WriteOptions& o,
               const MeshTags* tags) {
  Format f = format_from_path(path);
  check_writable(path, mesh.nodes, mesh.hexes, "hex");
  if (tags) {
    if (!tags->block.empty() && tags->block.size() != mesh.hexes.size())
      throw Error(path + ": cannot write: " + std::to_string(tags->block.size()) + " block ids for " +
                  std::to_string(mesh.hexes.size()) + " hexes");
    for (const BoundaryQuad& q : tags->quads)
      if (q.hex < 0 || q.hex >= mesh.num_hexes() || q.face < 0 || q.face > 5 || q.surface < 0)
        throw Error(path + ": cannot write: a boundary quad names no face of a hex, or a negative surface");
  }
  if (f == Format::Exo) {
    static const MeshTags none;
    atomic_write_file(path, [&](const std::string& tmp) { detail::write_exodus(tmp, mesh, tags ? *tags : none); });
    return;
  }
  atomic_write(path, [&](std::ostream& os) {
    switch (f) {
      case Format::Vtk: detail::write_vtk(os, &mesh, nullptr, fields, o.binary, tags); break;
      case Format::Msh: detail::write_msh(os, &mesh, nullptr, o.msh_version, tags); break;
      case Format::Medit: detail::write_medit(os, &mesh, nullptr, tags); break;
      case Format::Exo: break;
    }
  });
}
}  // namespace

void write_hex_mesh(const std::string& path, const HexMesh& mesh, const Fields& fields, const WriteOptions& o) {
  write_hex(path, mesh, fields, o, nullptr);
}

void write_hex_mesh(const std::string& path, const HexMesh& mesh, const Fields& fields, const WriteOptions& o,
                    const MeshTags& tags) {
  write_hex(path, mesh, fields, o, &tags);
}

void write_tet_mesh(const std::string& path, const TetMesh& mesh, const Fields& fields, const WriteOptions& o) {
  Format f = format_from_path(path);
  check_writable(path, mesh.nodes, mesh.tets, "tet");
  check_writable(path, mesh.nodes, mesh.tagged_triangles, "tagged triangle");
  if (f == Format::Exo) throw Error(path + ": cannot write: Exodus II is written for hex meshes only");
  if (mesh.triangle_tags.size() != mesh.tagged_triangles.size())
    throw Error(path + ": cannot write: " + std::to_string(mesh.triangle_tags.size()) + " triangle tags for " +
                std::to_string(mesh.tagged_triangles.size()) + " tagged triangles");
  atomic_write(path, [&](std::ostream& os) {
    switch (f) {
      case Format::Vtk: detail::write_vtk(os, nullptr, &mesh, fields, o.binary); break;
      case Format::Msh: detail::write_msh(os, nullptr, &mesh, o.msh_version); break;
      case Format::Medit: detail::write_medit(os, nullptr, &mesh); break;
      case Format::Exo: break;
    }
  });
}

void write_hex_mesh(const std::string& path, const HexMesh& mesh, const Fields& fields) {
  write_hex_mesh(path, mesh, fields, WriteOptions{});
}
void write_tet_mesh(const std::string& path, const TetMesh& mesh, const Fields& fields) {
  write_tet_mesh(path, mesh, fields, WriteOptions{});
}

}  // namespace funsheet::io
