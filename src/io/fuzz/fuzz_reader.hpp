#pragma once
// The one body of the reader fuzz targets (scripts/fuzz builds one per format). Any input must
// end in a mesh or a funsheet::Error: a crash, a sanitizer report, another exception, a hang or
// an allocation beyond the RSS limit is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/mesh_io.hpp"

inline int fuzz_reader(const uint8_t* data, size_t size, funsheet::io::Format format,
                       const char* name) {
  using namespace funsheet;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    io::Warnings w;
    io::Fields f;
    io::parse_hex_mesh(bytes, format, name, &w, &f);
  } catch (const Error&) {
  }
  try {  // with tags: the quads matched to boundary faces, block ids (io/tags.hpp)
    io::Warnings w;
    io::Fields f;
    io::MeshTags t;
    io::parse_hex_mesh(bytes, format, name, &w, &f, &t);
  } catch (const Error&) {
  }
  try {
    io::parse_tet_mesh(bytes, format, name);
  } catch (const Error&) {
  }
  return 0;
}
