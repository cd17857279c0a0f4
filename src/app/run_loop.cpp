// The run loop of every scene; see run_loop.hpp.
#include "app/run_loop.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "app/progress.hpp"
#include "core/options.hpp"
#include "core/stages.hpp"

namespace undex {
namespace {

// The schedule a restart must continue exactly (the first values of every checkpoint).
struct Schedule {
  double next_output_time = 0.0;
  double next_checkpoint_time = std::numeric_limits<double>::infinity();
  long checkpoints_written = 0;
};

// The most fields.h5 frames and checkpoints a run's intervals may ask for.
constexpr double kMaxFrames = 1e5;
constexpr double kMaxCheckpoints = 1e6;

const char* const kScheduleNames[] = {"next_output_time", "next_checkpoint_time",
                                      "checkpoints_written"};

PetscErrorCode ReadKillAfterCheckpoint(MPI_Comm comm, PetscInt* kill_after_checkpoint) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Testing aids", nullptr);
  PetscCall(PetscOptionsInt("-undex_kill_after_checkpoint",
                            "Testing aid: kill the process (SIGKILL) right after writing the N-th "
                            "checkpoint, to test restarts (-1: never)",
                            nullptr, *kill_after_checkpoint, kill_after_checkpoint, nullptr));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

PetscErrorCode WriteRunCheckpoint(MPI_Comm comm, const std::string& dir, SceneRun& run,
                                  const Schedule& schedule) {
  io::CheckpointState state;
  PetscFunctionBeginUser;
  run.PrepareOutput();
  state.time = run.time();
  state.step = run.step_count();
  state.values = {{kScheduleNames[0], schedule.next_output_time},
                  {kScheduleNames[1], schedule.next_checkpoint_time},
                  {kScheduleNames[2], static_cast<double>(schedule.checkpoints_written)}};
  run.CheckpointState(&state);
  PetscCall(io::WriteCheckpoint(comm, dir, run.checkpoint_particles(), state,
                                [&run](hid_t file) { return run.WriteCheckpointGroups(file); }));
  PetscFunctionReturn(0);
}

PetscErrorCode RestoreSchedule(MPI_Comm comm, const std::string& dir,
                               const io::CheckpointState& state, Schedule* schedule) {
  PetscFunctionBeginUser;
  double values[3];
  for (int i = 0; i < 3; ++i) {
    const auto found = std::find_if(
        state.values.begin(), state.values.end(),
        [i](const std::pair<std::string, double>& v) { return v.first == kScheduleNames[i]; });
    PetscCheck(found != state.values.end(), comm, PETSC_ERR_FILE_UNEXPECTED,
               "-restart %s: checkpoint.h5 lacks the run value %s (not written by this program?)",
               dir.c_str(), kScheduleNames[i]);
    values[i] = found->second;
  }
  schedule->next_output_time = values[0];
  schedule->next_checkpoint_time = values[1];
  schedule->checkpoints_written = static_cast<long>(values[2]);
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunLoopOptionsHelp(MPI_Comm comm) {
  PetscInt kill_after_checkpoint = -1;
  PetscFunctionBeginUser;
  PetscCall(ReadKillAfterCheckpoint(comm, &kill_after_checkpoint));
  PetscFunctionReturn(0);
}

PetscErrorCode RunScene(MPI_Comm comm, const std::string& scene_name, const RunContext& context,
                        SceneRun* run, double wall_start) {
  PetscInt kill_after_checkpoint = -1;
  const bool restarting = !context.restart_dir.empty();
  Schedule schedule;
  PetscFunctionBeginUser;
  PetscCall(StageBegin(Stage::kSetup));
  PetscCall(ReadKillAfterCheckpoint(comm, &kill_after_checkpoint));
  PetscCall(CheckAllOptionsUsed(comm));
  const double end_time = context.end_time > 0 ? context.end_time : run->default_end_time();
  const double output_interval =
      context.output_interval > 0 ? context.output_interval : end_time / 20.0;
  // Frames and checkpoints counted before the run: an interval far below the end time would
  // write without end (and t + interval == t never advances the schedule).
  PetscCheck(end_time / output_interval <= kMaxFrames, comm, PETSC_ERR_USER_INPUT,
             "-output_interval = %g is not allowed: %g frames to the end time %g s, more than %.0f",
             output_interval, end_time / output_interval, end_time, kMaxFrames);
  PetscCheck(
      context.checkpoint_interval <= 0 || end_time / context.checkpoint_interval <= kMaxCheckpoints,
      comm, PETSC_ERR_USER_INPUT,
      "-checkpoint_interval = %g is not allowed: %g checkpoints to the end time %g s, more "
      "than %.0f",
      context.checkpoint_interval, end_time / context.checkpoint_interval, end_time,
      kMaxCheckpoints);
  if (restarting) {
    // The option named where the directory has no checkpoint (the reader names only the file).
    PetscMPIInt rank = 0;
    PetscCallMPI(MPI_Comm_rank(comm, &rank));
    const std::string path = io::CheckpointPath(context.restart_dir);
    int readable = rank == 0 ? access(path.c_str(), R_OK) == 0 : 0;
    PetscCallMPI(MPI_Bcast(&readable, 1, MPI_INT, 0, comm));
    PetscCheck(readable, comm, PETSC_ERR_FILE_OPEN,
               "-restart %s: cannot read checkpoint %s: no such file", context.restart_dir.c_str(),
               path.c_str());
    sph::Particles particles;
    io::CheckpointState state;
    PetscCall(io::ReadCheckpoint(comm, context.restart_dir, &particles, &state, nullptr,
                                 [run](hid_t file, const std::string& path) {
                                   return run->ReadCheckpointGroups(file, path);
                                 }));
    PetscCall(RestoreSchedule(comm, context.restart_dir, state, &schedule));
    PetscCall(run->Restore(std::move(particles), state));
  } else {
    PetscCall(run->Start());
    schedule.next_checkpoint_time = context.checkpoint_interval > 0
                                        ? context.checkpoint_interval
                                        : std::numeric_limits<double>::infinity();
  }
  PetscCall(StageEnd(Stage::kSetup));

  PetscCall(StageBegin(Stage::kOutput));
  io::FieldWriter fields;
  run->SetFieldGrids(&fields);
  const double restart_time = restarting ? run->time() : 0.0;
  PetscCall(fields.Open(comm, context.output_dir, restarting, restart_time));
  PetscCall(run->OpenOutputs(context.output_dir, restarting, restart_time));
  if (!restarting) {
    run->PrepareOutput();
    PetscCall(fields.WriteFrame(run->frame_particles(), run->time(), run->step_count()));
    schedule.next_output_time = output_interval;
  }
  PetscCall(StageEnd(Stage::kOutput));

  PetscCall(PetscPrintf(comm, "undex: %s scene '%s', %ld %s, end time %g s%s\n",
                        context.case_name.c_str(), scene_name.c_str(), run->count(),
                        run->count_name(), end_time, restarting ? " (restarted)" : ""));
  ProgressReporter reporter(comm, run->time(), end_time, context.progress_interval,
                            run->count_name());
  const double time_tolerance = 1e-12 * end_time;
  bool frame_is_current = !restarting;
  while (run->time() < end_time - time_tolerance &&
         (context.max_steps < 0 || run->step_count() < context.max_steps)) {
    const double target =
        std::min({end_time, schedule.next_output_time, schedule.next_checkpoint_time});
    PetscCall(run->Step(target, end_time,
                        context.max_steps < 0 ? -1 : context.max_steps - run->step_count()));
    frame_is_current = false;
    PetscCall(StageBegin(Stage::kOutput));
    const double time = run->time();
    if (time >= schedule.next_output_time - time_tolerance || time >= end_time - time_tolerance) {
      run->PrepareOutput();
      PetscCall(fields.WriteFrame(run->frame_particles(), time, run->step_count()));
      frame_is_current = true;
      while (schedule.next_output_time <= time + time_tolerance)
        schedule.next_output_time += output_interval;
    }
    if (time >= schedule.next_checkpoint_time - time_tolerance) {
      while (schedule.next_checkpoint_time <= time + time_tolerance)
        schedule.next_checkpoint_time += context.checkpoint_interval;
      ++schedule.checkpoints_written;
      PetscCall(WriteRunCheckpoint(comm, context.output_dir, *run, schedule));
      run->AfterCheckpoint();
      if (schedule.checkpoints_written == kill_after_checkpoint) std::raise(SIGKILL);
    }
    PetscCall(StageEnd(Stage::kOutput));
    PetscCall(reporter.Report(run->step_count(), time, run->last_dt(), run->count()));
  }
  PetscCall(reporter.Report(run->step_count(), run->time(), run->last_dt(), run->count(), true));

  PetscCall(StageBegin(Stage::kOutput));
  if (!frame_is_current) {
    run->PrepareOutput();
    PetscCall(fields.WriteFrame(run->frame_particles(), run->time(), run->step_count()));
  }
  if (run->checkpoints()) PetscCall(WriteRunCheckpoint(comm, context.output_dir, *run, schedule));
  PetscCall(StageEnd(Stage::kOutput));

  // summary.json: the run keys, then the scene's (its figures are computed before the wall time
  // is taken, as they were part of every run's cost).
  io::Json scene_keys = io::Json::Object();
  PetscCall(run->Summarise(context.output_dir, end_time, &scene_keys));
  int n_ranks = 1;
  char* options_text = nullptr;
  PetscCallMPI(MPI_Comm_size(comm, &n_ranks));
  PetscCall(PetscOptionsGetAll(nullptr, &options_text));
  const std::string options_used = options_text ? options_text : "";
  PetscCall(PetscFree(options_text));
  io::Json timings = io::Json::Object();
  std::vector<std::pair<std::string, double>> stage_seconds;
  PetscCall(StageSecondsByName(comm, &stage_seconds));
  for (const auto& [name, seconds] : stage_seconds) timings.Set(name, seconds);
  const double wall = MPI_Wtime() - wall_start;
  io::Json summary = io::Json::Object();
  summary.Set("case", context.case_name)
      .Set("scene", scene_name)
      .Set("options", options_used)
      .Set("n_ranks", n_ranks)
      .Set("steps", run->step_count())
      .Set("final_time", run->time())
      .Set("end_time", end_time)
      .Set("restarted_from",
           context.restart_dir.empty() ? io::Json() : io::Json(context.restart_dir))
      .Set("wall_time_s", wall)
      .Set("timings_s", timings);
  summary.Merge(scene_keys);
  PetscCall(io::WriteJsonFile(comm, context.output_dir + "/summary.json", summary));
  PetscCall(PetscPrintf(comm, "undex: %ld steps to t = %g s in %.1f s wall; results in %s/\n",
                        run->step_count(), run->time(), wall, context.output_dir.c_str()));
  PetscFunctionReturn(0);
}

}  // namespace undex
