// libFuzzer target of the medit reader (scripts/fuzz builds and runs it). Any input must end
// in a mesh or a funsheet::Error: a crash, a sanitizer report, another exception, a hang or
// an allocation beyond the RSS limit is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace funsheet;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    io::Warnings w;
    io::Fields f;
    io::parse_hex_mesh(bytes, io::Format::Medit, "fuzz.medit", &w, &f);
  } catch (const Error&) {
  }
  try {
    io::parse_tet_mesh(bytes, io::Format::Medit, "fuzz.medit");
  } catch (const Error&) {
  }
  return 0;
}
