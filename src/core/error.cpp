// One-line error handler; see error.hpp.
#include "core/error.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace undex {
namespace {

// PETSc's messages for a value it cannot convert name the value, not the option: "Input string
// abc has no numeric value", "... has no integer value ...", "Unknown logical value: abc".
// Returns the value, or an empty string for any other message.
std::string UnconvertedValue(const char* message) {
  static const char* kInput = "Input string ";
  static const char* kLogical = "Unknown logical value: ";
  const std::string text = message ? message : "";
  if (text.rfind(kInput, 0) == 0) {
    const size_t end = text.find(" has no ", std::strlen(kInput));
    if (end != std::string::npos)
      return text.substr(std::strlen(kInput), end - std::strlen(kInput));
  } else if (text.rfind(kLogical, 0) == 0) {
    return text.substr(std::strlen(kLogical));
  }
  return "";
}

// The options whose value is `value` or holds it as a comma-separated item (or an end of an item's
// range a-b), "-a or -b"; empty
// where none does. Reads the whole database (PetscOptionsGetAll: "-name value -name value ...").
std::string OptionsHolding(const std::string& value) {
  char* all = nullptr;
  if (value.empty() || PetscOptionsGetAll(nullptr, &all) || !all) return "";
  std::vector<std::string> tokens;
  std::istringstream stream(all);
  for (std::string token; stream >> token;) tokens.push_back(token);
  PetscFree(all);
  const auto is_name = [](const std::string& token) {
    char* end = nullptr;
    std::strtod(token.c_str(), &end);  // -inf and -nan are values
    return token.size() > 1 && token[0] == '-' && std::isalpha((unsigned char)token[1]) &&
           !(end && *end == '\0');
  };
  std::string found;
  for (size_t i = 0; i + 1 < tokens.size(); ++i) {
    if (!is_name(tokens[i]) || is_name(tokens[i + 1])) continue;
    std::istringstream items(tokens[i + 1]);
    bool holds = tokens[i + 1] == value;
    for (std::string item; std::getline(items, item, ',');) {
      // An integer list item "a-b" is a range to PETSc, which then reports "a" or "b" alone.
      const size_t dash = item.find('-', 1);
      holds = holds || item == value ||
              (dash != std::string::npos &&
               (item.substr(0, dash) == value || item.substr(dash + 1) == value));
    }
    if (holds && found.find(tokens[i]) == std::string::npos)
      found += (found.empty() ? "" : " or ") + tokens[i];
  }
  return found;
}

PetscErrorCode OneLineErrorHandler(MPI_Comm comm, int line, const char* function, const char* file,
                                   PetscErrorCode code, PetscErrorType type, const char* message,
                                   void*) {
  if (type != PETSC_ERROR_INITIAL) return code;  // only the first report of an error is printed
  int rank = 0;
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized && comm != MPI_COMM_NULL) MPI_Comm_rank(comm, &rank);
  if (rank != 0) return code;
  const bool user_error = code == PETSC_ERR_USER_INPUT || code == PETSC_ERR_ARG_OUTOFRANGE ||
                          code == PETSC_ERR_ARG_WRONG || code == PETSC_ERR_FILE_OPEN ||
                          code == PETSC_ERR_FILE_READ || code == PETSC_ERR_FILE_UNEXPECTED ||
                          code == PETSC_ERR_FILE_WRITE || code == PETSC_ERR_USER ||
                          code == PETSC_ERR_NOT_CONVERGED;
  const std::string value = UnconvertedValue(message);
  const std::string options = OptionsHolding(value);
  if (!options.empty()) {
    std::fprintf(stderr, "undex: error: %s %s: %s\n", options.c_str(), value.c_str(), message);
  } else if (user_error || !file) {
    std::fprintf(stderr, "undex: error: %s\n", message ? message : "(no message)");
  } else {
    std::fprintf(stderr, "undex: error: %s (PETSc error %d in %s at %s:%d)\n",
                 message ? message : "(no message)", (int)code, function ? function : "?", file,
                 line);
  }
  std::fflush(stderr);
  return code;
}

}  // namespace

PetscErrorCode InstallErrorHandler() {
  PetscBool traceback = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetBool(nullptr, nullptr, "-undex_traceback", &traceback, nullptr));
  if (!traceback) PetscCall(PetscPushErrorHandler(OneLineErrorHandler, nullptr));
  PetscFunctionReturn(0);
}

}  // namespace undex
