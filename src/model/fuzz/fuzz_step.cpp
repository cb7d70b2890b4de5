// libFuzzer target of the CAD reader (scripts/fuzz builds and runs it): the input is a STEP
// file, read through Gmsh's OpenCASCADE (model/cad.hpp) into a validated BRep. Any input must
// end in a BRep or a funsheet::Error (an import that runs past its time limit is one).
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "model/cad.hpp"
#include "model/read_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = "/dev/shm/funsheet_fuzz_step_" + std::to_string(::getpid()) + ".step";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    funsheet::CadOptions cad;
    cad.time_limit_s = 3;  // below libFuzzer's -timeout: a spinning import is refused, not a hang
    funsheet::read_cad(path, funsheet::ModelOptions{}, cad);
  } catch (const funsheet::Error&) {
  }
  ::unlink(path.c_str());
  return 0;
}
