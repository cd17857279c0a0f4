// checkpoint.h5 on 1 and 2 ranks: a bitwise round trip of every particle field and of the state,
// block distribution on another rank count, atomic replacement (a crashed or failed write leaves
// the previous checkpoint), and one-line errors for missing or malformed files.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <petscsys.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/output_directory.hpp"
#include "support/petsc_test_support.hpp"

namespace undex::io {
namespace {

using test_support::CaptureMessage;
using test_support::Rank;
using test_support::Size;

std::string TestDirectory(const char* name) {
  const std::string dir =
      std::string("test_io_checkpoint_") + name + "_np" + std::to_string(Size());
  EXPECT_EQ(CreateOutputDirectory(PETSC_COMM_WORLD, dir), 0);
  return dir;
}

// Every field filled with arbitrary bit patterns (NaN payloads, -0, subnormals included), a
// rank-dependent count, and three ghosts that must not be stored.
sph::Particles RandomParticles(unsigned seed, std::size_t n_owned) {
  std::mt19937_64 random(seed);
  sph::Particles particles;
  particles.dim = 2;
  particles.Resize(n_owned + 3);
  particles.n_owned = n_owned;
  particles.ForEachField([&](const char*, auto& field) {
    for (auto& value : field) {
      const std::uint64_t bits = random();
      std::memcpy(&value, &bits, sizeof value);
    }
  });
  if (n_owned > 2) {
    particles.x[0] = -0.0;
    particles.y[1] = std::numeric_limits<double>::denorm_min();
    const std::uint64_t nan_with_payload = 0x7ff4000000abcdefULL;
    std::memcpy(&particles.pressure[2], &nan_with_payload, sizeof(double));
  }
  return particles;
}

// Bitwise equality of the first `count` entries of every field of `a` and `b`, starting at
// a_first in `a`.
void ExpectSameBits(sph::Particles& a, std::size_t a_first, sph::Particles& b, std::size_t count) {
  std::vector<std::vector<unsigned char>> a_bytes, b_bytes;
  std::vector<std::string> names;
  a.ForEachField([&](const char* name, auto& field) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(field.data() + a_first);
    a_bytes.emplace_back(bytes, bytes + count * sizeof(field[0]));
    names.emplace_back(name);
  });
  b.ForEachField([&](const char*, auto& field) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(field.data());
    b_bytes.emplace_back(bytes, bytes + count * sizeof(field[0]));
  });
  for (std::size_t field = 0; field < names.size(); ++field) {
    EXPECT_TRUE(a_bytes[field] == b_bytes[field]) << "field " << names[field];
  }
}

CheckpointState SampleState() {
  CheckpointState state;
  state.time = 1.0 / 3.0;
  state.step = 12345;
  state.solver_state = {0.1, -2.5e-7, std::nan("")};
  state.domain_state = {0.0, 0.5, 1.0, 4.9e-324};
  state.values = {{"zeta_last_output", 0.25}, {"lost_mass", 1e-12}, {"alpha", -3.0}};
  return state;
}

void ExpectSameState(const CheckpointState& expected, const CheckpointState& actual) {
  EXPECT_EQ(actual.time, expected.time);
  EXPECT_EQ(actual.step, expected.step);
  ASSERT_EQ(actual.solver_state.size(), expected.solver_state.size());
  EXPECT_EQ(std::memcmp(actual.solver_state.data(), expected.solver_state.data(),
                        expected.solver_state.size() * sizeof(double)),
            0);
  ASSERT_EQ(actual.domain_state.size(), expected.domain_state.size());
  EXPECT_EQ(std::memcmp(actual.domain_state.data(), expected.domain_state.data(),
                        expected.domain_state.size() * sizeof(double)),
            0);
  EXPECT_EQ(actual.values, expected.values);  // names in their original order
}

