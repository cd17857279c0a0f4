// Checkpoint/restart; see checkpoint.hpp.
#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/hdf5_io.hpp"

namespace undex::io {
namespace {

// 2: the particles' kind and wall fields (sph::Particles), and the fluid solver's interface
// work in its state. 3: the particles' wall_side, and the wall crossings in the solver's state.
constexpr int kFormatVersion = 3;

// Rows [first, first + count) of this rank in the stored order.
struct RowRange {
  hsize_t first = 0, count = 0;
};

// Collective: writes a vector that every rank holds identically; rank 0 contributes the rows.
herr_t WriteReplicated(hid_t location, const char* name, const std::vector<double>& values,
                       int rank) {
  const hsize_t n = values.size();
  return WriteRows(location, name, H5T_NATIVE_DOUBLE, values.data(), rank == 0 ? n : 0, 0, 0, n);
}

bool WriteFile(MPI_Comm comm, const std::string& path, const sph::Particles& particles,
               const CheckpointState& state, const std::function<bool(hid_t)>& extra) {
  int rank = 0, n_ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &n_ranks);
  long long local_count = (long long)particles.n_owned, offset = 0, global_count = 0;
  MPI_Exscan(&local_count, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) offset = 0;
  MPI_Allreduce(&local_count, &global_count, 1, MPI_LONG_LONG, MPI_SUM, comm);

  Hdf5Id file = CreateParallelFile(comm, path);
  if (!file.valid()) return false;
  const hid_t root = file.get();
  const long n_particles = (long)global_count;
  const std::int64_t my_count = local_count;
  bool good = WriteScalarAttribute(root, "format_version", H5T_NATIVE_INT, &kFormatVersion) >= 0 &&
              WriteScalarAttribute(root, "time", H5T_NATIVE_DOUBLE, &state.time) >= 0 &&
              WriteScalarAttribute(root, "step", H5T_NATIVE_LONG, &state.step) >= 0 &&
              WriteScalarAttribute(root, "n_ranks", H5T_NATIVE_INT, &n_ranks) >= 0 &&
              WriteScalarAttribute(root, "n_particles", H5T_NATIVE_LONG, &n_particles) >= 0 &&
              WriteScalarAttribute(root, "dim", H5T_NATIVE_INT, &particles.dim) >= 0;
  good = good && WriteRows(root, "rank_counts", H5T_NATIVE_INT64, &my_count, 1, 0, (hsize_t)rank,
                           (hsize_t)n_ranks) >= 0;
  good = good && WriteReplicated(root, "solver_state", state.solver_state, rank) >= 0;
  good = good && WriteReplicated(root, "domain_state", state.domain_state, rank) >= 0;

  // Named scalars as attributes of /values, kept in creation order.
  Hdf5Id creation(H5Pcreate(H5P_GROUP_CREATE));
  good = good && creation.valid() &&
         H5Pset_attr_creation_order(creation.get(),
                                    H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) >= 0;
  Hdf5Id values(good ? H5Gcreate2(root, "values", H5P_DEFAULT, creation.get(), H5P_DEFAULT) : -1);
  good = good && values.valid();
  for (const auto& [name, value] : state.values) {
    good = good && WriteScalarAttribute(values.get(), name.c_str(), H5T_NATIVE_DOUBLE, &value) >= 0;
  }

  // Every particle field, owned part only; ForEachField only reads here.
  Hdf5Id group(good ? H5Gcreate2(root, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT) : -1);
  good = good && group.valid();
  const_cast<sph::Particles&>(particles).ForEachField([&](const char* name, auto& field) {
    using Value = typename std::decay_t<decltype(field)>::value_type;
    good = good && WriteRows(group.get(), name, Hdf5NativeType<Value>(), field.data(),
                             particles.n_owned, 0, (hsize_t)offset, (hsize_t)global_count) >= 0;
  });
  good = values.Close() >= 0 && good;
  good = group.Close() >= 0 && good;
  if (extra) good = extra(root) && good;  // (collective: every rank calls it)
  good = file.Close() >= 0 && good;
  return good;
}

// Rank 0, before HDF5 opens the temporary file: reserves `bytes` for it (posix_fallocate; where
// the file system cannot, one block is written and flushed), so that a full disk is found here and
// not by HDF5, whose file close after a failed write crashes the library at exit. Returns 0 or
// errno. A check, not a guarantee: the disk may still fill while the file is written.
int ReserveSpace(const std::string& temporary, double bytes) {
  const int descriptor = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (descriptor < 0) return errno;
  int error = posix_fallocate(descriptor, 0, (off_t)bytes);
  if (error == EOPNOTSUPP || error == EINVAL || error == ENODEV) {
    static const char kBlock[4096] = {};
    error = write(descriptor, kBlock, sizeof kBlock) == (ssize_t)sizeof kBlock ? 0 : errno;
    if (!error && fsync(descriptor) != 0) error = errno;
  }
  if (close(descriptor) != 0 && !error) error = errno;
  return error;
}

// Rank 0: flushes the finished temporary file to disk and renames it over the checkpoint.
// Returns 0 or errno.
int CommitFile(const std::string& temporary, const std::string& path) {
  const int descriptor = open(temporary.c_str(), O_RDONLY);
  if (descriptor < 0) return errno;
  const int synced = fsync(descriptor);
  const int sync_error = errno;
  close(descriptor);
  if (synced != 0) return sync_error;
  if (std::rename(temporary.c_str(), path.c_str()) != 0) return errno;
  return 0;
}

}  // namespace

