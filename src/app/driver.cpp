// The undex driver; see driver.hpp. Reads the run-level options, names the case, prepares the
// output directory and hands over to the fluid or the structural scene.
#include "app/driver.hpp"

#include <cmath>

#include "app/fluid_run.hpp"
#include "app/run_context.hpp"
#include "app/run_loop.hpp"
#include "app/scenes/fluid_scene.hpp"
#include "app/shell_scene.hpp"
#include "core/options.hpp"
#include "core/stages.hpp"
#include "io/output_directory.hpp"
#include "materials/material_library.hpp"

namespace undex {
namespace {

constexpr const char* kDefaultScene = "free_field";
constexpr const char* kShellScene = "shell";

// The default scene (no -scene and no -options_file): a contact explosion through SPH-FEM, the
// coarse level of cases/plate_contact (case.yaml): 50 g of TNT touching the centre of a clamped
// 0.4 m x 0.4 m mild-steel plate, 3 mm thick, void-backed, in water; a quarter model at 6 mm
// particles and 40 x 40 shell cells to 0.4 ms (about 32 000 particles, 1316 steps). Each option
// applies only where the command line does not set it.
constexpr const char* kDefaultSceneOptions[][2] = {
    {"-scene", "plate_charge"},
    {"-charge_mass", "0.05"},
    {"-charge_standoff", "0"},
    {"-water_box", "0,0.2,0,0.2,-0.15,0"},
    {"-water_boundary", "wall,open,wall,open,open,open"},
    {"-water_pressure", "0"},
    {"-sph_dx", "0.006"},
    {"-sph_density", "continuity"},
    {"-sph_sponge_width", "0.03"},
    {"-shell_plate_cells", "40,40"},
    {"-shell_part_plate_thickness", "0.003"},
    {"-end_time", "4e-4"},
    {"-output_interval", "2e-5"}};

PetscErrorCode InsertDefaultSceneOptions(const std::vector<std::string>& options_files) {
  PetscBool scene_set = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-scene", &scene_set));
  if (scene_set || !options_files.empty()) PetscFunctionReturn(0);
  for (const auto& option : kDefaultSceneOptions) {
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, option[0], &set));
    if (!set) PetscCall(PetscOptionsSetValue(nullptr, option[0], option[1]));
  }
  PetscFunctionReturn(0);
}

// cases/<name>/case.yaml -> <name>; other files -> their base name without extension.
std::string CaseNameFromFile(const std::string& file) {
  std::string path = file;
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  const std::string stem = dot == std::string::npos ? base : base.substr(0, dot);
  if (stem == "case" && slash != std::string::npos) {
    const std::string folder = path.substr(0, slash);
    const size_t parent = folder.find_last_of('/');
    return parent == std::string::npos ? folder : folder.substr(parent + 1);
  }
  return stem;
}

PetscErrorCode ReadRunOptions(MPI_Comm comm, const std::vector<std::string>& options_files,
                              std::string* scene, RunContext* context) {
  std::vector<std::string> names = FluidSceneNames();
  names.push_back(kShellScene);
  std::vector<const char*> name_list;
  for (const std::string& name : names) name_list.push_back(name.c_str());
  PetscInt scene_index = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == kDefaultScene) scene_index = static_cast<PetscInt>(i);
  }
  char output_dir[PETSC_MAX_PATH_LEN] = "";
  char restart_dir[PETSC_MAX_PATH_LEN] = "";
  PetscInt max_steps = -1;
  PetscBool end_time_set = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Run options", nullptr);
  PetscCall(PetscOptionsEList("-scene", "Scene to run", nullptr, name_list.data(),
                              static_cast<PetscInt>(name_list.size()), name_list[scene_index],
                              &scene_index, nullptr));
  *scene = names[scene_index];
  context->case_name = options_files.empty() ? *scene : CaseNameFromFile(options_files.front());
  const std::string default_output = "out/" + context->case_name;
  PetscCall(PetscOptionsString("-output_dir", "Directory for summary.json, probes.csv, fields.h5",
                               nullptr, default_output.c_str(), output_dir, sizeof(output_dir),
                               nullptr));
  if (!output_dir[0])
    PetscCall(PetscStrncpy(output_dir, default_output.c_str(), sizeof(output_dir)));
  PetscCall(PetscOptionsReal("-end_time", "Simulated end time in s (default: the scene's)", nullptr,
                             context->end_time, &context->end_time, &end_time_set));
  PetscCall(PetscOptionsReal(
      "-output_interval", "Simulated seconds between fields.h5 frames (default: 20 per run)",
      nullptr, context->output_interval, &context->output_interval, nullptr));
  PetscCall(PetscOptionsReal(
      "-checkpoint_interval", "Simulated seconds between checkpoints (default: none but the last)",
      nullptr, context->checkpoint_interval, &context->checkpoint_interval, nullptr));
  PetscCall(PetscOptionsString("-restart", "Continue the run from DIR/checkpoint.h5", nullptr, "",
                               restart_dir, sizeof(restart_dir), nullptr));
  PetscCall(PetscOptionsReal("-progress_interval", "Wall seconds between progress lines", nullptr,
                             context->progress_interval, &context->progress_interval, nullptr));
  PetscCall(PetscOptionsInt("-max_steps", "Stop after this many steps (-1: no limit)", nullptr,
                            max_steps, &max_steps, nullptr));
  PetscOptionsEnd();
  context->output_dir = output_dir;
  context->restart_dir = restart_dir;
  context->max_steps = max_steps;
  PetscCheck(!end_time_set || (std::isfinite(context->end_time) && context->end_time > 0), comm,
             PETSC_ERR_USER_INPUT, "-end_time = %g is not allowed: it must be finite and > 0",
             context->end_time);
  PetscCheck(std::isfinite(context->output_interval), comm, PETSC_ERR_USER_INPUT,
             "-output_interval = %g is not allowed: it must be a finite number of seconds",
             context->output_interval);
  PetscCheck(std::isfinite(context->checkpoint_interval), comm, PETSC_ERR_USER_INPUT,
             "-checkpoint_interval = %g is not allowed: it must be a finite number of seconds",
             context->checkpoint_interval);
  PetscCheck(context->progress_interval >= 0, comm, PETSC_ERR_USER_INPUT,
             "-progress_interval = %g is not allowed: it must be >= 0", context->progress_interval);
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunDriver(MPI_Comm comm, const std::vector<std::string>& options_files) {
  std::string scene;
  RunContext context;
  PetscBool help = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(RegisterStages());
  PetscCall(StageBegin(Stage::kSetup));
  PetscCall(PetscOptionsHasHelp(nullptr, &help));
  if (!help) PetscCall(InsertDefaultSceneOptions(options_files));
  PetscCall(ReadRunOptions(comm, options_files, &scene, &context));
  materials::MaterialLibrary materials;
  PetscCall(materials.SetFromOptions(comm));
  if (help) {
    // List every module's options (PETSc prints each block as it is read), then stop.
    PetscCall(FluidOptionsHelp(comm, materials));
    PetscCall(ShellSceneOptionsHelp(comm));
    PetscCall(RunLoopOptionsHelp(comm));
    PetscCall(StageEnd(Stage::kSetup));
    PetscFunctionReturn(0);
  }
  PetscCall(io::CreateOutputDirectory(comm, context.output_dir));
  PetscCall(StageEnd(Stage::kSetup));
  if (scene == kShellScene) {
    PetscCall(RunShellScene(comm, context, materials));
  } else {
    PetscCall(RunFluidScene(comm, scene, context, materials));
  }
  PetscFunctionReturn(0);
}

}  // namespace undex
