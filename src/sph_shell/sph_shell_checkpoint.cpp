// Checkpoint/restart of the SPH shell: every piece of state the next step reads under group
// /sph_shell of checkpoint.h5, bit for bit; see sph_shell_solver.hpp. One row per owned particle
// (in rank order: a restart needs the same rank count, hence the same partition).
#include <cstdint>
#include <type_traits>

#include "io/hdf5_io.hpp"
#include "sph_shell/sph_shell_solver.hpp"

namespace undex::sph_shell {

namespace {

constexpr int kCheckpointVersion = 1;
constexpr int kPointDoubles = sizeof(materials::SolidPointState) / sizeof(double);
static_assert(std::is_trivially_copyable<materials::SolidPointState>::value &&
                  sizeof(materials::SolidPointState) == kPointDoubles * sizeof(double),
              "SolidPointState must be plain doubles to be checkpointed as rows");
// Per particle: position, velocity, director, spin, their two increments (3 each), the forces
// (internal, mode control, external: 6 each), the resultants, gradients and failed flag (37).
constexpr int kResultantDoubles = 37;
constexpr int kStateDoubles = 18 + 18 + kResultantDoubles;

}  // namespace

PetscErrorCode SphShellSolver::WriteCheckpoint(hid_t file, bool* ok) const {
  PetscMPIInt rank, n_ranks;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  PetscCallMPI(MPI_Comm_size(comm_, &n_ranks));
  io::Hdf5Id group(H5Gcreate2(file, "sph_shell", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  bool good = group.valid();
  const hid_t location = group.get();
  long first = 0;
  const long local = static_cast<long>(n_owned_);
  PetscCallMPI(MPI_Exscan(&local, &first, 1, MPI_LONG, MPI_SUM, comm_));
  if (rank == 0) first = 0;
  std::vector<double> state(kStateDoubles * n_owned_);
  std::vector<std::int64_t> index(n_owned_);
  for (std::size_t i = 0; i < n_owned_; ++i) {
    double* row = &state[kStateDoubles * i];
    for (int d = 0; d < 3; ++d) {
      row[d] = position_[3 * i + d];
      row[3 + d] = velocity_[3 * i + d];
      row[6 + d] = director_[3 * i + d];
      row[9 + d] = spin_[3 * i + d];
      row[12 + d] = position_increment_[3 * i + d];
      row[15 + d] = director_increment_[3 * i + d];
    }
    for (int d = 0; d < 6; ++d) {
      row[18 + d] = internal_force_[6 * i + d];
      row[24 + d] = mode_force_[6 * i + d];
      row[30 + d] = external_force_[6 * i + d];
    }
    for (int d = 0; d < kResultantDoubles; ++d)
      row[36 + d] = resultants_[kResultantDoubles * i + d];
    index[i] = global_index_[i];
  }
  const hsize_t rows = n_owned_, start = first, total = global_particles_;
  const hsize_t point_columns = kPointDoubles * numerics_.n_thickness_points;
  good = good && io::WriteRows(location, "state", H5T_NATIVE_DOUBLE, state.data(), rows,
                               kStateDoubles, start, total) >= 0;
  good = good && io::WriteRows(location, "points", H5T_NATIVE_DOUBLE, points_.data(), rows,
                               point_columns, start, total) >= 0;
  good = good && io::WriteRows(location, "global_index", H5T_NATIVE_INT64, index.data(), rows, 0,
                               start, total) >= 0;
  // The bonds' intact flags (one row of max_bonds_ per particle), the broken-bond count and the
  // first break of each rank.
  std::vector<double> bonds(static_cast<std::size_t>(max_bonds_) * n_owned_, 0.0);
  for (std::size_t i = 0; i < n_owned_; ++i)
    for (std::size_t k = neighbour_offsets_[i], slot = 0; k < neighbour_offsets_[i + 1];
         ++k, ++slot)
      bonds[max_bonds_ * i + slot] = pair_intact_[k];
  good = good && io::WriteRows(location, "bonds", H5T_NATIVE_DOUBLE, bonds.data(), rows, max_bonds_,
                               start, total) >= 0;
  const double fracture[5] = {static_cast<double>(broken_bonds_), first_break_time_,
                              first_break_position_[0], first_break_position_[1],
                              first_break_position_[2]};
  good = good &&
         io::WriteRows(location, "fracture", H5T_NATIVE_DOUBLE, fracture, 1, 5, rank, n_ranks) >= 0;
  const hsize_t n_monitor = monitor_times_.size();
  std::vector<double> monitor(4 * n_monitor);
  for (hsize_t i = 0; i < n_monitor; ++i) {
    monitor[4 * i] = monitor_times_[i];
    for (int d = 0; d < 3; ++d) monitor[4 * i + 1 + d] = monitor_displacements_[i][d];
  }
  good = good && io::WriteRows(location, "monitor", H5T_NATIVE_DOUBLE, monitor.data(),
                               rank == 0 ? n_monitor : 0, 4, 0, n_monitor) >= 0;
  const double scalars[] = {energies_.kinetic,
                            energies_.internal,
                            energies_.mode_control,
                            energies_.external_work,
                            energies_.damped,
                            energies_.initial_kinetic,
                            time_,
                            dt_,
                            last_dt_,
                            stable_dt_,
                            static_cast<double>(steps_)};
  const hsize_t n_scalars = sizeof(scalars) / sizeof(scalars[0]);
  good = good && io::WriteRows(location, "scalars", H5T_NATIVE_DOUBLE, scalars,
                               rank == 0 ? n_scalars : 0, 0, 0, n_scalars) >= 0;
  const int version = kCheckpointVersion;
  const std::int64_t particles = global_particles_;
  good = good && io::WriteScalarAttribute(location, "version", H5T_NATIVE_INT, &version) >= 0;
  good = good && io::WriteScalarAttribute(location, "ranks", H5T_NATIVE_INT, &n_ranks) >= 0;
  good = good && io::WriteScalarAttribute(location, "particles", H5T_NATIVE_INT64, &particles) >= 0;
  *ok = good;
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::ReadCheckpoint(hid_t file, const std::string& path) {
  PetscMPIInt rank, n_ranks;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  PetscCallMPI(MPI_Comm_size(comm_, &n_ranks));
  const char* file_name = path.c_str();
  io::Hdf5Id group(H5Gopen2(file, "sph_shell", H5P_DEFAULT));
  PetscCheck(group.valid(), comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: no SPH shell state in the checkpoint (written with another "
             "-cpl_structure or scene?)",
             file_name);
  const hid_t location = group.get();
  int version = 0, written_ranks = 0;
  std::int64_t particles = -1;
  PetscCheck(io::ReadScalarAttribute(location, "version", H5T_NATIVE_INT, &version) >= 0 &&
                 io::ReadScalarAttribute(location, "ranks", H5T_NATIVE_INT, &written_ranks) >= 0 &&
                 io::ReadScalarAttribute(location, "particles", H5T_NATIVE_INT64, &particles) >= 0,
             comm_, PETSC_ERR_FILE_READ, "-restart %s: the SPH shell state lacks its attributes",
             file_name);
  PetscCheck(version == kCheckpointVersion, comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: SPH shell checkpoint version %d, this build reads %d", file_name,
             version, kCheckpointVersion);
  PetscCheck(written_ranks == n_ranks, comm_, PETSC_ERR_USER_INPUT,
             "-restart %s: the SPH shell checkpoint was written on %d ranks; restart it on %d "
             "ranks (the partition must be the same)",
             file_name, written_ranks, written_ranks);
  PetscCheck(particles == global_particles_, comm_, PETSC_ERR_USER_INPUT,
             "-restart %s: the checkpoint has %lld SPH shell particles, these options %lld",
             file_name, (long long)particles, (long long)global_particles_);
  const hsize_t point_columns = kPointDoubles * numerics_.n_thickness_points;
  auto shaped = [&](const char* name, hid_t type, hsize_t rows, hsize_t columns) {
    std::vector<hsize_t> dims;
    bool same_type = false;
    bool good = io::DatasetInfo(location, name, type, &dims, &same_type) && same_type &&
                !dims.empty() && dims[0] == rows;
    if (good) good = columns == 0 ? dims.size() == 1 : dims.size() == 2 && dims[1] == columns;
    return good;
  };
  const hsize_t total = global_particles_;
  PetscCheck(shaped("state", H5T_NATIVE_DOUBLE, total, kStateDoubles) &&
                 shaped("points", H5T_NATIVE_DOUBLE, total, point_columns) &&
                 shaped("global_index", H5T_NATIVE_INT64, total, 0) &&
                 shaped("scalars", H5T_NATIVE_DOUBLE, 11, 0),
             comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: an SPH shell dataset is missing or mis-shaped (other -shell_nip?)",
             file_name);
  long first = 0;
  const long local = static_cast<long>(n_owned_);
  PetscCallMPI(MPI_Exscan(&local, &first, 1, MPI_LONG, MPI_SUM, comm_));
  if (rank == 0) first = 0;
  std::vector<double> state(kStateDoubles * n_owned_);
  std::vector<std::int64_t> index(n_owned_);
  bool good = io::ReadRows(location, "state", H5T_NATIVE_DOUBLE, state.data(), n_owned_,
                           kStateDoubles, first) >= 0;
  good = good && io::ReadRows(location, "points", H5T_NATIVE_DOUBLE, points_.data(), n_owned_,
                              point_columns, first) >= 0;
  good = good && io::ReadRows(location, "global_index", H5T_NATIVE_INT64, index.data(), n_owned_, 0,
                              first) >= 0;
  for (std::size_t i = 0; i < n_owned_; ++i) good = good && index[i] == global_index_[i];
  std::vector<double> bonds(static_cast<std::size_t>(max_bonds_) * n_owned_, 0.0);
  double fracture[5] = {0.0, -1.0, 0.0, 0.0, 0.0};
  PetscCheck(shaped("bonds", H5T_NATIVE_DOUBLE, total, max_bonds_) &&
                 shaped("fracture", H5T_NATIVE_DOUBLE, n_ranks, 5),
             comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: the SPH shell's bonds are missing or mis-shaped", file_name);
  good = good && io::ReadRows(location, "bonds", H5T_NATIVE_DOUBLE, bonds.data(), n_owned_,
                              max_bonds_, first) >= 0;
  good = good && io::ReadRows(location, "fracture", H5T_NATIVE_DOUBLE, fracture, 1, 5, rank) >= 0;
  std::vector<hsize_t> dims;
  bool same_type = false;
  const bool has_monitor =
      io::DatasetInfo(location, "monitor", H5T_NATIVE_DOUBLE, &dims, &same_type) && same_type &&
      dims.size() == 2 && dims[1] == 4 && dims[0] >= 1;
  PetscCheck(has_monitor, comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: SPH shell monitor history missing", file_name);
  std::vector<double> monitor(4 * dims[0]);
  good = good &&
         io::ReadRows(location, "monitor", H5T_NATIVE_DOUBLE, monitor.data(), dims[0], 4, 0) >= 0;
  double scalars[11];
  good = good && io::ReadRows(location, "scalars", H5T_NATIVE_DOUBLE, scalars, 11, 0, 0) >= 0;
  int all_good = good ? 1 : 0;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &all_good, 1, MPI_INT, MPI_MIN, comm_));
  PetscCheck(all_good, comm_, PETSC_ERR_FILE_READ,
             "-restart %s: cannot read the SPH shell state (or it belongs to another partition)",
             file_name);
  for (std::size_t i = 0; i < n_owned_; ++i)
    for (std::size_t k = neighbour_offsets_[i], slot = 0; k < neighbour_offsets_[i + 1];
         ++k, ++slot)
      pair_intact_[k] = bonds[max_bonds_ * i + slot] != 0.0 ? 1 : 0;
  broken_bonds_ = static_cast<long>(fracture[0]);
  first_break_time_ = fracture[1];
  for (int d = 0; d < 3; ++d) first_break_position_[d] = fracture[2 + d];
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const double* row = &state[kStateDoubles * i];
    for (int d = 0; d < 3; ++d) {
      position_[3 * i + d] = row[d];
      velocity_[3 * i + d] = row[3 + d];
      director_[3 * i + d] = row[6 + d];
      spin_[3 * i + d] = row[9 + d];
      position_increment_[3 * i + d] = row[12 + d];
      director_increment_[3 * i + d] = row[15 + d];
    }
    for (int d = 0; d < 6; ++d) {
      internal_force_[6 * i + d] = row[18 + d];
      mode_force_[6 * i + d] = row[24 + d];
      external_force_[6 * i + d] = row[30 + d];
    }
    for (int d = 0; d < kResultantDoubles; ++d)
      resultants_[kResultantDoubles * i + d] = row[36 + d];
  }
  monitor_times_.resize(dims[0]);
  monitor_displacements_.resize(dims[0]);
  for (hsize_t i = 0; i < dims[0]; ++i) {
    monitor_times_[i] = monitor[4 * i];
    for (int d = 0; d < 3; ++d) monitor_displacements_[i][d] = monitor[4 * i + 1 + d];
  }
  energies_.kinetic = scalars[0];
  energies_.internal = scalars[1];
  energies_.mode_control = scalars[2];
  energies_.external_work = scalars[3];
  energies_.damped = scalars[4];
  energies_.initial_kinetic = scalars[5];
  time_ = scalars[6];
  dt_ = scalars[7];
  last_dt_ = scalars[8];
  stable_dt_ = scalars[9];
  steps_ = static_cast<long>(scalars[10]);
  PetscCall(ExchangeKinematics());
  PetscCall(ExchangeGhosts(&resultants_, kResultantDoubles));
  PetscCall(UpdateBondGradients(false));
  PetscFunctionReturn(0);
}

}  // namespace undex::sph_shell