std::string CheckpointPath(const std::string& dir) {
  return dir + "/checkpoint.h5";
}

PetscErrorCode WriteCheckpoint(MPI_Comm comm, const std::string& dir,
                               const sph::Particles& particles, const CheckpointState& state,
                               const std::function<bool(hid_t)>& extra) {
  PetscMPIInt rank = 0;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const std::string path = CheckpointPath(dir);
  const std::string temporary = path + ".tmp";
  // The file's size estimated from the particles (every field) and the state, with room for a
  // structure's groups and HDF5's own metadata.
  long long n_particles = (long long)particles.n_owned;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &n_particles, 1, MPI_LONG_LONG, MPI_SUM, comm));
  std::size_t bytes_per_particle = 0;
  const_cast<sph::Particles&>(particles).ForEachField(
      [&](const char*, auto& field) { bytes_per_particle += sizeof(field[0]); });
  const double estimate =
      1.25 * ((double)n_particles * (double)bytes_per_particle +
              8.0 * (double)(state.solver_state.size() + state.domain_state.size())) +
      (1 << 20);
  int reserve_error = 0;
  if (rank == 0) reserve_error = ReserveSpace(temporary, estimate);
  PetscCallMPI(MPI_Bcast(&reserve_error, 1, MPI_INT, 0, comm));
  PetscCheck(!reserve_error, comm, PETSC_ERR_FILE_WRITE,
             "cannot write checkpoint %s: %s (%.3g MB needed); the last checkpoint %s is kept",
             temporary.c_str(), std::strerror(reserve_error), estimate / 1e6, path.c_str());
  bool good = false;
  {
    Hdf5QuietErrors quiet;
    good = WriteFile(comm, temporary, particles, state, extra);
  }
  int all_good = good ? 1 : 0;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &all_good, 1, MPI_INT, MPI_MIN, comm));
  PetscCheck(all_good, comm, PETSC_ERR_FILE_WRITE,
             "cannot write checkpoint %s; the last checkpoint %s is kept", temporary.c_str(),
             path.c_str());
  // Every rank has closed the file (H5Fclose is collective) before rank 0 renames it.
  PetscCallMPI(MPI_Barrier(comm));
  int commit_error = 0;
  if (rank == 0) commit_error = CommitFile(temporary, path);
  PetscCallMPI(MPI_Bcast(&commit_error, 1, MPI_INT, 0, comm));
  PetscCheck(!commit_error, comm, PETSC_ERR_FILE_WRITE, "cannot replace checkpoint %s by %s: %s",
             path.c_str(), temporary.c_str(), std::strerror(commit_error));
  PetscFunctionReturn(0);
}