TEST(Checkpoint, RoundTripIsBitwiseOnTheSameRanks) {
  const std::string dir = TestDirectory("round_trip");
  sph::Particles written = RandomParticles(17 + Rank(), 5 + 4 * Rank());
  const CheckpointState state = SampleState();
  ASSERT_EQ(WriteCheckpoint(PETSC_COMM_WORLD, dir, written, state), 0);

  sph::Particles read;
  CheckpointState read_state;
  CheckpointInfo info;
  ASSERT_EQ(ReadCheckpoint(PETSC_COMM_WORLD, dir, &read, &read_state, &info), 0);
  EXPECT_TRUE(info.same_decomposition);
  EXPECT_EQ(info.written_ranks, Size());
  ASSERT_EQ(read.n_owned, written.n_owned);
  ASSERT_EQ(read.size(), written.n_owned);  // no ghosts
  EXPECT_EQ(read.dim, 2);
  ExpectSameBits(written, 0, read, written.n_owned);
  ExpectSameState(state, read_state);
}

TEST(Checkpoint, EmptyRankRoundTrips) {
  const std::string dir = TestDirectory("empty_rank");
  sph::Particles written = RandomParticles(5, Rank() == 0 ? 0 : 6);
  ASSERT_EQ(WriteCheckpoint(PETSC_COMM_WORLD, dir, written, CheckpointState()), 0);
  sph::Particles read;
  CheckpointState state;
  ASSERT_EQ(ReadCheckpoint(PETSC_COMM_WORLD, dir, &read, &state), 0);
  ASSERT_EQ(read.n_owned, written.n_owned);
  ExpectSameBits(written, 0, read, written.n_owned);
}

