// The fluid run loop; see fluid_run.hpp.
#include "app/fluid_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "analytic/cole.hpp"
#include "app/riemann_figures.hpp"
#include "app/run_loop.hpp"
#include "app/scene_structure.hpp"
#include "app/scenes/fluid_scene.hpp"
#include "core/options.hpp"
#include "core/stages.hpp"
#include "fem/shell_output.hpp"
#include "io/checkpoint.hpp"
#include "io/field_output.hpp"
#include "io/json.hpp"
#include "io/probes_csv.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/probes.hpp"
#include "sph/shock_figures.hpp"

namespace undex {
namespace {

// Figures of the probes over the whole run (peaks survive restarts through the checkpoint; the
// shock figures are computed at the end from probes.csv, which holds the whole history).
struct ProbeFigures {
  std::vector<double> peak_pressure, time_of_peak;
  std::vector<sph::ShockFigures> shock;  // Cole's figures, filled by ComputeProbeShockFigures
  std::vector<double> ambient_pressure;  // each probe's first sample (t = 0)
  void Resize(std::size_t n) {
    peak_pressure.assign(n, -std::numeric_limits<double>::infinity());
    time_of_peak.assign(n, 0.0);
  }
  void Record(double time, const std::vector<sph::ProbeSample>& samples) {
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (samples[k].pressure > peak_pressure[k]) {
        peak_pressure[k] = samples[k].pressure;
        time_of_peak[k] = time;
      }
    }
  }
};

// The history a restart must continue exactly (the schedule is the run loop's).
struct RunProgress {
  long initial_particles = 0;
  sph::Budget initial_budget;
  ProbeFigures probes;
};

// Each probe's overpressure peak and decay constant beside Cole's law for the scene's charge
// (FluidScene::cole), as summary.json's figures.cole list; printed on rank 0. Collective.
PetscErrorCode ColeComparison(MPI_Comm comm, const FluidScene::ColeReference& cole, int dim,
                              const sph::ProbeSet& probes, const ProbeFigures& figures,
                              io::Json* list) {
  PetscFunctionBeginUser;
  *list = io::Json::Array();
  for (std::size_t k = 0; k < probes.size(); ++k) {
    const sph::ProbePoint& point = probes.points()[k];
    double distance2 = 0.0;
    for (int axis = 0; axis < dim; ++axis) {
      distance2 += (point[axis] - cole.center[axis]) * (point[axis] - cole.center[axis]);
    }
    const double distance = std::sqrt(distance2);
    const double ambient = k < figures.ambient_pressure.size() ? figures.ambient_pressure[k] : 0.0;
    const double peak = figures.peak_pressure[k] - ambient;
    const bool arrived = k < figures.shock.size() && figures.shock[k].arrived;
    const bool decayed = k < figures.shock.size() && figures.shock[k].decayed;
    const double theta = decayed ? figures.shock[k].decay_time : 0.0;
    const double cole_peak = analytic::ColePeakPressure(cole.charge_mass, distance);
    const double cole_theta = analytic::ColeDecayTime(cole.charge_mass, distance);
    list->Push(io::Json::Object()
                   .Set("probe", static_cast<long>(k))
                   .Set("distance", distance)
                   .Set("charge_radii", distance / cole.charge_radius)
                   .Set("peak_overpressure", peak)
                   .Set("cole_peak_pressure", cole_peak)
                   .Set("peak_error", arrived ? io::Json(peak / cole_peak - 1.0) : io::Json())
                   .Set("decay_time", decayed ? io::Json(theta) : io::Json())
                   .Set("cole_decay_time", cole_theta)
                   .Set("decay_error", decayed ? io::Json(theta / cole_theta - 1.0) : io::Json()));
    char ours_peak[64] = "not arrived yet", ours_theta[64] = "not decayed yet";
    if (arrived) {
      std::snprintf(ours_peak, sizeof(ours_peak), "%+.1f%%", 100.0 * (peak / cole_peak - 1.0));
    }
    if (decayed) {
      std::snprintf(ours_theta, sizeof(ours_theta), "%+.1f%%", 100.0 * (theta / cole_theta - 1.0));
    }
    PetscCall(PetscPrintf(comm,
                          "  Cole (TNT, W = %g kg, R = %.4g m = %.2f charge radii): P_m %.4e Pa, "
                          "ours %s; theta %.3e s, ours %s\n",
                          cole.charge_mass, distance, distance / cole.charge_radius, cole_peak,
                          ours_peak, cole_theta, ours_theta));
  }
  PetscFunctionReturn(0);
}

io::Json BudgetJson(const sph::Budget& budget) {
  return io::Json::Object()
      .Set("mass", budget.mass)
      .Set("momentum", std::vector<double>(budget.momentum.begin(), budget.momentum.end()))
      .Set("kinetic_energy", budget.kinetic_energy)
      .Set("internal_energy", budget.internal_energy)
      .Set("total_energy", budget.total_energy());
}

std::vector<std::pair<std::string, double>> ProgressValues(const RunProgress& progress) {
  std::vector<std::pair<std::string, double>> values = {
      {"initial_particles", static_cast<double>(progress.initial_particles)},
      {"initial_mass", progress.initial_budget.mass},
      {"initial_momentum_x", progress.initial_budget.momentum[0]},
      {"initial_momentum_y", progress.initial_budget.momentum[1]},
      {"initial_momentum_z", progress.initial_budget.momentum[2]},
      {"initial_kinetic_energy", progress.initial_budget.kinetic_energy},
      {"initial_internal_energy", progress.initial_budget.internal_energy}};
  for (std::size_t k = 0; k < progress.probes.peak_pressure.size(); ++k) {
    values.emplace_back("probe_" + std::to_string(k) + "_peak_pressure",
                        progress.probes.peak_pressure[k]);
    values.emplace_back("probe_" + std::to_string(k) + "_time_of_peak",
                        progress.probes.time_of_peak[k]);
  }
  return values;
}

PetscErrorCode RestoreProgress(MPI_Comm comm, const std::string& dir,
                               const std::vector<std::pair<std::string, double>>& values,
                               RunProgress* progress) {
  PetscFunctionBeginUser;
  auto find = [&](const std::string& name, double* value) -> bool {
    for (const auto& [key, stored] : values) {
      if (key == name) {
        *value = stored;
        return true;
      }
    }
    return false;
  };
  double number = 0.0;
  const char* required[] = {"initial_particles", "initial_mass"};
  for (const char* name : required) {
    PetscCheck(find(name, &number), comm, PETSC_ERR_FILE_UNEXPECTED,
               "-restart %s: checkpoint.h5 lacks the run value %s (not written by this driver?)",
               dir.c_str(), name);
  }
  find("initial_particles", &number);
  progress->initial_particles = static_cast<long>(number);
  find("initial_mass", &progress->initial_budget.mass);
  find("initial_momentum_x", &progress->initial_budget.momentum[0]);
  find("initial_momentum_y", &progress->initial_budget.momentum[1]);
  find("initial_momentum_z", &progress->initial_budget.momentum[2]);
  find("initial_kinetic_energy", &progress->initial_budget.kinetic_energy);
  find("initial_internal_energy", &progress->initial_budget.internal_energy);
  for (std::size_t k = 0; k < progress->probes.peak_pressure.size(); ++k) {
    find("probe_" + std::to_string(k) + "_peak_pressure", &progress->probes.peak_pressure[k]);
    find("probe_" + std::to_string(k) + "_time_of_peak", &progress->probes.time_of_peak[k]);
  }
  PetscFunctionReturn(0);
}

// Cole's figures (arrival, P_m, theta, impulse to 5 theta) of every probe from DIR/probes.csv,
// the whole history of the run including the part before a restart: rank 0 reads it, the
// figures are broadcast. The ambient pressure is each probe's first sample. Collective.
PetscErrorCode ComputeProbeShockFigures(MPI_Comm comm, const std::string& path,
                                        std::size_t n_probes, ProbeFigures* figures) {
  constexpr int kValues = 10;
  std::vector<double> packed(kValues * n_probes, 0.0);
  int rank = 0, read_ok = 1;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) {
    std::ifstream file(path);
    std::string line;
    std::vector<double> time;
    std::vector<std::vector<double>> pressure(n_probes);
    if (!file || !std::getline(file, line)) read_ok = 0;  // the header
    while (read_ok && std::getline(file, line)) {
      const char* cursor = line.c_str();
      char* end = nullptr;
      std::vector<double> row;
      while (*cursor) {
        row.push_back(std::strtod(cursor, &end));
        if (end == cursor) break;
        cursor = *end == ',' ? end + 1 : end;
      }
      if (row.size() != 1 + 2 * n_probes) continue;  // a torn last line
      time.push_back(row[0]);
      for (std::size_t k = 0; k < n_probes; ++k) pressure[k].push_back(row[1 + 2 * k]);
    }
    for (std::size_t k = 0; k < n_probes && read_ok && !time.empty(); ++k) {
      const double ambient = pressure[k].front();
      const sph::ShockFigures f =
          sph::ComputeShockFigures(time.data(), pressure[k].data(), time.size(), ambient);
      const double values[kValues] = {
          f.arrived ? 1.0 : 0.0,          f.arrival_time, f.peak_pressure, f.time_of_peak,
          f.decayed ? 1.0 : 0.0,          f.decay_time,   f.impulse,       f.impulse_end_time,
          f.impulse_complete ? 1.0 : 0.0, ambient};
      std::copy(values, values + kValues, packed.begin() + kValues * k);
    }
  }
  PetscCallMPI(MPI_Bcast(&read_ok, 1, MPI_INT, 0, comm));
  PetscCheck(read_ok, comm, PETSC_ERR_FILE_READ, "cannot read back %s for the probe figures",
             path.c_str());
  PetscCallMPI(MPI_Bcast(packed.data(), static_cast<int>(packed.size()), MPI_DOUBLE, 0, comm));
  figures->shock.assign(n_probes, sph::ShockFigures{});
  figures->ambient_pressure.assign(n_probes, 0.0);
  for (std::size_t k = 0; k < n_probes; ++k) {
    const double* v = packed.data() + kValues * k;
    sph::ShockFigures& f = figures->shock[k];
    f.arrived = v[0] != 0.0, f.arrival_time = v[1], f.peak_pressure = v[2];
    f.time_of_peak = v[3], f.decayed = v[4] != 0.0, f.decay_time = v[5], f.impulse = v[6];
    f.impulse_end_time = v[7], f.impulse_complete = v[8] != 0.0;
    figures->ambient_pressure[k] = v[9];
  }
  PetscFunctionReturn(0);
}

