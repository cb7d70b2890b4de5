// libFuzzer target of the medit reader (scripts/fuzz builds and runs it); see fuzz_reader.hpp.
#include "fuzz_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_reader(data, size, funsheet::io::Format::Medit, "fuzz.medit");
}
