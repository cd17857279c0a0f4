// The standalone structural scene; see shell_scene.hpp.
#include "app/shell_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "app/run_loop.hpp"
#include "app/sph_shell_model.hpp"
#include "core/options.hpp"
#include "core/stages.hpp"
#include "fem/shell_output.hpp"
#include "fem/shell_solver.hpp"
#include "io/json.hpp"
#include "sph_shell/shell_particle_output.hpp"
#include "sph_shell/sph_shell_solver.hpp"

namespace undex {

namespace {

// -cpl_structure in the shell scene: which solver runs the structure (fem or sph).
PetscErrorCode ReadShellSolverChoice(MPI_Comm comm, bool* sph) {
  static const char* const kNames[] = {"fem", "sph"};
  PetscInt choice = 0;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "cpl_", "Structure model", nullptr);
  PetscCall(PetscOptionsEList("-structure",
                              "The shell solver: the FEM shell (-fem_*) or the SPH shell "
                              "(-sph_shell_*), both reading the structure's -shell_* options",
                              nullptr, kNames, 2, kNames[0], &choice, nullptr));
  PetscOptionsEnd();
  *sph = choice == 1;
  // (a case file may hold both solvers' numerics: the unused ones' error says why)
  if (*sph)
    ExplainUnusedOptions("fem_", "the FEM shell's options are not read with -cpl_structure sph");
  else
    ExplainUnusedOptions("sph_shell_",
                         "the SPH shell's options are not read with -cpl_structure fem");
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode ShellSceneOptionsHelp(MPI_Comm comm) {
  fem::ShellSettings settings;
  sph_shell::ShellNumerics numerics;
  PetscFunctionBeginUser;
  PetscCall(fem::ReadShellSettings(comm, &settings));
  PetscCall(ReadSphShellNumerics(comm, settings, &numerics));
  PetscFunctionReturn(0);
}

namespace {

// What a structure run alone answers the run loop the same way whichever shell it steps: no
// particles (its state is its solver's checkpoint group), nothing to start, 5 ms by default.
class StructureAloneRun : public SceneRun {
 public:
  double default_end_time() const override { return 5e-3; }
  PetscErrorCode Start() override { return 0; }
  PetscErrorCode Restore(sph::Particles particles, const io::CheckpointState& state) override {
    (void)particles, (void)state;  // the solver's state is its checkpoint group
    return 0;
  }
  void CheckpointState(io::CheckpointState* state) const override { (void)state; }
  const sph::Particles& checkpoint_particles() const override { return no_particles_; }
  const sph::Particles* frame_particles() const override { return nullptr; }

 private:
  sph::Particles no_particles_;
};

// The shell alone as the run loop steps it: an explicit analysis step by step, a static or an
// implicit one solved to the end time in one step.
class ShellRun : public StructureAloneRun {
 public:
  explicit ShellRun(MPI_Comm comm) : comm_(comm) {}

  PetscErrorCode Setup(const RunContext& context, materials::MaterialLibrary* materials) {
    PetscFunctionBeginUser;
    PetscCall(fem::ReadShellSettings(comm_, &settings_, materials));
    PetscCall(solver_.Setup(comm_, settings_));
    PetscCheck(
        explicit_analysis() || (context.restart_dir.empty() && context.checkpoint_interval <= 0.0),
        comm_, PETSC_ERR_USER_INPUT,
        "-checkpoint_interval / -restart: the shell scene checkpoints -fem_analysis "
        "explicit runs only");
    PetscFunctionReturn(0);
  }

  bool WriteCheckpointGroups(hid_t file) const override {
    bool good = false;
    return solver_.WriteCheckpoint(file, &good) == 0 && good;
  }
  PetscErrorCode ReadCheckpointGroups(hid_t file, const std::string& path) override {
    return solver_.ReadCheckpoint(file, path);
  }
  bool checkpoints() const override { return explicit_analysis(); }

  void SetFieldGrids(io::FieldWriter* fields) override {
    fields->SetCompanionGrid(fem::ShellFieldGrid(solver_, [this] { return solver_.time(); }));
    fields->OmitParticles();
  }

  double time() const override { return solver_.time(); }
  long step_count() const override { return static_cast<long>(solver_.steps()); }
  double last_dt() const override { return solver_.time_step(); }
  const char* count_name() const override { return "cells"; }
  long count() const override { return static_cast<long>(solver_.global_cells()); }

  PetscErrorCode Step(double target, double end_time, long max_steps) override {
    PetscFunctionBeginUser;
    PetscCall(StageBegin(Stage::kStructure));
    if (settings_.analysis == fem::ShellAnalysis::kStatic) {
      PetscCall(solver_.SolveStatic(end_time));
    } else if (settings_.analysis == fem::ShellAnalysis::kImplicit) {
      PetscCall(solver_.RunImplicit(end_time));
    } else {
      PetscCall(solver_.Run(target, static_cast<PetscInt>(max_steps), target >= end_time));
    }
    PetscCall(StageEnd(Stage::kStructure));
    PetscFunctionReturn(0);
  }