// A fluid scene (with its structure, where it has one) as the run loop steps it.
class FluidRun : public SceneRun {
 public:
  FluidRun(MPI_Comm comm, materials::MaterialLibrary& materials)
      : comm_(comm), materials_(materials) {}

  // Builds the scene and reads every option of the solver, the probes and the structure.
  PetscErrorCode Setup(const std::string& scene_name) {
    PetscFunctionBeginUser;
    PetscCall(CreateFluidScene(comm_, scene_name, materials_, &scene_));
    PetscCall(solver_.SetFromOptions(comm_));
    PetscCall(probes_.SetFromOptions(comm_));
    if (scene_.structure) {
      structure_ = std::make_unique<SceneStructure>();
      PetscCall(structure_->Setup(comm_, &scene_, solver_, &materials_));
      if (structure_->wetted_on_both_sides()) solver_.SetWallsWettedOnBothSides();
      solver_.SetWallPairsAlongNormal(structure_->wall_pairs_along_normal());
    }
    progress_.probes.Resize(probes_.size());
    PetscFunctionReturn(0);
  }

  double default_end_time() const override { return scene_.end_time; }

  PetscErrorCode Start() override {
    PetscFunctionBeginUser;
    PetscCall(solver_.Setup(&materials_, scene_.domain, std::move(scene_.particles)));
    if (structure_) PetscCall(structure_->Attach(&solver_));
    PetscCall(solver_.ComputeBudget(&progress_.initial_budget));
    progress_.initial_particles = solver_.n_global_particles();
    PetscFunctionReturn(0);
  }