PetscErrorCode ReadCheckpoint(
    MPI_Comm comm, const std::string& dir, sph::Particles* particles, CheckpointState* state,
    CheckpointInfo* info,
    const std::function<PetscErrorCode(hid_t file, const std::string& path)>& extra) {
  PetscMPIInt rank = 0, n_ranks = 1;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &n_ranks));
  const std::string path = CheckpointPath(dir);
  const char* file_name = path.c_str();
  int exists = 0;
  if (rank == 0) exists = access(file_name, R_OK) == 0;
  PetscCallMPI(MPI_Bcast(&exists, 1, MPI_INT, 0, comm));
  PetscCheck(exists, comm, PETSC_ERR_FILE_OPEN, "cannot read checkpoint %s: no such file",
             file_name);

  Hdf5QuietErrors quiet;
  Hdf5Id file = OpenParallelFile(comm, path, false);
  PetscCheck(file.valid(), comm, PETSC_ERR_FILE_UNEXPECTED,
             "cannot read checkpoint %s: not an HDF5 file", file_name);
  const hid_t root = file.get();
  int version = 0, written_ranks = 0, dim = 0;
  long n_particles = 0;
  const auto read_attribute = [&](const char* name, hid_t type, void* value) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscCheck(ReadScalarAttribute(root, name, type, value) >= 0, comm, PETSC_ERR_FILE_UNEXPECTED,
               "cannot read checkpoint %s: attribute %s is missing", file_name, name);
    PetscFunctionReturn(0);
  };
  PetscCall(read_attribute("format_version", H5T_NATIVE_INT, &version));
  PetscCheck(version == kFormatVersion, comm, PETSC_ERR_FILE_UNEXPECTED,
             "cannot read checkpoint %s: format version %d, this undex reads version %d", file_name,
             version, kFormatVersion);
  PetscCall(read_attribute("time", H5T_NATIVE_DOUBLE, &state->time));
  PetscCall(read_attribute("step", H5T_NATIVE_LONG, &state->step));
  PetscCall(read_attribute("n_ranks", H5T_NATIVE_INT, &written_ranks));
  PetscCall(read_attribute("n_particles", H5T_NATIVE_LONG, &n_particles));
  PetscCall(read_attribute("dim", H5T_NATIVE_INT, &dim));
  PetscCheck(written_ranks > 0 && n_particles >= 0 && dim >= 1 && dim <= 3, comm,
             PETSC_ERR_FILE_UNEXPECTED,
             "cannot read checkpoint %s: n_ranks %d, n_particles %ld, dim %d are not valid",
             file_name, written_ranks, n_particles, dim);

  // Checks a 1-D dataset's length and type before reading it.
  const auto check_dataset = [&](hid_t location, const char* group, const char* name, hid_t type,
                                 long expected_length, hsize_t* length) -> PetscErrorCode {
    std::vector<hsize_t> dims;
    bool same_type = false;
    PetscFunctionBeginUser;
    PetscCheck(DatasetInfo(location, name, type, &dims, &same_type), comm,
               PETSC_ERR_FILE_UNEXPECTED, "cannot read checkpoint %s: dataset %s%s is missing",
               file_name, group, name);
    PetscCheck(dims.size() == 1 && same_type &&
                   (expected_length < 0 || dims[0] == (hsize_t)expected_length),
               comm, PETSC_ERR_FILE_UNEXPECTED,
               "cannot read checkpoint %s: dataset %s%s has the wrong shape or type", file_name,
               group, name);
    if (length) *length = dims[0];
    PetscFunctionReturn(0);
  };

  // Which rows this rank reads.
  // (the dataset's length checked before anything is sized by the attributes)
  PetscCall(check_dataset(root, "/", "rank_counts", H5T_NATIVE_INT64, written_ranks, nullptr));
  std::vector<std::int64_t> counts((std::size_t)written_ranks);
  PetscCheck(
      ReadRows(root, "rank_counts", H5T_NATIVE_INT64, counts.data(), counts.size(), 0, 0) >= 0,
      comm, PETSC_ERR_FILE_READ, "cannot read checkpoint %s: dataset /rank_counts", file_name);
  long counted = 0;
  bool negative_count = false;
  for (std::int64_t count : counts) {
    negative_count = negative_count || count < 0 || count > n_particles - counted;
    if (negative_count) break;  // (a bad count must not overflow the sum)
    counted += (long)count;
  }
  PetscCheck(!negative_count && counted == n_particles, comm, PETSC_ERR_FILE_UNEXPECTED,
             "cannot read checkpoint %s: rank_counts add up to %ld, n_particles is %ld", file_name,
             counted, n_particles);
  RowRange rows;
  const bool same_decomposition = written_ranks == n_ranks;
  if (same_decomposition) {
    for (int r = 0; r < rank; ++r) rows.first += (hsize_t)counts[(std::size_t)r];
    rows.count = (hsize_t)counts[(std::size_t)rank];
  } else {
    const hsize_t block = (hsize_t)n_particles / (hsize_t)n_ranks;
    const hsize_t remainder = (hsize_t)n_particles % (hsize_t)n_ranks;
    rows.first = block * (hsize_t)rank + std::min<hsize_t>((hsize_t)rank, remainder);
    rows.count = block + ((hsize_t)rank < remainder ? 1 : 0);
  }

  // Replicated state vectors.
  for (auto [name, vector] : {std::pair{"solver_state", &state->solver_state},
                              std::pair{"domain_state", &state->domain_state}}) {
    hsize_t length = 0;
    PetscCall(check_dataset(root, "/", name, H5T_NATIVE_DOUBLE, -1, &length));
    vector->assign(length, 0.0);
    PetscCheck(ReadRows(root, name, H5T_NATIVE_DOUBLE, vector->data(), length, 0, 0) >= 0, comm,
               PETSC_ERR_FILE_READ, "cannot read checkpoint %s: dataset /%s", file_name, name);
  }

  // Named scalars in creation order.
  state->values.clear();
  {
    Hdf5Id values(H5Gopen2(root, "values", H5P_DEFAULT));
    PetscCheck(values.valid(), comm, PETSC_ERR_FILE_UNEXPECTED,
               "cannot read checkpoint %s: group /values is missing", file_name);
    H5O_info_t object_info;
    PetscCheck(H5Oget_info2(values.get(), &object_info, H5O_INFO_NUM_ATTRS) >= 0, comm,
               PETSC_ERR_FILE_READ, "cannot read checkpoint %s: group /values", file_name);
    for (hsize_t index = 0; index < object_info.num_attrs; ++index) {
      char name[256] = "";
      double value = 0.0;
      const bool read = H5Aget_name_by_idx(values.get(), ".", H5_INDEX_CRT_ORDER, H5_ITER_INC,
                                           index, name, sizeof name, H5P_DEFAULT) >= 0 &&
                        ReadScalarAttribute(values.get(), name, H5T_NATIVE_DOUBLE, &value) >= 0;
      PetscCheck(read, comm, PETSC_ERR_FILE_READ,
                 "cannot read checkpoint %s: attribute %llu of /values", file_name,
                 (unsigned long long)index);
      state->values.emplace_back(name, value);
    }
  }

  // Particle fields.
  Hdf5Id group(H5Gopen2(root, "particles", H5P_DEFAULT));
  PetscCheck(group.valid(), comm, PETSC_ERR_FILE_UNEXPECTED,
             "cannot read checkpoint %s: group /particles is missing", file_name);
  // Every field's shape first, so that no memory is sized by n_particles unless the datasets
  // hold that many rows.
  *particles = sph::Particles();
  PetscErrorCode check_error = 0;  // the first failed shape check (already reported)
  particles->ForEachField([&](const char* name, auto& field) {
    using Value = typename std::decay_t<decltype(field)>::value_type;
    if (!check_error)
      check_error = check_dataset(group.get(), "/particles/", name, Hdf5NativeType<Value>(),
                                  n_particles, nullptr);
  });
  PetscCall(check_error);
  std::size_t bytes_per_particle = 0;
  particles->ForEachField(
      [&](const char*, auto& field) { bytes_per_particle += sizeof(field[0]); });
  const double needed = (double)rows.count * (double)bytes_per_particle;
  const double memory = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGE_SIZE);
  PetscCheck(memory <= 0 || needed < 0.5 * memory, comm, PETSC_ERR_FILE_UNEXPECTED,
             "cannot read checkpoint %s: %llu particles on this rank need %.3g GB, more than half "
             "of this machine's %.3g GB",
             file_name, (unsigned long long)rows.count, needed / 1e9, memory / 1e9);
  particles->dim = dim;
  particles->Resize(rows.count);
  particles->n_owned = rows.count;
  bool read_failed = false;
  particles->ForEachField([&](const char* name, auto& field) {
    using Value = typename std::decay_t<decltype(field)>::value_type;
    if (read_failed) return;
    read_failed = ReadRows(group.get(), name, Hdf5NativeType<Value>(), field.data(), rows.count, 0,
                           rows.first) < 0;
  });
  PetscCheck(!read_failed, comm, PETSC_ERR_FILE_READ,
             "cannot read checkpoint %s: a /particles dataset could not be read", file_name);
  if (info) {
    info->written_ranks = written_ranks;
    info->n_particles = n_particles;
    info->same_decomposition = same_decomposition;
  }
  if (extra) PetscCall(extra(root, path));
  PetscFunctionReturn(0);
}

}  // namespace undex::io