  PetscErrorCode Summarise(const std::string& dir, double end_time, io::Json* summary) override;

 private:
  bool explicit_analysis() const { return settings_.analysis == fem::ShellAnalysis::kExplicit; }

  MPI_Comm comm_;
  fem::ShellSettings settings_;
  fem::ShellSolver solver_;
};

PetscErrorCode ShellRun::Summarise(const std::string& dir, double end_time, io::Json* summary) {
  PetscFunctionBeginUser;
  (void)dir, (void)end_time;
  double peak = 0.0;
  for (const auto& displacement : solver_.monitor_displacements())
    peak = std::max(peak, std::fabs(displacement[2]));
  const auto& final_displacement = solver_.monitor_displacements().back();
  io::Json structure = io::Json::Object();
  structure.Set("model", "fem");
  PetscCall(fem::ShellFiguresJson(solver_, &structure));
  structure
      .Set("monitor_point",
           io::Json::ArrayOf({settings_.monitor_point[0], settings_.monitor_point[1],
                              settings_.monitor_point[2]}))
      .Set("centre_deflection_peak", peak)
      .Set("centre_deflection_final", final_displacement[2]);
  io::Json points = io::Json::Object();
  points.Set("monitor", io::Json::ArrayOf(
                            {final_displacement[0], final_displacement[1], final_displacement[2]}));
  std::vector<std::pair<std::string, std::array<double, 3>>> point_sets;
  PetscCall(solver_.PointDisplacements(&point_sets));
  for (const auto& [name, value] : point_sets)
    points.Set(name, io::Json::ArrayOf({value[0], value[1], value[2]}));
  structure.Set("point_displacements", points);
  std::vector<std::array<double, 4>> eroded;
  PetscCall(solver_.ErodedElements(&eroded));
  io::Json eroded_list = io::Json::Array();
  for (const auto& record : eroded)
    eroded_list.Push(io::Json::Object()
                         .Set("time", record[0])
                         .Set("centroid", io::Json::ArrayOf({record[1], record[2], record[3]})));
  structure.Set("eroded", eroded_list);
  summary->Set("budgets", io::Json::Object().Set("structure", fem::ShellEnergyJson(solver_)))
      .Set("figures", io::Json::Object().Set("structure", structure));
  double max_plastic_strain = 0.0;
  PetscCall(solver_.MaxPlasticStrain(&max_plastic_strain));
  PetscCall(PetscPrintf(comm_,
                        "shell: %ld steps to t = %g s, centre deflection peak %g m, final %g m, "
                        "max plastic strain %g\n",
                        static_cast<long>(solver_.steps()), solver_.time(), peak,
                        final_displacement[2], max_plastic_strain));
  PetscFunctionReturn(0);
}

// The SPH shell alone (-cpl_structure sph): explicit steps to each target.
class SphShellRun : public StructureAloneRun {
 public:
  explicit SphShellRun(MPI_Comm comm) : comm_(comm) {}

  PetscErrorCode Setup(materials::MaterialLibrary* materials) {
    PetscFunctionBeginUser;
    PetscCall(fem::ReadShellStructure(comm_, &settings_, materials));
    PetscCall(ReadSphShellNumerics(comm_, settings_, &numerics_));
    PetscCall(BuildSphShellModel(comm_, settings_, &model_));
    PetscCall(solver_.Setup(comm_, model_, numerics_));
    PetscFunctionReturn(0);
  }

  bool WriteCheckpointGroups(hid_t file) const override {
    bool good = false;
    return solver_.WriteCheckpoint(file, &good) == 0 && good;
  }
  PetscErrorCode ReadCheckpointGroups(hid_t file, const std::string& path) override {
    return solver_.ReadCheckpoint(file, path);
  }

  void SetFieldGrids(io::FieldWriter* fields) override {
    fields->SetCompanionGrid(
        sph_shell::ShellParticlesFieldGrid(solver_, [this] { return solver_.time(); }));
    fields->OmitParticles();
  }

  double time() const override { return solver_.time(); }
  long step_count() const override { return solver_.steps(); }
  double last_dt() const override { return solver_.time_step(); }
  const char* count_name() const override { return "shell particles"; }
  long count() const override { return solver_.global_particles(); }

  PetscErrorCode Step(double target, double end_time, long max_steps) override {
    PetscFunctionBeginUser;
    PetscCall(StageBegin(Stage::kStructure));
    PetscCall(solver_.Run(target, max_steps, target >= end_time));
    PetscCall(StageEnd(Stage::kStructure));
    PetscFunctionReturn(0);
  }