  PetscErrorCode Restore(sph::Particles particles, const io::CheckpointState& state) override {
    PetscFunctionBeginUser;
    PetscCall(RestoreProgress(comm_, restart_dir_, state.values, &progress_));
    PetscCall(
        solver_.Restore(&materials_, scene_.domain, state.solver_state, std::move(particles)));
    if (structure_) PetscCall(structure_->Attach(&solver_, true));
    PetscFunctionReturn(0);
  }

  bool WriteCheckpointGroups(hid_t file) const override {
    return !structure_ || structure_->WriteCheckpoint(file);
  }
  PetscErrorCode ReadCheckpointGroups(hid_t file, const std::string& path) override {
    return structure_ ? structure_->ReadCheckpoint(file, path) : 0;
  }
  void CheckpointState(io::CheckpointState* state) const override {
    state->solver_state = solver_.SaveState();
    for (auto& value : ProgressValues(progress_)) state->values.push_back(std::move(value));
  }
  const sph::Particles& checkpoint_particles() const override { return solver_.particles(); }
  void AfterCheckpoint() override {
    solver_.ForceRebuild();
    if (structure_) structure_->AfterCheckpoint();
  }

  void SetFieldGrids(io::FieldWriter* fields) override {
    // The shell mesh in the same frames of fields.h5 (/shell/frame_N) and fields.xmf.
    if (structure_)
      fields->SetCompanionGrid(structure_->FieldGrid([this] { return solver_.time(); }));
  }
  const sph::Particles* frame_particles() const override { return &solver_.particles(); }
  void PrepareOutput() override {
    if (solver_.has_interface()) solver_.UpdateInterfaceOutputFields();
  }

