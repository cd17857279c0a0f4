// Checkpoint/restart of the explicit shell solver: every piece of state the next step reads (state
// vectors, integration-point and element histories, energies, monitor history, eroded records,
// step, time) under group /shell of checkpoint.h5, bit for bit; see shell_solver.hpp.
#include <petscts.h>

#include <cstdint>
#include <type_traits>

#include "fem/shell_solver.hpp"
#include "io/hdf5_io.hpp"

namespace undex::fem {

namespace {

constexpr int kShellCheckpointVersion = 1;
constexpr int kPointDoubles = sizeof(materials::SolidPointState) / sizeof(double);
constexpr int kElementDoubles = sizeof(ShellElementState) / sizeof(double);
static_assert(std::is_trivially_copyable<materials::SolidPointState>::value &&
                  sizeof(materials::SolidPointState) == kPointDoubles * sizeof(double),
              "SolidPointState must be plain doubles to be checkpointed as rows");
static_assert(std::is_trivially_copyable<ShellElementState>::value &&
                  sizeof(ShellElementState) == kElementDoubles * sizeof(double),
              "ShellElementState must be plain doubles to be checkpointed as rows");

// This rank's first row and the global row count of `local` rows per rank. Collective.
void RowLayout(MPI_Comm comm, long local, hsize_t* offset, hsize_t* total) {
  long first = 0, sum = 0;
  int rank;
  MPI_Comm_rank(comm, &rank);
  MPI_Exscan(&local, &first, 1, MPI_LONG, MPI_SUM, comm);
  if (rank == 0) first = 0;
  MPI_Allreduce(&local, &sum, 1, MPI_LONG, MPI_SUM, comm);
  *offset = static_cast<hsize_t>(first);
  *total = static_cast<hsize_t>(sum);
}

}  // namespace

PetscErrorCode ShellSolver::WriteCheckpoint(hid_t file, bool* ok) const {
  PetscMPIInt rank, n_ranks;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  PetscCallMPI(MPI_Comm_size(comm_, &n_ranks));
  io::Hdf5Id group(H5Gcreate2(file, "shell", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  bool good = group.valid();
  const hid_t location = group.get();
  auto write_vector = [&](const char* name, Vec vector) -> PetscErrorCode {
    PetscInt start, size, global_size;
    const PetscScalar* array;
    PetscFunctionBeginUser;
    PetscCall(VecGetOwnershipRange(vector, &start, nullptr));
    PetscCall(VecGetLocalSize(vector, &size));
    PetscCall(VecGetSize(vector, &global_size));
    PetscCall(VecGetArrayRead(vector, &array));
    good = good && io::WriteRows(location, name, H5T_NATIVE_DOUBLE, array, size, 0, start,
                                 global_size) >= 0;
    PetscCall(VecRestoreArrayRead(vector, &array));
    PetscFunctionReturn(0);
  };
  PetscCall(write_vector("state", state_));
  PetscCall(write_vector("committed_position", committed_position_));
  PetscCall(write_vector("velocity_previous", velocity_previous_));
  PetscCall(write_vector("load_previous", load_previous_));
  PetscCall(write_vector("external_force", external_force_));
  // The configuration the last forces were evaluated at (local, with ghosts): its owned part.
  Vec force_position;
  PetscCall(DMGetGlobalVector(dm_, &force_position));
  PetscCall(DMLocalToGlobal(dm_, local_committed_, INSERT_VALUES, force_position));
  PetscCall(write_vector("force_position", force_position));
  PetscCall(DMRestoreGlobalVector(dm_, &force_position));

  // Per cell: both point and element buffers (an eroded cell keeps whatever its buffers held),
  // the work done on it and its eroded flag.
  hsize_t cell_offset, cell_total;
  RowLayout(comm_, n_cells_, &cell_offset, &cell_total);
  const hsize_t point_columns = kPointDoubles * settings_.n_thickness_points;
  good = good && io::WriteRows(location, "points", H5T_NATIVE_DOUBLE, points_.data(), n_cells_,
                               point_columns, cell_offset, cell_total) >= 0;
  good = good && io::WriteRows(location, "points_trial", H5T_NATIVE_DOUBLE, points_trial_.data(),
                               n_cells_, point_columns, cell_offset, cell_total) >= 0;
  good = good && io::WriteRows(location, "elements", H5T_NATIVE_DOUBLE, elements_.data(), n_cells_,
                               kElementDoubles, cell_offset, cell_total) >= 0;
  good =
      good && io::WriteRows(location, "elements_trial", H5T_NATIVE_DOUBLE, elements_trial_.data(),
                            n_cells_, kElementDoubles, cell_offset, cell_total) >= 0;
  good = good && io::WriteRows(location, "cell_work", H5T_NATIVE_DOUBLE, cell_work_.data(),
                               n_cells_, 0, cell_offset, cell_total) >= 0;
  std::vector<double> eroded(eroded_.begin(), eroded_.end());
  good = good && io::WriteRows(location, "eroded", H5T_NATIVE_DOUBLE, eroded.data(), n_cells_, 0,
                               cell_offset, cell_total) >= 0;
  // Eroded-element records of each rank, with the per-rank counts.
  hsize_t record_offset, record_total;
  RowLayout(comm_, static_cast<long>(local_eroded_.size()), &record_offset, &record_total);
  good = good && io::WriteRows(location, "eroded_records", H5T_NATIVE_DOUBLE, local_eroded_.data(),
                               local_eroded_.size(), 4, record_offset, record_total) >= 0;
  const std::int64_t record_count = static_cast<std::int64_t>(local_eroded_.size());
  good = good && io::WriteRows(location, "eroded_record_counts", H5T_NATIVE_INT64, &record_count, 1,
                               0, rank, n_ranks) >= 0;
  // The monitor history (the same on every rank; rank 0 writes it).
  const hsize_t n_monitor = monitor_times_.size();
  std::vector<double> monitor(4 * n_monitor);
  for (hsize_t i = 0; i < n_monitor; ++i) {
    monitor[4 * i] = monitor_times_[i];
    for (int d = 0; d < 3; ++d) monitor[4 * i + 1 + d] = monitor_displacements_[i][d];
  }
  good = good && io::WriteRows(location, "monitor", H5T_NATIVE_DOUBLE, monitor.data(),
                               rank == 0 ? n_monitor : 0, 4, 0, n_monitor) >= 0;
  // Scalars.
  PetscInt ts_step;
  PetscCall(TSGetStepNumber(ts_, &ts_step));
  const double scalars[] = {energies_.kinetic,
                            energies_.internal,
                            energies_.hourglass,
                            energies_.external_work,
                            energies_.damped,
                            energies_.eroded,
                            energies_.initial_kinetic,
                            dt_,
                            last_step_dt_,
                            stable_dt_,
                            static_cast<double>(steps_),
                            static_cast<double>(ts_step)};
  const hsize_t n_scalars = sizeof(scalars) / sizeof(scalars[0]);
  good = good && io::WriteRows(location, "scalars", H5T_NATIVE_DOUBLE, scalars,
                               rank == 0 ? n_scalars : 0, 0, 0, n_scalars) >= 0;
  const int version = kShellCheckpointVersion;
  const std::int64_t cells = global_cells_;
  good = good && io::WriteScalarAttribute(location, "version", H5T_NATIVE_INT, &version) >= 0;
  good = good && io::WriteScalarAttribute(location, "ranks", H5T_NATIVE_INT, &n_ranks) >= 0;
  good = good && io::WriteScalarAttribute(location, "cells", H5T_NATIVE_INT64, &cells) >= 0;
  *ok = good;
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ReadCheckpoint(hid_t file, const std::string& path) {
  PetscMPIInt rank, n_ranks;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  PetscCallMPI(MPI_Comm_size(comm_, &n_ranks));
  const char* file_name = path.c_str();
  io::Hdf5Id group(H5Gopen2(file, "shell", H5P_DEFAULT));
  PetscCheck(group.valid(), comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: no shell state in the checkpoint (written by another scene?)",
             file_name);
  const hid_t location = group.get();
  int version = 0, written_ranks = 0;
  std::int64_t cells = -1;
  PetscCheck(io::ReadScalarAttribute(location, "version", H5T_NATIVE_INT, &version) >= 0 &&
                 io::ReadScalarAttribute(location, "ranks", H5T_NATIVE_INT, &written_ranks) >= 0 &&
                 io::ReadScalarAttribute(location, "cells", H5T_NATIVE_INT64, &cells) >= 0,
             comm_, PETSC_ERR_FILE_READ, "-restart %s: the shell state lacks its attributes",
             file_name);
  PetscCheck(version == kShellCheckpointVersion, comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: shell checkpoint version %d, this build reads %d", file_name, version,
             kShellCheckpointVersion);
  PetscCheck(written_ranks == n_ranks, comm_, PETSC_ERR_USER_INPUT,
             "-restart %s: the shell checkpoint was written on %d ranks; restart it on %d ranks "
             "(the mesh partition must be the same)",
             file_name, written_ranks, written_ranks);
  PetscCheck(cells == global_cells_, comm_, PETSC_ERR_USER_INPUT,
             "-restart %s: the checkpoint has %lld shell cells, the mesh of these options %lld",
             file_name, (long long)cells, (long long)global_cells_);
  bool good = true;
  auto read_vector = [&](const char* name, Vec vector) -> PetscErrorCode {
    PetscInt start, size, global_size;
    PetscScalar* array;
    std::vector<hsize_t> dims;
    bool same_type = false;
    PetscFunctionBeginUser;
    PetscCall(VecGetOwnershipRange(vector, &start, nullptr));
    PetscCall(VecGetLocalSize(vector, &size));
    PetscCall(VecGetSize(vector, &global_size));
    const bool shaped = io::DatasetInfo(location, name, H5T_NATIVE_DOUBLE, &dims, &same_type) &&
                        dims.size() == 1 && dims[0] == static_cast<hsize_t>(global_size) &&
                        same_type;
    PetscCheck(shaped, comm_, PETSC_ERR_FILE_UNEXPECTED,
               "-restart %s: shell dataset %s is missing or mis-shaped", file_name, name);
    PetscCall(VecGetArray(vector, &array));
    good = good && io::ReadRows(location, name, H5T_NATIVE_DOUBLE, array, size, 0, start) >= 0;
    PetscCall(VecRestoreArray(vector, &array));
    PetscFunctionReturn(0);
  };
  PetscCall(read_vector("state", state_));
  PetscCall(read_vector("committed_position", committed_position_));
  PetscCall(read_vector("velocity_previous", velocity_previous_));
  PetscCall(read_vector("load_previous", load_previous_));
  PetscCall(read_vector("external_force", external_force_));
  Vec force_position;
  PetscCall(DMGetGlobalVector(dm_, &force_position));
  PetscCall(read_vector("force_position", force_position));
  PetscCall(DMGlobalToLocal(dm_, force_position, INSERT_VALUES, local_committed_));
  PetscCall(DMRestoreGlobalVector(dm_, &force_position));

  hsize_t cell_offset, cell_total;
  RowLayout(comm_, n_cells_, &cell_offset, &cell_total);
  const hsize_t point_columns = kPointDoubles * settings_.n_thickness_points;
  auto check_shape = [&](const char* name, hsize_t rows, hsize_t columns) -> PetscErrorCode {
    std::vector<hsize_t> dims;
    bool same_type = false;
    PetscFunctionBeginUser;
    bool shaped = io::DatasetInfo(location, name, H5T_NATIVE_DOUBLE, &dims, &same_type) &&
                  same_type && !dims.empty() && dims[0] == rows;
    if (shaped) shaped = columns == 0 ? dims.size() == 1 : dims.size() == 2 && dims[1] == columns;
    PetscCheck(shaped, comm_, PETSC_ERR_FILE_UNEXPECTED,
               "-restart %s: shell dataset %s is missing or mis-shaped (other -shell_nip?)",
               file_name, name);
    PetscFunctionReturn(0);
  };
  PetscCall(check_shape("points", cell_total, point_columns));
  PetscCall(check_shape("points_trial", cell_total, point_columns));
  PetscCall(check_shape("elements", cell_total, kElementDoubles));
  PetscCall(check_shape("elements_trial", cell_total, kElementDoubles));
  PetscCall(check_shape("cell_work", cell_total, 0));
  PetscCall(check_shape("eroded", cell_total, 0));
  good = good && io::ReadRows(location, "points", H5T_NATIVE_DOUBLE, points_.data(), n_cells_,
                              point_columns, cell_offset) >= 0;
  good = good && io::ReadRows(location, "points_trial", H5T_NATIVE_DOUBLE, points_trial_.data(),
                              n_cells_, point_columns, cell_offset) >= 0;
  good = good && io::ReadRows(location, "elements", H5T_NATIVE_DOUBLE, elements_.data(), n_cells_,
                              kElementDoubles, cell_offset) >= 0;
  good = good && io::ReadRows(location, "elements_trial", H5T_NATIVE_DOUBLE, elements_trial_.data(),
                              n_cells_, kElementDoubles, cell_offset) >= 0;
  good = good && io::ReadRows(location, "cell_work", H5T_NATIVE_DOUBLE, cell_work_.data(), n_cells_,
                              0, cell_offset) >= 0;
  std::vector<double> eroded(n_cells_, 0.0);
  good = good && io::ReadRows(location, "eroded", H5T_NATIVE_DOUBLE, eroded.data(), n_cells_, 0,
                              cell_offset) >= 0;
  for (PetscInt cell = 0; cell < n_cells_; ++cell) eroded_[cell] = eroded[cell] != 0.0 ? 1 : 0;

  std::vector<std::int64_t> record_counts(n_ranks, 0);
  good = good && io::ReadRows(location, "eroded_record_counts", H5T_NATIVE_INT64,
                              record_counts.data(), n_ranks, 0, 0) >= 0;
  hsize_t record_offset = 0;
  for (int r = 0; r < rank; ++r) record_offset += record_counts[r];
  local_eroded_.assign(record_counts[rank], {0.0, 0.0, 0.0, 0.0});
  good = good && io::ReadRows(location, "eroded_records", H5T_NATIVE_DOUBLE, local_eroded_.data(),
                              local_eroded_.size(), 4, record_offset) >= 0;

  std::vector<hsize_t> dims;
  bool same_type = false;
  PetscCheck(io::DatasetInfo(location, "monitor", H5T_NATIVE_DOUBLE, &dims, &same_type) &&
                 same_type && dims.size() == 2 && dims[1] == 4 && dims[0] >= 1,
             comm_, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: shell monitor history missing",
             file_name);
  std::vector<double> monitor(4 * dims[0]);
  good = good &&
         io::ReadRows(location, "monitor", H5T_NATIVE_DOUBLE, monitor.data(), dims[0], 4, 0) >= 0;
  monitor_times_.resize(dims[0]);
  monitor_displacements_.resize(dims[0]);
  for (hsize_t i = 0; i < dims[0]; ++i) {
    monitor_times_[i] = monitor[4 * i];
    for (int d = 0; d < 3; ++d) monitor_displacements_[i][d] = monitor[4 * i + 1 + d];
  }
  double scalars[12];
  PetscCheck(io::DatasetInfo(location, "scalars", H5T_NATIVE_DOUBLE, &dims, &same_type) &&
                 same_type && dims.size() == 1 && dims[0] == 12,
             comm_, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: shell scalars missing", file_name);
  good = good && io::ReadRows(location, "scalars", H5T_NATIVE_DOUBLE, scalars, 12, 0, 0) >= 0;
  int all_good = good ? 1 : 0;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &all_good, 1, MPI_INT, MPI_MIN, comm_));
  PetscCheck(all_good, comm_, PETSC_ERR_FILE_READ, "-restart %s: cannot read the shell state",
             file_name);
  energies_.kinetic = scalars[0];
  energies_.internal = scalars[1];
  energies_.hourglass = scalars[2];
  energies_.external_work = scalars[3];
  energies_.damped = scalars[4];
  energies_.eroded = scalars[5];
  energies_.initial_kinetic = scalars[6];
  dt_ = scalars[7];
  last_step_dt_ = scalars[8];
  stable_dt_ = scalars[9];
  steps_ = static_cast<PetscInt>(scalars[10]);
  PetscCall(TSSetStepNumber(ts_, static_cast<PetscInt>(scalars[11])));
  PetscCall(TSSetTime(ts_, monitor_times_.back()));
  PetscCall(TSSetTimeStep(ts_, dt_));
  PetscFunctionReturn(0);
}

}  // namespace undex::fem
