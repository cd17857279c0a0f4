// libFuzzer harness of the options-file reading (core/options.cpp, as the driver does it for
// -options_file): the first byte picks YAML (.yaml) or PETSc's plain format, the rest is the file
// ("@self@" in it replaced by the file's own path).
// The file is inserted, every option is checked as read or unknown, and the database is cleared
// for the next input. Any outcome but a crash, a hang or a sanitizer report passes.
#include <cstdint>
#include <string>
#include <vector>

#include "core/options.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  undex::fuzz::InitializePetsc();
  if (size == 0) return 0;
  const undex::fuzz::CloseLeakedDescriptors close_leaked;
  const bool yaml = data[0] & 1;
  const std::string path = undex::fuzz::ScratchPath(yaml ? ".yaml" : ".txt");
  // "@self@" in an input stands for the file's own path (a file that names itself).
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  for (size_t at = text.find("@self@"); at != std::string::npos; at = text.find("@self@", at))
    text.replace(at, 6, path);
  if (!undex::fuzz::WriteBytes(path, reinterpret_cast<const std::uint8_t*>(text.data()),
                               text.size()))
    return 0;
  static char program[] = "undex";
  char* argv[] = {program, nullptr};
  if (undex::InsertOptionsFiles(PETSC_COMM_WORLD, {path}, 1, argv) == 0)
    undex::CheckAllOptionsUsed(PETSC_COMM_WORLD);
  PetscOptionsClear(nullptr);
  std::remove(path.c_str());
  return 0;
}