  PetscErrorCode OpenOutputs(const std::string& dir, bool restarting,
                             double restart_time) override {
    PetscFunctionBeginUser;
    if (probes_.empty()) PetscFunctionReturn(0);
    PetscCall(probe_csv_.Open(comm_, dir, probes_.size(), restarting, restart_time));
    if (!restarting) PetscCall(SampleProbes());
    PetscFunctionReturn(0);
  }

  double time() const override { return solver_.time(); }
  long step_count() const override { return solver_.step_count(); }
  double last_dt() const override { return solver_.last_dt(); }
  const char* count_name() const override { return "particles"; }
  long count() const override { return solver_.n_global_particles(); }

  PetscErrorCode Step(double target, double end_time, long max_steps) override {
    PetscFunctionBeginUser;
    (void)end_time, (void)max_steps;  // one step, landing on its target
    const double largest_step = structure_ ? structure_->MaxStep() : target - solver_.time();
    PetscCall(solver_.Step(std::min(target - solver_.time(), largest_step)));
    if (structure_) PetscCall(structure_->Record(solver_));
    PetscCall(StageBegin(Stage::kOutput));
    PetscCall(SampleProbes());
    PetscCall(StageEnd(Stage::kOutput));
    PetscFunctionReturn(0);
  }

  PetscErrorCode Summarise(const std::string& dir, double end_time, io::Json* summary) override;

  void set_restart_dir(const std::string& dir) { restart_dir_ = dir; }

 private:
  PetscErrorCode SampleProbes() {
    PetscFunctionBeginUser;
    if (probes_.empty()) PetscFunctionReturn(0);
    PrepareOutput();  // (the probes read the interface particles' density too)
    PetscCall(probes_.Sample(comm_, solver_.particles(), solver_.kernel(), &samples_));
    PetscCall(probe_csv_.WriteRow(solver_.time(), samples_));
    progress_.probes.Record(solver_.time(), samples_);
    PetscFunctionReturn(0);
  }

  MPI_Comm comm_;
  materials::MaterialLibrary& materials_;
  std::string restart_dir_;
  FluidScene scene_;
  sph::FluidSolver solver_;
  sph::ProbeSet probes_;
  io::ProbeCsvWriter probe_csv_;
  std::vector<sph::ProbeSample> samples_;
  RunProgress progress_;
  std::unique_ptr<SceneStructure> structure_;
};