TEST(Checkpoint, AnotherRankCountGetsContiguousBlocks) {
  // Rank 0 alone writes 7 particles; every rank of the world then reads them.
  const std::string dir = TestDirectory("blocks");
  sph::Particles written = RandomParticles(99, 7);
  if (Rank() == 0) {
    EXPECT_EQ(WriteCheckpoint(PETSC_COMM_SELF, dir, written, SampleState()), 0);
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  sph::Particles read;
  CheckpointState state;
  CheckpointInfo info;
  ASSERT_EQ(ReadCheckpoint(PETSC_COMM_WORLD, dir, &read, &state, &info), 0);
  EXPECT_EQ(info.written_ranks, 1);
  EXPECT_EQ(info.n_particles, 7);
  EXPECT_EQ(info.same_decomposition, Size() == 1);
  // 7 over 2 ranks: rows 0-3 on rank 0, rows 4-6 on rank 1.
  const std::size_t first = Size() == 1 ? 0 : Rank() == 0 ? 0 : 4;
  const std::size_t count = Size() == 1 ? 7 : Rank() == 0 ? 4 : 3;
  ASSERT_EQ(read.n_owned, count);
  ExpectSameBits(written, first, read, count);
  ExpectSameState(SampleState(), state);
}

TEST(Checkpoint, LeftoverTemporaryFileDoesNotReplaceTheGoodCheckpoint) {
  const std::string dir = TestDirectory("crash");
  sph::Particles good = RandomParticles(3 + Rank(), 4 + Rank());
  ASSERT_EQ(WriteCheckpoint(PETSC_COMM_WORLD, dir, good, SampleState()), 0);
  // A run killed while writing the next checkpoint leaves half a temporary file.
  if (Rank() == 0) {
    std::FILE* partial = std::fopen((CheckpointPath(dir) + ".tmp").c_str(), "w");
    std::fputs("\x89HDF\r\n half a checkpoint", partial);
    std::fclose(partial);
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  sph::Particles read;
  CheckpointState state;
  ASSERT_EQ(ReadCheckpoint(PETSC_COMM_WORLD, dir, &read, &state), 0);
  ASSERT_EQ(read.n_owned, good.n_owned);
  ExpectSameBits(good, 0, read, good.n_owned);

  // The next write overwrites the leftover and replaces the checkpoint.
  sph::Particles newer = RandomParticles(50 + Rank(), 3);
  ASSERT_EQ(WriteCheckpoint(PETSC_COMM_WORLD, dir, newer, SampleState()), 0);
  ASSERT_EQ(ReadCheckpoint(PETSC_COMM_WORLD, dir, &read, &state), 0);
  ASSERT_EQ(read.n_owned, 3u);
  ExpectSameBits(newer, 0, read, 3);
}

TEST(Checkpoint, FailedWriteKeepsThePreviousCheckpoint) {
  const std::string dir = TestDirectory("failed_write");
  sph::Particles good = RandomParticles(8 + Rank(), 6);
  ASSERT_EQ(WriteCheckpoint(PETSC_COMM_WORLD, dir, good, SampleState()), 0);
  // The temporary's name is taken by a directory: the write must fail and change nothing.
  const std::string temporary = CheckpointPath(dir) + ".tmp";
  if (Rank() == 0) {
    EXPECT_EQ(mkdir(temporary.c_str(), 0777), 0);
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  std::string message;
  ASSERT_EQ(PetscPushErrorHandler(CaptureMessage, &message), 0);
  const PetscErrorCode code =
      WriteCheckpoint(PETSC_COMM_WORLD, dir, RandomParticles(1, 2), CheckpointState());
  ASSERT_EQ(PetscPopErrorHandler(), 0);
  EXPECT_EQ(code, PETSC_ERR_FILE_WRITE);
  EXPECT_EQ(message.rfind("cannot write checkpoint " + temporary + ": Is a directory", 0), 0u)
      << message;
  EXPECT_NE(message.find("the last checkpoint " + CheckpointPath(dir) + " is kept"),
            std::string::npos)
      << message;
  sph::Particles read;
  CheckpointState state;
  ASSERT_EQ(ReadCheckpoint(PETSC_COMM_WORLD, dir, &read, &state), 0);
  ASSERT_EQ(read.n_owned, good.n_owned);
  ExpectSameBits(good, 0, read, good.n_owned);
  MPI_Barrier(PETSC_COMM_WORLD);
  if (Rank() == 0) rmdir(temporary.c_str());
}

// The message ReadCheckpoint fails with (and checks that it fails with a file error).
std::string ReadError(const std::string& dir) {
  std::string message;
  sph::Particles particles;
  CheckpointState state;
  EXPECT_EQ(PetscPushErrorHandler(CaptureMessage, &message), 0);
  const PetscErrorCode code = ReadCheckpoint(PETSC_COMM_WORLD, dir, &particles, &state);
  EXPECT_EQ(PetscPopErrorHandler(), 0);
  EXPECT_TRUE(code == PETSC_ERR_FILE_OPEN || code == PETSC_ERR_FILE_UNEXPECTED) << code;
  return message;
}

TEST(Checkpoint, MissingOrMalformedFilesGiveOneLineNamingTheFile) {
  const std::string dir = TestDirectory("errors");
  const std::string path = CheckpointPath(dir);
  if (Rank() == 0) std::remove(path.c_str());
  MPI_Barrier(PETSC_COMM_WORLD);
  EXPECT_EQ(ReadError(dir), "cannot read checkpoint " + path + ": no such file");

  if (Rank() == 0) {
    std::FILE* text = std::fopen(path.c_str(), "w");
    std::fputs("not a checkpoint\n", text);
    std::fclose(text);
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  EXPECT_EQ(ReadError(dir), "cannot read checkpoint " + path + ": not an HDF5 file");

  // A checkpoint that lost one particle field.
  sph::Particles particles = RandomParticles(4, 3);
  ASSERT_EQ(WriteCheckpoint(PETSC_COMM_WORLD, dir, particles, SampleState()), 0);
  if (Rank() == 0) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    EXPECT_GE(H5Ldelete(file, "particles/energy", H5P_DEFAULT), 0);
    H5Fclose(file);
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  EXPECT_EQ(ReadError(dir),
            "cannot read checkpoint " + path + ": dataset /particles/energy is missing");

  // A checkpoint whose rank counts do not add up.
  ASSERT_EQ(WriteCheckpoint(PETSC_COMM_WORLD, dir, particles, SampleState()), 0);
  if (Rank() == 0) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t attribute = H5Aopen(file, "n_particles", H5P_DEFAULT);
    const long wrong = 1000;
    EXPECT_GE(H5Awrite(attribute, H5T_NATIVE_LONG, &wrong), 0);
    H5Aclose(attribute);
    H5Fclose(file);
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  const long expected = 3L * Size();
  EXPECT_EQ(ReadError(dir), "cannot read checkpoint " + path + ": rank_counts add up to " +
                                std::to_string(expected) + ", n_particles is 1000");
}

}  // namespace
}  // namespace undex::io
