// libFuzzer target of the model readers (scripts/fuzz builds and runs it): OFF (our parser),
// OBJ, STL and PLY (OpenMesh), then the BRep's validation (model/read_model.hpp). The first
// byte of the input picks the format, the rest is the file. Any input must end in a BRep or a
// funsheet::Error: a crash, a sanitizer report, another exception or a hang is a bug.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "model/read_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const ext[] = {"off", "obj", "stl", "ply"};
  const std::string path = "/dev/shm/funsheet_fuzz_model_" + std::to_string(::getpid()) + "." + ext[data[0] % 4];
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  try {
    funsheet::read_model(path);
  } catch (const funsheet::Error&) {
  }
  ::unlink(path.c_str());
  return 0;
}