PetscErrorCode FluidRun::Summarise(const std::string& dir, double end_time, io::Json* summary) {
  PetscFunctionBeginUser;
  (void)end_time;
  PetscCall(StageBegin(Stage::kOutput));
  if (!probes_.empty()) {
    PetscCall(probe_csv_.Close());
    PetscCall(
        ComputeProbeShockFigures(comm_, probe_csv_.path(), probes_.size(), &progress_.probes));
  }
  PetscCall(StageEnd(Stage::kOutput));
  io::Json figures = io::Json::Object();
  if (scene_.riemann) {
    double l1_error = 0.0;
    PetscCall(RiemannFigures(comm_, *scene_.riemann, solver_.particles(), solver_.time(), dir,
                             &figures, &l1_error));
    PetscCall(PetscPrintf(comm_, "L1 density error against the exact Riemann solution: %.4e\n",
                          l1_error));
  }
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const sph::ProbePoint& point = probes_.points()[k];
    PetscCall(PetscPrintf(comm_, "probe %zu at (%g, %g, %g): peak pressure %.4e Pa at t = %.4e s\n",
                          k, point[0], point[1], point[2], progress_.probes.peak_pressure[k],
                          progress_.probes.time_of_peak[k]));
  }
  if (scene_.cole && !probes_.empty()) {
    io::Json cole;
    PetscCall(ColeComparison(comm_, *scene_.cole, solver_.particles().dim, probes_,
                             progress_.probes, &cole));
    figures.Set("cole", cole);
  }
  std::vector<std::pair<std::string, io::Json>> extra_budgets;
  if (structure_) PetscCall(structure_->Summarise(solver_, scene_, dir, &figures, &extra_budgets));

  sph::Budget final_budget;
  PetscCall(solver_.ComputeBudget(&final_budget));
  const sph::Budget& lost = solver_.lost_budget();
  const sph::Budget& initial = progress_.initial_budget;
  const double energy_scale = std::max(std::abs(initial.total_energy()), 1e-300);
  const double accounted_energy = final_budget.total_energy() + lost.total_energy();
  const double accounted_mass = final_budget.mass + lost.mass;
  io::Json probe_list = io::Json::Array();
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const sph::ProbePoint& point = probes_.points()[k];
    io::Json entry = io::Json::Object();
    entry.Set("position", io::Json::ArrayOf({point[0], point[1], point[2]}))
        .Set("peak_pressure", progress_.probes.peak_pressure[k])
        .Set("time_of_peak", progress_.probes.time_of_peak[k]);
    if (k < progress_.probes.shock.size()) {
      // Cole's figures; null where the shock has not arrived or not decayed to P_m/e.
      const sph::ShockFigures& f = progress_.probes.shock[k];
      entry.Set("ambient_pressure", progress_.probes.ambient_pressure[k])
          .Set("arrival_time", f.arrived ? io::Json(f.arrival_time) : io::Json())
          .Set("decay_time", f.decayed ? io::Json(f.decay_time) : io::Json())
          .Set("impulse", f.arrived ? io::Json(f.impulse) : io::Json())
          .Set("impulse_end_time", f.arrived ? io::Json(f.impulse_end_time) : io::Json())
          .Set("impulse_complete", f.impulse_complete);
    }
    probe_list.Push(entry);
  }
  io::Json budgets = io::Json::Object();
  budgets.Set("initial", BudgetJson(initial))
      .Set("final", BudgetJson(final_budget))
      .Set("lost_through_open_boundaries", BudgetJson(lost))
      .Set("mass_change_relative", (accounted_mass - initial.mass) / std::max(initial.mass, 1e-300))
      .Set("energy_change_relative", (accounted_energy - initial.total_energy()) / energy_scale);
  for (const auto& [name, value] : extra_budgets) budgets.Set(name, value);
  summary->Set("dimension", solver_.particles().dim)
      .Set("particles", io::Json::Object()
                            .Set("initial", progress_.initial_particles)
                            .Set("final", solver_.n_global_particles()))
      .Set("budgets", budgets)
      .Set("probes", probe_list)
      .Set("figures", figures);
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode FluidOptionsHelp(MPI_Comm comm, const materials::MaterialLibrary& materials) {
  PetscFunctionBeginUser;
  for (const std::string& name : FluidSceneNames()) {
    FluidScene scene;
    PetscCall(CreateFluidScene(comm, name, materials, &scene));
  }
  sph::FluidSolver solver;
  PetscCall(solver.SetFromOptions(comm));
  sph::ProbeSet probes;
  PetscCall(probes.SetFromOptions(comm));
  CouplingOptions coupling;
  PetscCall(ReadCouplingOptions(comm, &coupling));
  PetscFunctionReturn(0);
}

PetscErrorCode RunFluidScene(MPI_Comm comm, const std::string& scene_name,
                             const RunContext& context, materials::MaterialLibrary& materials) {
  const double wall_start = MPI_Wtime();
  FluidRun run(comm, materials);
  PetscFunctionBeginUser;
  PetscCall(StageBegin(Stage::kSetup));
  PetscCall(run.Setup(scene_name));
  run.set_restart_dir(context.restart_dir);
  PetscCall(StageEnd(Stage::kSetup));
  PetscCall(RunScene(comm, scene_name, context, &run, wall_start));
  PetscFunctionReturn(0);
}

}  // namespace undex
