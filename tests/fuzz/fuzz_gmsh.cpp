// libFuzzer harness of the Gmsh reader (fem/gmsh_reader.cpp): the input is a mesh file, MSH 2.2
// (our parser) or 4.x ASCII/binary (PETSc's), scanned for its groups and, where that succeeds,
// built into a DMPlex. Any outcome but a crash, a hang or a sanitizer report passes.
#include <cstdint>
#include <string>
#include <vector>

#include "fem/gmsh_reader.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  undex::fuzz::InitializePetsc();
  const std::string path = undex::fuzz::ScratchPath(".msh");
  if (!undex::fuzz::WriteBytes(path, data, size)) return 0;
  std::vector<std::string> part_names, set_names;
  if (undex::fem::ScanGmshGroups(PETSC_COMM_SELF, path, &part_names, &set_names) == 0) {
    DM dm = nullptr;
    if (undex::fem::CreateGmshMesh(PETSC_COMM_SELF, path, part_names, set_names, &dm) == 0)
      DMDestroy(&dm);
  }
  std::remove(path.c_str());
  return 0;
}