  PetscErrorCode Summarise(const std::string& dir, double end_time, io::Json* summary) override {
    PetscFunctionBeginUser;
    (void)dir, (void)end_time;
    double peak = 0.0;
    for (const auto& displacement : solver_.monitor_displacements())
      peak = std::max(peak, std::fabs(displacement[2]));
    const auto& final_displacement = solver_.monitor_displacements().back();
    io::Json structure = io::Json::Object();
    structure.Set("model", "sph");
    PetscCall(sph_shell::ShellParticlesFiguresJson(solver_, &structure));
    structure
        .Set("monitor_point",
             io::Json::ArrayOf({settings_.monitor_point[0], settings_.monitor_point[1],
                                settings_.monitor_point[2]}))
        .Set("centre_deflection_peak", peak)
        .Set("centre_deflection_final", final_displacement[2]);
    PetscCall(FractureFigures(&structure));
    summary
        ->Set("budgets",
              io::Json::Object().Set("structure", sph_shell::ShellParticlesEnergyJson(solver_)))
        .Set("figures", io::Json::Object().Set("structure", structure));
    double max_plastic_strain = 0.0, max_damage = 0.0;
    PetscCall(solver_.MaxPlasticStrainAndDamage(&max_plastic_strain, &max_damage));
    PetscCall(PetscPrintf(comm_,
                          "SPH shell: %ld steps to t = %g s, centre deflection peak %g m, final "
                          "%g m, max plastic strain %g\n",
                          solver_.steps(), solver_.time(), peak, final_displacement[2],
                          max_plastic_strain));
    PetscFunctionReturn(0);
  }

 private:
  // The fracture figures (docs/options/sph_shell.md): broken bonds, crack length, failed
  // particles, the hole (the failed particles' reference area, its equivalent radius), the petals
  // (the most runs of failed particles crossed by circles of 1.25, 1.5 and 2 hole radii about the
  // pressure centre) and where and when the first bonds broke.
  PetscErrorCode FractureFigures(io::Json* figures) const {
    PetscFunctionBeginUser;
    long broken = 0;
    double crack_length = 0.0;
    PetscCall(solver_.BrokenBonds(&broken, &crack_length));
    const long n = model_.n_particles();
    std::vector<int> failed;
    double hole_area = 0.0;
    long n_failed = 0;
    PetscCall(SphShellFailedParticles(solver_, model_, &failed, &n_failed, &hole_area));
    const double kPi = 3.14159265358979323846;
    const double hole_radius = std::sqrt(hole_area / kPi);
    // Petals: runs of failed particles (the nearest particle to each of 720 samples) on circles.
    int petals = 0;
    const double* centre = settings_.pressure_centre;
    if (n_failed > 0) {
      for (double factor : {1.25, 1.5, 2.0}) {
        const double radius = factor * hole_radius;
        std::vector<int> samples(720, 0);
        for (int a = 0; a < 720; ++a) {
          const double angle = 2.0 * kPi * a / 720.0;
          const double point[3] = {centre[0] + radius * std::cos(angle),
                                   centre[1] + radius * std::sin(angle), centre[2]};
          double best = INFINITY;
          for (long i = 0; i < n; ++i) {
            double d2 = 0.0;
            for (int d = 0; d < 2; ++d)
              d2 +=
                  (model_.position[3 * i + d] - point[d]) * (model_.position[3 * i + d] - point[d]);
            if (d2 < best) {
              best = d2;
              samples[a] = failed[i];
            }
          }
        }
        int runs = 0;
        for (int a = 0; a < 720; ++a) runs += samples[a] && !samples[(a + 719) % 720];
        if (runs < 720) petals = std::max(petals, runs >= 2 ? runs : 0);
      }
    }
    const double* where = solver_.first_break_position();
    figures->Set("broken_bonds", broken)
        .Set("crack_length", crack_length)
        .Set("failed_particles", n_failed)
        .Set("hole_area", hole_area)
        .Set("hole_radius_equivalent", hole_radius)
        .Set("petals", static_cast<long>(petals))
        .Set("first_break_time", solver_.first_break_time())
        .Set("first_break_position", io::Json::ArrayOf({where[0], where[1], where[2]}));
    PetscFunctionReturn(0);
  }

  MPI_Comm comm_;
  fem::ShellSettings settings_;
  sph_shell::ShellNumerics numerics_;
  sph_shell::ShellModel model_;
  sph_shell::SphShellSolver solver_;
};

}  // namespace

PetscErrorCode RunShellScene(MPI_Comm comm, const RunContext& context,
                             materials::MaterialLibrary& materials) {
  const double wall_start = MPI_Wtime();  // (the whole scene, as the fluid scenes' wall_time_s)
  bool sph = false;
  PetscFunctionBeginUser;
  PetscCall(ReadShellSolverChoice(comm, &sph));
  if (sph) {
    SphShellRun run(comm);
    PetscCall(StageBegin(Stage::kSetup));
    PetscCall(run.Setup(&materials));
    PetscCall(StageEnd(Stage::kSetup));
    PetscCall(RunScene(comm, "shell", context, &run, wall_start));
    PetscFunctionReturn(0);
  }
  ShellRun run(comm);
  PetscCall(StageBegin(Stage::kSetup));
  PetscCall(run.Setup(context, &materials));
  PetscCall(StageEnd(Stage::kSetup));
  PetscCall(RunScene(comm, "shell", context, &run, wall_start));
  PetscFunctionReturn(0);
}

}  // namespace undex
