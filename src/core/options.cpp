// Options helpers; see options.hpp.
#include "core/options.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace undex {

std::vector<std::string> ExtractOptionsFiles(int* argc, char** argv) {
  std::vector<std::string> files;
  int out = 1;
  for (int i = 1; i < *argc; ++i) {
    if (std::strcmp(argv[i], "-options_file") == 0 && i + 1 < *argc) {
      files.emplace_back(argv[++i]);
      continue;
    }
    argv[out++] = argv[i];
  }
  *argc = out;
  argv[out] = nullptr;
  return files;
}

namespace {

// Why an options file is refused before PETSc reads it, or an empty string: a NUL byte (not a
// text file; PETSc's reader and ours would see different lines), or a line that, comments ('#' to
// the end of the line) left out, names another options file (-options_file, -options_file_yaml,
// -options_string_yaml; PETSc's names ignore case): PETSc would read that file in turn, and a
// file naming itself recursed until the stack overflowed.
std::string RefusedOptionsFile(std::FILE* handle) {
  std::string text;
  char chunk[4096];
  for (size_t n; (n = std::fread(chunk, 1, sizeof chunk, handle)) > 0;) text.append(chunk, n);
  if (text.find('\0') != std::string::npos) return "not a text file (it holds a NUL byte)";
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    line = line.substr(0, line.find('#'));
    for (char& c : line) c = static_cast<char>(std::tolower((unsigned char)c));
    if (line.find("options_file") != std::string::npos ||
        line.find("options_string_yaml") != std::string::npos)
      return "names another options file (options_file inside a file is not read; give each "
             "file with its own -options_file)";
  }
  return "";
}

}  // namespace

PetscErrorCode InsertOptionsFiles(MPI_Comm comm, const std::vector<std::string>& files, int argc,
                                  char** argv) {
  PetscFunctionBeginUser;
  for (const std::string& file : files) {
    FILE* handle = std::fopen(file.c_str(), "r");
    PetscCheck(handle, comm, PETSC_ERR_FILE_OPEN, "-options_file %s: cannot open the file",
               file.c_str());
    const std::string refused = RefusedOptionsFile(handle);
    std::fclose(handle);
    PetscCheck(refused.empty(), comm, PETSC_ERR_USER_INPUT, "-options_file %s: %s", file.c_str(),
               refused.c_str());
    const auto ends_with = [&](const char* suffix) {
      const size_t n = std::strlen(suffix);
      return file.size() >= n && file.compare(file.size() - n, n, suffix) == 0;
    };
    PetscErrorCode ierr;
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
    if (ends_with(".yaml") || ends_with(".yml")) {
      ierr = PetscOptionsInsertFileYAML(comm, nullptr, file.c_str(), PETSC_TRUE);
    } else {
      ierr = PetscOptionsInsertFile(comm, nullptr, file.c_str(), PETSC_TRUE);
    }
    PetscCall(PetscPopErrorHandler());
    PetscCheck(!ierr, comm, PETSC_ERR_FILE_UNEXPECTED,
               "-options_file %s: malformed options file (PETSc could not parse it)", file.c_str());
  }
  if (!files.empty() && argc > 1) PetscCall(PetscOptionsInsertArgs(nullptr, argc - 1, argv + 1));
  PetscFunctionReturn(0);
}

PetscErrorCode CheckFiniteNumbers(MPI_Comm comm) {
  char* all = nullptr;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetAll(nullptr, &all));
  std::istringstream stream(all ? all : "");
  std::string name, token, bad_name, bad_value;
  while (stream >> token && bad_name.empty()) {
    char* end = nullptr;
    std::strtod(token.c_str(), &end);
    const bool number = end && *end == '\0';  // -inf and -nan are values, not names
    if (token.size() > 1 && token[0] == '-' && std::isalpha((unsigned char)token[1]) && !number) {
      name = token;
      continue;
    }
    std::istringstream items(token);
    for (std::string item; std::getline(items, item, ',') && bad_name.empty();) {
      char* end = nullptr;
      const double number = std::strtod(item.c_str(), &end);
      if (!item.empty() && end && *end == '\0' && !std::isfinite(number)) {
        bad_name = name;
        bad_value = token;
      }
    }
  }
  PetscCall(PetscFree(all));
  PetscCheck(bad_name.empty(), comm, PETSC_ERR_USER_INPUT,
             "%s = %s is not allowed: no option takes an infinite or NaN number", bad_name.c_str(),
             bad_value.c_str());
  PetscFunctionReturn(0);
}

namespace {
std::vector<std::pair<std::string, std::string>>& UnusedOptionReasons() {
  static std::vector<std::pair<std::string, std::string>> reasons;
  return reasons;
}
}  // namespace

void ExplainUnusedOptions(const std::string& prefix, const std::string& reason) {
  UnusedOptionReasons().emplace_back(prefix, reason);
}

PetscErrorCode CheckAllOptionsUsed(MPI_Comm comm) {
  PetscInt n_left = 0;
  char** names = nullptr;
  char** values = nullptr;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsLeftGet(nullptr, &n_left, &names, &values));
  // Options PETSc itself reads at finalize or on demand, which are legitimately "unused" here.
  static const char* kAllowed[] = {"log_view",
                                   "malloc_debug",
                                   "malloc_dump",
                                   "options_left",
                                   "undex_traceback",
                                   "help",
                                   "info",
                                   "log_trace",
                                   "on_error_abort",
                                   "options_view",
                                   "check_pointer_intensity",
                                   "malloc_test",
                                   "fp_trap",
                                   "no_signal_handler",
                                   "history",
                                   "log_all",
                                   "objects_dump",
                                   "memory_view",
                                   "viewer_binary_skip_info"};
  std::string unknown;
  for (PetscInt i = 0; i < n_left && unknown.empty(); ++i) {
    bool allowed = false;
    for (const char* name : kAllowed) allowed = allowed || std::strcmp(names[i], name) == 0;
    if (!allowed) unknown = names[i];
  }
  PetscCall(PetscOptionsLeftRestore(nullptr, &n_left, &names, &values));
  for (const auto& [prefix, reason] : UnusedOptionReasons())
    PetscCheck(unknown.empty() || unknown.compare(0, prefix.size(), prefix) != 0, comm,
               PETSC_ERR_USER_INPUT, "-%s is not used: %s", unknown.c_str(), reason.c_str());
  PetscCheck(unknown.empty(), comm, PETSC_ERR_USER_INPUT,
             "unknown option -%s (no module reads it; 'undex -help' lists every option)",
             unknown.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode OptionsGetNameList(PetscOptionItems* PetscOptionsObject, const char* option,
                                  const char* help, std::vector<std::string>* names,
                                  PetscBool* set) {
  char buffer[PETSC_MAX_PATH_LEN];
  PetscBool found = PETSC_FALSE;
  PetscFunctionBeginUser;
  const std::string defaults = JoinNames(*names);
  PetscCall(
      PetscOptionsString(option, help, nullptr, defaults.c_str(), buffer, sizeof(buffer), &found));
  if (found) {
    names->clear();
    std::stringstream stream(buffer);
    std::string item;
    while (std::getline(stream, item, ',')) {
      if (!item.empty()) names->push_back(item);
    }
  }
  if (set) *set = found;
  PetscFunctionReturn(0);
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (size_t i = 0; i < names.size(); ++i) joined += (i ? "," : "") + names[i];
  return joined;
}

}  // namespace undex
