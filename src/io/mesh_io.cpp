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
  }
  text.fail("unknown format");
}

}  // namespace

Format format_from_path(const std::string& path) {
  std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".vtk") return Format::Vtk;
  if (ext == ".msh") return Format::Msh;
  if (ext == ".mesh") return Format::Medit;
  if (ext.empty()) throw Error(path + ": no file extension (expected .vtk, .msh or .mesh)");
  throw Error(path + ": unknown extension '" + ext + "' (expected .vtk, .msh or .mesh)");
}

HexMesh parse_hex_mesh(std::string_view bytes, Format format, const std::string& name, Warnings* warnings,
                       Fields* fields) {
  if (fields) *fields = {};
  return detail::to_hex_mesh(parse_raw(bytes, format, name, fields), name, warnings);
}

TetMesh parse_tet_mesh(std::string_view bytes, Format format, const std::string& name, Warnings* warnings) {
  return detail::to_tet_mesh(parse_raw(bytes, format, name, nullptr), name, warnings);
}

HexMesh read_hex_mesh(const std::string& path, Warnings* warnings, Fields* fields) {
  Format f = format_from_path(path);
  FileBytes file(path);
  return parse_hex_mesh(file.bytes(), f, path, warnings, fields);
}

HexMesh read_hex_mesh(const std::string& path, Warnings* warnings) {
  return read_hex_mesh(path, warnings, nullptr);
}

TetMesh read_tet_mesh(const std::string& path, Warnings* warnings) {
  Format f = format_from_path(path);
  FileBytes file(path);
  return parse_tet_mesh(file.bytes(), f, path, warnings);
}

void atomic_write(const std::string& path, const std::function<void(std::ostream&)>& body) {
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
    {
      std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
      if (!os) throw Error(path + ": cannot write: " + std::strerror(errno));
      body(os);
      os.flush();
      if (!os) throw Error(path + ": write failed: " + std::strerror(errno));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw Error(path + ": cannot write: " + std::strerror(errno));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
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

void write_hex_mesh(const std::string& path, const HexMesh& mesh, const Fields& fields, const WriteOptions& o) {
  Format f = format_from_path(path);
  check_writable(path, mesh.nodes, mesh.hexes, "hex");
  atomic_write(path, [&](std::ostream& os) {
    switch (f) {
      case Format::Vtk: detail::write_vtk(os, &mesh, nullptr, fields, o.binary); break;
      case Format::Msh: detail::write_msh(os, &mesh, nullptr, o.msh_version); break;
      case Format::Medit: detail::write_medit(os, &mesh, nullptr); break;
    }
  });
}

void write_tet_mesh(const std::string& path, const TetMesh& mesh, const Fields& fields, const WriteOptions& o) {
  Format f = format_from_path(path);
  check_writable(path, mesh.nodes, mesh.tets, "tet");
  check_writable(path, mesh.nodes, mesh.tagged_triangles, "tagged triangle");
  if (mesh.triangle_tags.size() != mesh.tagged_triangles.size())
    throw Error(path + ": cannot write: " + std::to_string(mesh.triangle_tags.size()) + " triangle tags for " +
                std::to_string(mesh.tagged_triangles.size()) + " tagged triangles");
  atomic_write(path, [&](std::ostream& os) {
    switch (f) {
      case Format::Vtk: detail::write_vtk(os, nullptr, &mesh, fields, o.binary); break;
      case Format::Msh: detail::write_msh(os, nullptr, &mesh, o.msh_version); break;
      case Format::Medit: detail::write_medit(os, nullptr, &mesh); break;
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
