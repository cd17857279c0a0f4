// Shared set-up of the libFuzzer harnesses: PETSc (and MPI) started once per process, quiet, with
// no signal handler of its own (AddressSanitizer and libFuzzer keep theirs), and the fuzzed bytes
// written to a file of this process, since every reader under test opens a file by name.
#pragma once
#include <dirent.h>
#include <petscsys.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <set>
#include <string>

namespace undex::fuzz {

// Starts PETSc on the first call (every later call does nothing). Not collective: the harnesses
// run on one process.
inline void InitializePetsc() {
  static bool initialized = false;
  if (initialized) return;
  initialized = true;
  static char program[] = "undex_fuzz";
  static char no_signal_handler[] = "-no_signal_handler";
  static char* arguments[] = {program, no_signal_handler, nullptr};
  static char** argv = arguments;
  static int argc = 2;
  if (PetscInitialize(&argc, &argv, nullptr, nullptr)) std::abort();
  // Errors are the expected outcome of most inputs: returned, never printed.
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
}

// A path of this process under the temporary directory, ending in `suffix`.
inline std::string ScratchPath(const std::string& suffix) {
  const char* directory = std::getenv("TMPDIR");
  return std::string(directory && directory[0] ? directory : "/tmp") + "/undex_fuzz_" +
         std::to_string(getpid()) + suffix;
}

// Writes `size` bytes to `path` (replacing it); false where the file cannot be written.
inline bool WriteBytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return false;
  const bool written = std::fwrite(data, 1, size, file) == size;
  return std::fclose(file) == 0 && written;
}

// The file descriptors open now.
inline std::set<int> OpenDescriptors() {
  std::set<int> descriptors;
  DIR* directory = opendir("/proc/self/fd");
  if (!directory) return descriptors;
  while (const dirent* entry = readdir(directory))
    if (entry->d_name[0] != '.') descriptors.insert(std::atoi(entry->d_name));
  descriptors.erase(dirfd(directory));
  closedir(directory);
  return descriptors;
}

// Closes, when it goes out of scope, every descriptor opened during its lifetime and left open:
// PETSc 3.18's plain options-file reader leaks its file on a malformed file (harmless once per
// undex run, but a long fuzz would run out of descriptors).
class CloseLeakedDescriptors {
 public:
  CloseLeakedDescriptors() : before_(OpenDescriptors()) {}
  ~CloseLeakedDescriptors() {
    for (int descriptor : OpenDescriptors())
      if (!before_.count(descriptor)) close(descriptor);
  }

 private:
  std::set<int> before_;
};

}  // namespace undex::fuzz
