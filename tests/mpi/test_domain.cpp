// Domain decomposition on 1 and 2 ranks: migration, boundary handling (wrap, reflection, open
// removal), and ghosts (halos, periodic images, mirrors) against brute force over all particles.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "sph/domain.hpp"
#include "sph/neighbour_list.hpp"

namespace undex::sph {
namespace {

MPI_Comm World() {
  return PETSC_COMM_WORLD;
}
int Rank() {
  int rank = 0;
  MPI_Comm_rank(World(), &rank);
  return rank;
}
int Size() {
  int size = 1;
  MPI_Comm_size(World(), &size);
  return size;
}

// A small deterministic generator (same stream on every rank).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed * 2862933555777941757ULL + 3037000493ULL) {}
  double Uniform(double lower, double upper) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return lower + (upper - lower) * static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

DomainSpec MakeSpec(int dim, BoundaryKind x_lower, BoundaryKind x_upper,
                    BoundaryKind y_lower = BoundaryKind::kOpen,
                    BoundaryKind y_upper = BoundaryKind::kOpen,
                    BoundaryKind z_lower = BoundaryKind::kOpen,
                    BoundaryKind z_upper = BoundaryKind::kOpen) {
  DomainSpec spec;
  spec.dim = dim;
  spec.lower = {-0.5, 0.0, 1.0};
  spec.upper = {0.5, 0.8, 1.6};
  spec.boundary = {{{x_lower, x_upper}, {y_lower, y_upper}, {z_lower, z_upper}}};
  return spec;
}

// n_global particles with ids 0..n-1; this rank keeps ids with id % size == rank. Positions are
// uniform in the box widened by `overshoot` (a fraction of the length) on every side.
Particles MakeParticles(const DomainSpec& spec, int n_global, double overshoot,
                        std::uint64_t seed) {
  Particles particles;
  particles.dim = spec.dim;
  Random random(seed);
  for (int id = 0; id < n_global; ++id) {
    double position[3] = {0, 0, 0};
    for (int axis = 0; axis < spec.dim; ++axis) {
      const double length = spec.upper[axis] - spec.lower[axis];
      position[axis] = random.Uniform(spec.lower[axis] - overshoot * length,
                                      spec.upper[axis] + overshoot * length);
    }
    double velocity[3], acceleration[3];
    for (int k = 0; k < 3; ++k) velocity[k] = random.Uniform(-1, 1);
    for (int k = 0; k < 3; ++k) acceleration[k] = random.Uniform(-5, 5);
    const double mass = random.Uniform(0.5, 1.5), energy = random.Uniform(1, 2);
    if (id % Size() != Rank()) continue;
    const std::size_t i = particles.Append();
    particles.x[i] = position[0], particles.y[i] = position[1], particles.z[i] = position[2];
    particles.vx[i] = velocity[0], particles.vy[i] = velocity[1], particles.vz[i] = velocity[2];
    particles.ax[i] = acceleration[0], particles.ay[i] = acceleration[1];
    particles.az[i] = acceleration[2];
    particles.mass[i] = mass;
    particles.energy[i] = energy;
    particles.density[i] = 1000.0 + id;
    particles.smoothing_length[i] = 0.01;
    particles.material[i] = id % 3;
    particles.id[i] = id;
  }
  particles.n_owned = particles.size();
  return particles;
}

struct Record {
  std::int64_t id;
  int rank;
  double position[3], velocity[3], acceleration[3];
  double mass, energy, density;
};

Record MakeRecord(const Particles& particles, std::size_t i) {
  return Record{particles.id[i],
                Rank(),
                {particles.x[i], particles.y[i], particles.z[i]},
                {particles.vx[i], particles.vy[i], particles.vz[i]},
                {particles.ax[i], particles.ay[i], particles.az[i]},
                particles.mass[i],
                particles.energy[i],
                particles.density[i]};
}

// Every rank's particles [begin, end) on every rank, in rank order.
std::vector<Record> GatherAll(const Particles& particles, std::size_t begin, std::size_t end) {
  std::vector<Record> local;
  for (std::size_t i = begin; i < end; ++i) local.push_back(MakeRecord(particles, i));
  const int n_ranks = Size();
  int local_bytes = static_cast<int>(local.size() * sizeof(Record));
  std::vector<int> bytes(n_ranks), displacement(n_ranks, 0);
  MPI_Allgather(&local_bytes, 1, MPI_INT, bytes.data(), 1, MPI_INT, World());
  for (int r = 1; r < n_ranks; ++r) displacement[r] = displacement[r - 1] + bytes[r - 1];
  std::vector<Record> all((displacement[n_ranks - 1] + bytes[n_ranks - 1]) / sizeof(Record));
  MPI_Allgatherv(local.data(), local_bytes, MPI_BYTE, all.data(), bytes.data(), displacement.data(),
                 MPI_BYTE, World());
  return all;
}

// Reference transforms, written independently of the domain module: per axis the identity,
// the shifts by +-L on a periodic axis, and the mirrors at wall/symmetry sides.
// Image codes per axis: 0 identity, 1 +L, 2 -L, 3 mirror at lower, 4 mirror at upper.
std::vector<std::array<int, 3>> AllImages(const DomainSpec& spec) {
  std::vector<int> options[3];
  for (int axis = 0; axis < 3; ++axis) {
    options[axis].push_back(0);
    if (axis >= spec.dim) continue;
    if (spec.boundary[axis][0] == BoundaryKind::kPeriodic) {
      options[axis].push_back(1);
      options[axis].push_back(2);
    }
    for (int side = 0; side < 2; ++side) {
      const BoundaryKind kind = spec.boundary[axis][side];
      if (kind == BoundaryKind::kWall || kind == BoundaryKind::kSymmetry) {
        options[axis].push_back(3 + side);
      }
    }
  }
  std::vector<std::array<int, 3>> images;
  for (int a : options[0]) {
    for (int b : options[1]) {
      for (int c : options[2]) images.push_back({a, b, c});
    }
  }
  return images;
}

Record Transformed(const DomainSpec& spec, Record record, const std::array<int, 3>& image) {
  for (int axis = 0; axis < 3; ++axis) {
    const double length = spec.upper[axis] - spec.lower[axis];
    switch (image[axis]) {
      case 1:
        record.position[axis] += length;
        break;
      case 2:
        record.position[axis] -= length;
        break;
      case 3:
      case 4: {
        const double wall = image[axis] == 3 ? spec.lower[axis] : spec.upper[axis];
        record.position[axis] = 2.0 * wall - record.position[axis];
        record.velocity[axis] = -record.velocity[axis];
        record.acceleration[axis] = -record.acceleration[axis];
        break;
      }
      default:
        break;
    }
  }
  return record;
}

double DistanceToBox(const DomainSpec& spec, const double* point,
                     const std::array<double, 3>& lower, const std::array<double, 3>& upper) {
  double sum = 0.0;
  for (int axis = 0; axis < spec.dim; ++axis) {
    const double gap =
        std::max(0.0, std::max(lower[axis] - point[axis], point[axis] - upper[axis]));
    sum += gap * gap;
  }
  return std::sqrt(sum);
}

double Distance(const DomainSpec& spec, const double* a, const double* b) {
  double sum = 0.0;
  for (int axis = 0; axis < spec.dim; ++axis) sum += (a[axis] - b[axis]) * (a[axis] - b[axis]);
  return std::sqrt(sum);
}

bool ById(const Record& a, const Record& b) {
  return std::tie(a.id, a.position[0], a.position[1], a.position[2]) <
         std::tie(b.id, b.position[0], b.position[1], b.position[2]);
}

// The ghosts this rank must have: images (and remote originals) within `width` of its region.
std::vector<Record> ExpectedGhosts(const Domain& domain, const std::vector<Record>& all_owned,
                                   double width) {
  std::array<double, 3> lower, upper;
  domain.RankRegion(domain.rank(), true, &lower, &upper);
  std::vector<Record> expected;
  for (const Record& record : all_owned) {
    for (const auto& image : AllImages(domain.spec())) {
      const bool identity = image[0] == 0 && image[1] == 0 && image[2] == 0;
      if (identity && record.rank == domain.rank()) continue;
      const Record moved = Transformed(domain.spec(), record, image);
      if (DistanceToBox(domain.spec(), moved.position, lower, upper) <= width) {
        expected.push_back(moved);
      }
    }
  }
  std::sort(expected.begin(), expected.end(), ById);
  return expected;
}

void ExpectSameRecords(const std::vector<Record>& actual, const std::vector<Record>& expected,
                       const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what << " on rank " << Rank();
  for (std::size_t k = 0; k < actual.size(); ++k) {
    ASSERT_EQ(actual[k].id, expected[k].id) << what << " entry " << k;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(actual[k].position[axis], expected[k].position[axis])
          << what << " id " << actual[k].id;
      EXPECT_EQ(actual[k].velocity[axis], expected[k].velocity[axis])
          << what << " id " << actual[k].id;
      EXPECT_EQ(actual[k].acceleration[axis], expected[k].acceleration[axis])
          << what << " id " << actual[k].id;
    }
    EXPECT_EQ(actual[k].mass, expected[k].mass);
    EXPECT_EQ(actual[k].density, expected[k].density);
  }
}

struct Scenario {
  std::string name;
  DomainSpec spec;
  int n_global;
  double width;
};

std::vector<Scenario> GhostScenarios() {
  using K = BoundaryKind;
  return {
      {"1d periodic", MakeSpec(1, K::kPeriodic, K::kPeriodic), 200, 0.07},
      {"1d wall/open", MakeSpec(1, K::kWall, K::kOpen), 200, 0.07},
      // Wider than half the box, so wider than a rank's region on 2 ranks.
      {"1d periodic, wide", MakeSpec(1, K::kPeriodic, K::kPeriodic), 60, 0.6},
      {"2d periodic x, wall y", MakeSpec(2, K::kPeriodic, K::kPeriodic, K::kWall, K::kWall), 600,
       0.09},
      {"2d symmetry/open", MakeSpec(2, K::kSymmetry, K::kOpen, K::kOpen, K::kWall), 600, 0.09},
      {"3d periodic",
       MakeSpec(3, K::kPeriodic, K::kPeriodic, K::kPeriodic, K::kPeriodic, K::kPeriodic,
                K::kPeriodic),
       700, 0.12},
      {"3d mixed",
       MakeSpec(3, K::kPeriodic, K::kPeriodic, K::kWall, K::kOpen, K::kSymmetry, K::kSymmetry), 700,
       0.12},
  };
}

// The scenario's domain and this rank's particles (random stream `seed`), redistributed, with
// the ghosts within the scenario's width.
void SetUpWithGhosts(const Scenario& scenario, std::uint64_t seed, Domain* domain,
                     Particles* particles) {
  ASSERT_EQ(domain->Setup(World(), scenario.spec), 0);
  *particles = MakeParticles(scenario.spec, scenario.n_global, 0.0, seed);
  ASSERT_EQ(domain->Redistribute(particles, nullptr, true), 0);
  ASSERT_EQ(domain->BuildGhosts(particles, scenario.width), 0);
}

// Captures the message of the first PETSc error (instead of printing a traceback).
PetscErrorCode CaptureError(MPI_Comm, int, const char*, const char*, PetscErrorCode error,
                            PetscErrorType, const char* message, void* context) {
  auto* captured = static_cast<std::string*>(context);
  if (captured->empty() && message) *captured = message;
  return error;
}

std::string SetupError(const DomainSpec& spec) {
  std::string message;
  Domain domain;
  PetscPushErrorHandler(CaptureError, &message);
  const PetscErrorCode error = domain.Setup(World(), spec);
  PetscPopErrorHandler();
  return error ? message : std::string("no error");
}

TEST(Domain, SetupRejectsBadSpecs) {
  using K = BoundaryKind;
  EXPECT_EQ(SetupError(MakeSpec(2, K::kPeriodic, K::kWall)),
            "domain boundary along x is periodic at the lower side only (wall at the upper "
            "side): periodic must be on both sides");
  EXPECT_EQ(SetupError(MakeSpec(2, K::kOpen, K::kOpen, K::kOpen, K::kPeriodic)),
            "domain boundary along y is periodic at the upper side only (open at the lower "
            "side): periodic must be on both sides");
  DomainSpec inverted = MakeSpec(3, K::kOpen, K::kOpen);
  inverted.upper[2] = inverted.lower[2];
  EXPECT_EQ(SetupError(inverted),
            "domain box along z is [1., 1.]: the lower end must be below the upper end");
  DomainSpec four_d = MakeSpec(3, K::kOpen, K::kOpen);
  four_d.dim = 4;
  EXPECT_EQ(SetupError(four_d), "domain dimension 4 is not allowed: must be 1, 2 or 3");
  // Unused axes of a 1D scene are not checked.
  DomainSpec line = MakeSpec(1, K::kWall, K::kWall, K::kPeriodic, K::kOpen);
  line.upper[1] = -7.0;
  EXPECT_EQ(SetupError(line), "no error");
}

TEST(Domain, BuildGhostsRejectsWidthAboveBoxLength) {
  using K = BoundaryKind;
  Domain domain;
  ASSERT_EQ(domain.Setup(World(), MakeSpec(2, K::kPeriodic, K::kPeriodic, K::kOpen, K::kOpen)), 0);
  Particles particles = MakeParticles(domain.spec(), 10, 0.0, 1);
  ASSERT_EQ(domain.Redistribute(&particles, nullptr, true), 0);
  std::string message;
  PetscPushErrorHandler(CaptureError, &message);
  const PetscErrorCode error = domain.BuildGhosts(&particles, 1.5);
  PetscPopErrorHandler();
  EXPECT_NE(error, 0);
  EXPECT_EQ(message,
            "ghost width (kernel support, -sph_h_factor) 1.5 is not allowed: must be below the "
            "box length 1. along x (periodic/periodic boundaries): fewer particles across than "
            "the kernel spans");
}

// After Redistribute every particle is owned once, inside its rank's region, in the box (wrapped
// or reflected exactly as the boundary says), the load is balanced, and nothing is lost.
TEST(Domain, RedistributeWrapsReflectsAndBalances) {
  for (const Scenario& scenario : GhostScenarios()) {
    SCOPED_TRACE(scenario.name);
    const DomainSpec& spec = scenario.spec;
    bool any_open = false;
    for (int axis = 0; axis < spec.dim; ++axis) {
      any_open |= spec.boundary[axis][0] == BoundaryKind::kOpen ||
                  spec.boundary[axis][1] == BoundaryKind::kOpen;
    }
    Domain domain;
    ASSERT_EQ(domain.Setup(World(), spec), 0);
    // Start a little outside the box (wrapped/reflected by Redistribute) unless a side is open.
    Particles particles = MakeParticles(spec, scenario.n_global, any_open ? 0.0 : 0.2, 7);
    const std::vector<Record> before = GatherAll(particles, 0, particles.n_owned);
    Budget lost;
    ASSERT_EQ(domain.Redistribute(&particles, &lost, true), 0);
    EXPECT_EQ(particles.n_owned, particles.size());
    EXPECT_EQ(lost.mass, 0.0);

    std::array<double, 3> lower, upper;
    domain.RankRegion(domain.rank(), true, &lower, &upper);
    for (std::size_t i = 0; i < particles.n_owned; ++i) {
      const double position[3] = {particles.x[i], particles.y[i], particles.z[i]};
      for (int axis = 0; axis < spec.dim; ++axis) {
        EXPECT_GE(position[axis], lower[axis]);
        EXPECT_LE(position[axis], upper[axis]);
        EXPECT_GE(position[axis], spec.lower[axis]);
        EXPECT_LE(position[axis], spec.upper[axis]);
      }
      EXPECT_EQ(domain.OwnerOf(position[0], position[1], position[2]), domain.rank());
    }

    std::vector<Record> after = GatherAll(particles, 0, particles.n_owned);
    ASSERT_EQ(after.size(), before.size());
    std::sort(after.begin(), after.end(),
              [](const Record& a, const Record& b) { return a.id < b.id; });
    double mass_before = 0.0, mass_after = 0.0;
    for (std::size_t k = 0; k < after.size(); ++k) {
      ASSERT_EQ(after[k].id, static_cast<std::int64_t>(k));  // each id exactly once
      const Record& old = before[std::find_if(before.begin(), before.end(),
                                              [k](const Record& r) { return r.id == (int)k; }) -
                                 before.begin()];
      mass_before += old.mass, mass_after += after[k].mass;
      for (int axis = 0; axis < spec.dim; ++axis) {
        const double lo = spec.lower[axis], hi = spec.upper[axis], length = hi - lo;
        double expected = old.position[axis], velocity = old.velocity[axis];
        if (spec.boundary[axis][0] == BoundaryKind::kPeriodic) {
          if (expected < lo) expected += length;
          if (expected >= hi) expected -= length;
        } else if (expected < lo || expected > hi) {
          expected = expected < lo ? 2 * lo - expected : 2 * hi - expected;
          velocity = -velocity;
        }
        EXPECT_NEAR(after[k].position[axis], expected, 1e-14) << "id " << k << " axis " << axis;
        EXPECT_EQ(after[k].velocity[axis], velocity) << "id " << k << " axis " << axis;
      }
    }
    EXPECT_EQ(mass_after, mass_before);

    // Balance: owned counts within the 1.1 tolerance (exact halves for random positions).
    const long long owned = static_cast<long long>(particles.n_owned);
    long long largest = 0;
    MPI_Allreduce(&owned, &largest, 1, MPI_LONG_LONG, MPI_MAX, World());
    EXPECT_LE(largest * Size(), 1.1 * scenario.n_global);
    EXPECT_LE(largest, (scenario.n_global + Size() - 1) / Size());
  }
}

TEST(Domain, RedistributeIsDeterministicAndRestartable) {
  using K = BoundaryKind;
  const DomainSpec spec =
      MakeSpec(3, K::kPeriodic, K::kPeriodic, K::kWall, K::kWall, K::kOpen, K::kOpen);
  Domain first, second;
  ASSERT_EQ(first.Setup(World(), spec), 0);
  ASSERT_EQ(second.Setup(World(), spec), 0);
  Particles a = MakeParticles(spec, 500, 0.0, 11), b = MakeParticles(spec, 500, 0.0, 11);
  ASSERT_EQ(first.Redistribute(&a, nullptr, true), 0);
  ASSERT_EQ(second.Redistribute(&b, nullptr, true), 0);
  ASSERT_EQ(a.id, b.id);  // same particles, same order
  // A third domain restored from the state keeps the cuts without rebalancing.
  Domain restored;
  ASSERT_EQ(restored.Setup(World(), spec), 0);
  ASSERT_EQ(restored.LoadState(first.SaveState()), 0);
  EXPECT_EQ(restored.region_lower(), first.region_lower());
  EXPECT_EQ(restored.region_upper(), first.region_upper());
  Particles c = a;
  ASSERT_EQ(restored.Redistribute(&c, nullptr, false), 0);
  EXPECT_EQ(c.id, a.id);
  EXPECT_EQ(restored.SaveState(), first.SaveState());
}

TEST(Domain, GhostsMatchBruteForce) {
  for (const Scenario& scenario : GhostScenarios()) {
    SCOPED_TRACE(scenario.name);
    Domain domain;
    Particles particles;
    ASSERT_NO_FATAL_FAILURE(SetUpWithGhosts(scenario, 3, &domain, &particles));
    const std::vector<Record> all_owned = GatherAll(particles, 0, particles.n_owned);
    std::vector<Record> ghosts;
    for (std::size_t g = particles.n_owned; g < particles.size(); ++g) {
      ghosts.push_back(MakeRecord(particles, g));
    }
    std::sort(ghosts.begin(), ghosts.end(), ById);
    const std::vector<Record> expected = ExpectedGhosts(domain, all_owned, scenario.width);
    EXPECT_GT(expected.size(), 0u);
    ExpectSameRecords(ghosts, expected, scenario.name);
  }
}

// For each owned particle the neighbours within r among owned + ghosts are exactly those among
// all particles of all ranks and all their images.
TEST(Domain, NeighbourCountsAcrossRanksMatchBruteForce) {
  for (const Scenario& scenario : GhostScenarios()) {
    SCOPED_TRACE(scenario.name);
    const DomainSpec& spec = scenario.spec;
    Domain domain;
    Particles particles;
    ASSERT_NO_FATAL_FAILURE(SetUpWithGhosts(scenario, 5, &domain, &particles));
    const double radius = scenario.width;
    const std::vector<Record> all_owned = GatherAll(particles, 0, particles.n_owned);
    const auto images = AllImages(spec);
    long long total_neighbours = 0;
    for (std::size_t i = 0; i < particles.n_owned; ++i) {
      const double position[3] = {particles.x[i], particles.y[i], particles.z[i]};
      int local = 0, global = 0;
      for (std::size_t j = 0; j < particles.size(); ++j) {
        if (j == i) continue;
        const double other[3] = {particles.x[j], particles.y[j], particles.z[j]};
        local += Distance(spec, position, other) < radius;
      }
      for (const Record& record : all_owned) {
        for (const auto& image : images) {
          const bool identity = image[0] == 0 && image[1] == 0 && image[2] == 0;
          if (identity && record.id == particles.id[i]) continue;
          const Record moved = Transformed(spec, record, image);
          global += Distance(spec, position, moved.position) < radius;
        }
      }
      ASSERT_EQ(local, global) << "particle id " << particles.id[i];
      total_neighbours += local;
    }
    EXPECT_GT(total_neighbours, 0);
  }
}

TEST(Domain, OpenBoundaryRemovesParticlesIntoTheLostBudget) {
  using K = BoundaryKind;
  const DomainSpec spec = MakeSpec(2, K::kOpen, K::kOpen, K::kWall, K::kOpen);
  Domain domain;
  ASSERT_EQ(domain.Setup(World(), spec), 0);
  Particles particles = MakeParticles(spec, 800, 0.25, 9);
  // Brute force over all ranks: which particles end outside an open side (after reflection at
  // the lower y wall), and what they carry.
  Budget expected;
  long long n_removed = 0;
  double mass_total = 0.0;
  for (const Record& record : GatherAll(particles, 0, particles.n_owned)) {
    mass_total += record.mass;
    double y = record.position[1];
    if (y < spec.lower[1]) y = 2 * spec.lower[1] - y;
    const bool outside = record.position[0] < spec.lower[0] || record.position[0] > spec.upper[0] ||
                         y > spec.upper[1];
    if (!outside) continue;
    ++n_removed;
    const double speed_squared = record.velocity[0] * record.velocity[0] +
                                 record.velocity[1] * record.velocity[1] +
                                 record.velocity[2] * record.velocity[2];
    expected.mass += record.mass;
    for (int k = 0; k < 3; ++k) expected.momentum[k] += record.mass * record.velocity[k];
    expected.kinetic_energy += 0.5 * record.mass * speed_squared;
    expected.internal_energy += record.mass * record.energy;
  }
  ASSERT_GT(n_removed, 100);
  Budget lost;
  ASSERT_EQ(domain.Redistribute(&particles, &lost, true), 0);
  double local[6] = {lost.mass,        lost.momentum[0],    lost.momentum[1],
                     lost.momentum[2], lost.kinetic_energy, lost.internal_energy};
  double global[6];
  MPI_Allreduce(local, global, 6, MPI_DOUBLE, MPI_SUM, World());
  const double wanted[6] = {expected.mass,           expected.momentum[0],
                            expected.momentum[1],    expected.momentum[2],
                            expected.kinetic_energy, expected.internal_energy};
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(global[k], wanted[k], 1e-12 * std::abs(wanted[k]) + 1e-12);
  const std::vector<Record> remaining = GatherAll(particles, 0, particles.n_owned);
  EXPECT_EQ(static_cast<long long>(remaining.size()), 800 - n_removed);
  double mass_remaining = 0.0;
  for (const Record& record : remaining) mass_remaining += record.mass;
  EXPECT_NEAR(mass_remaining + global[0], mass_total, 1e-12 * mass_total);
}

// A half list that holds each pair with a translated ghost in one row only
// (ListTranslatedPairsOnce), with the ghosts' j-side entries added back to their sources
// (AddGhostsToSources), gives every owned particle the pair sums and maxima of the list that
// holds such pairs in both rows; with fewer listed pairs wherever there are translated ghosts.
// The pair terms are (width - r) * (1 + id_j / n) and their maximum (width - r) id_j: they differ
// by round-off only (another order of the sums; a pair's r computed from the other side of the
// boundary, x_i - (x_k + L) for (x_i - L) - x_k). Covers halos, periodic images, a particle paired
// with its own images (the wide case), and mirrors next to periodic images.
TEST(Domain, TranslatedPairsOnceGiveTheSameSums) {
  for (const Scenario& scenario : GhostScenarios()) {
    SCOPED_TRACE(scenario.name);
    Domain domain;
    Particles particles;
    ASSERT_NO_FATAL_FAILURE(SetUpWithGhosts(scenario, 17, &domain, &particles));
    const double h = particles.smoothing_length[0], radius_factor = scenario.width / h;
    NeighbourList both_rows, once;
    BuildNeighbourList(particles, radius_factor, true, &both_rows);
    once = both_rows;
    const std::vector<GhostKind> kinds = domain.ghost_kinds();
    const bool translated = std::any_of(kinds.begin(), kinds.end(),
                                        [](GhostKind kind) { return kind != GhostKind::kMirror; });
    ListTranslatedPairsOnce(particles, kinds, &once);
    // Pair sums over a list: the i side always, the j side on owned j (both rows) or on every j
    // (once, then back to the sources).
    auto sums = [&](const NeighbourList& list, bool j_side_on_ghosts, std::vector<double>* sum,
                    std::vector<double>* maximum) {
      sum->assign(particles.size(), 0.0);
      maximum->assign(particles.size(), 0.0);
      for (std::size_t i = 0; i < particles.n_owned; ++i) {
        for (std::int64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
          const std::size_t j = static_cast<std::size_t>(list.indices[k]);
          const double dx = particles.x[i] - particles.x[j], dy = particles.y[i] - particles.y[j],
                       dz = particles.z[i] - particles.z[j];
          const double term = scenario.width - std::sqrt(dx * dx + dy * dy + dz * dz);
          const double scale = 1.0 / scenario.n_global;
          (*sum)[i] += term * (1.0 + scale * static_cast<double>(particles.id[j]));
          (*maximum)[i] = std::max((*maximum)[i], term * static_cast<double>(particles.id[j]));
          if (j < particles.n_owned || j_side_on_ghosts) {
            (*sum)[j] += term * (1.0 + scale * static_cast<double>(particles.id[i]));
            (*maximum)[j] = std::max((*maximum)[j], term * static_cast<double>(particles.id[i]));
          }
        }
      }
    };
    std::vector<double> sum_both, max_both, sum_once, max_once;
    sums(both_rows, false, &sum_both, &max_both);
    sums(once, true, &sum_once, &max_once);
    ASSERT_EQ(domain.AddGhostsToSources({&sum_once}, {&max_once}), 0);
    for (std::size_t i = 0; i < particles.n_owned; ++i) {
      ASSERT_NEAR(sum_once[i], sum_both[i], 1e-13 * std::abs(sum_both[i]) + 1e-300)
          << "particle id " << particles.id[i];
      ASSERT_NEAR(max_once[i], max_both[i], 1e-13 * max_both[i])
          << "particle id " << particles.id[i];
    }
    long long listed[2] = {static_cast<long long>(both_rows.n_pairs()),
                           static_cast<long long>(once.n_pairs())};
    MPI_Allreduce(MPI_IN_PLACE, listed, 2, MPI_LONG_LONG, MPI_SUM, World());
    int any_translated = translated ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &any_translated, 1, MPI_INT, MPI_MAX, World());
    if (any_translated) {
      EXPECT_LT(listed[1], listed[0]);
    } else {
      EXPECT_EQ(listed[1], listed[0]);
    }
  }
}

// RefreshGhosts after owned particles change gives what a fresh BuildGhosts gives, in the same
// order (the moves are too small to change which particles are ghosts).
TEST(Domain, RefreshGhostsEqualsFreshBuild) {
  for (const Scenario& scenario : GhostScenarios()) {
    SCOPED_TRACE(scenario.name);
    Domain domain;
    Particles particles;
    ASSERT_NO_FATAL_FAILURE(SetUpWithGhosts(scenario, 13, &domain, &particles));
    for (std::size_t i = 0; i < particles.n_owned; ++i) {
      particles.x[i] += 1e-9 * std::sin(1.0 * i);
      if (scenario.spec.dim > 1) particles.y[i] -= 1e-9 * std::cos(2.0 * i);
      particles.vx[i] += 0.25, particles.vy[i] -= 0.5, particles.vz[i] *= 2.0;
      particles.ax[i] *= -3.0, particles.density[i] += 7.0, particles.energy[i] *= 1.5;
    }
    Particles fresh = particles;
    ASSERT_EQ(domain.RefreshGhosts(&particles), 0);
    Domain other;
    ASSERT_EQ(other.Setup(World(), scenario.spec), 0);
    ASSERT_EQ(other.LoadState(domain.SaveState()), 0);
    ASSERT_EQ(other.BuildGhosts(&fresh, scenario.width), 0);
    ASSERT_EQ(fresh.size(), particles.size());
    bool identical = true;
    fresh.ForEachField([&](const char* name, auto& field) {
      particles.ForEachField([&](const char* other_name, auto& other_field) {
        if (std::string(name) != other_name) return;
        for (std::size_t k = 0; k < field.size(); ++k) {
          if (static_cast<double>(field[k]) != static_cast<double>(other_field[k])) {
            identical = false;
            ADD_FAILURE() << "field " << name << " differs at " << k;
            return;
          }
        }
      });
    });
    EXPECT_TRUE(identical);
  }
}

// The cuts stay while max/mean load <= 1.1 and are recomputed (without being asked) beyond it.
TEST(Domain, RebalancesOnlyBeyondTheImbalanceTolerance) {
  using K = BoundaryKind;
  const DomainSpec spec = MakeSpec(2, K::kPeriodic, K::kPeriodic, K::kPeriodic, K::kPeriodic);
  Domain domain;
  ASSERT_EQ(domain.Setup(World(), spec), 0);
  const int n_global = 2000;
  Particles particles = MakeParticles(spec, n_global, 0.0, 21);
  ASSERT_EQ(domain.Redistribute(&particles, nullptr, true), 0);
  const std::vector<double> balanced = domain.SaveState();
  auto largest_share = [&]() {
    const long long owned = static_cast<long long>(particles.n_owned);
    long long largest = 0;
    MPI_Allreduce(&owned, &largest, 1, MPI_LONG_LONG, MPI_MAX, World());
    return static_cast<double>(largest) * Size() / n_global;
  };
  // A small uniform shift (periodic) moves few particles across the cuts: cuts kept.
  for (std::size_t i = 0; i < particles.n_owned; ++i) particles.x[i] += 0.004;
  ASSERT_EQ(domain.Redistribute(&particles, nullptr, false), 0);
  EXPECT_EQ(domain.SaveState(), balanced);
  EXPECT_LE(largest_share(), Domain::kImbalanceTolerance);
  // Squeezing every particle into a quarter of the box unbalances the old cuts: recomputed.
  for (std::size_t i = 0; i < particles.n_owned; ++i) {
    particles.x[i] = spec.lower[0] + 0.25 * (particles.x[i] - spec.lower[0]);
    particles.y[i] = spec.lower[1] + 0.25 * (particles.y[i] - spec.lower[1]);
  }
  ASSERT_EQ(domain.Redistribute(&particles, nullptr, false), 0);
  if (Size() > 1) {
    EXPECT_NE(domain.SaveState(), balanced);
  }
  EXPECT_LE(largest_share(), Domain::kImbalanceTolerance);
  EXPECT_LE(largest_share() * n_global / Size(), std::ceil(1.0 * n_global / Size()));
}

// The cuts depend on the set of positions only: all particles starting on rank 0 (the others
// empty) give the same decomposition and the same owned ids as an even initial spread.
TEST(Domain, CutsDoNotDependOnTheInitialSpread) {
  using K = BoundaryKind;
  const DomainSpec spec =
      MakeSpec(3, K::kPeriodic, K::kPeriodic, K::kWall, K::kWall, K::kOpen, K::kOpen);
  Domain spread, gathered;
  ASSERT_EQ(spread.Setup(World(), spec), 0);
  ASSERT_EQ(gathered.Setup(World(), spec), 0);
  Particles a = MakeParticles(spec, 900, 0.0, 31);
  Particles b = a;
  // Move every particle to rank 0 (gather through the test helper).
  const std::vector<Record> all = GatherAll(a, 0, a.n_owned);
  b.Resize(0);
  b.n_owned = 0;
  if (Rank() == 0) {
    for (const Record& record : all) {
      const std::size_t i = b.Append();
      b.x[i] = record.position[0], b.y[i] = record.position[1], b.z[i] = record.position[2];
      b.mass[i] = record.mass;
      b.id[i] = record.id;
    }
    b.n_owned = b.size();
  }
  ASSERT_EQ(spread.Redistribute(&a, nullptr, true), 0);
  ASSERT_EQ(gathered.Redistribute(&b, nullptr, true), 0);
  EXPECT_EQ(spread.SaveState(), gathered.SaveState());
  std::vector<std::int64_t> ids_a(a.id.begin(), a.id.end()), ids_b(b.id.begin(), b.id.end());
  std::sort(ids_a.begin(), ids_a.end());
  std::sort(ids_b.begin(), ids_b.end());
  EXPECT_EQ(ids_a, ids_b);
}

// RefreshGhostFields updates the named fields (transformed like a full refresh) and leaves the
// others as they were.
TEST(Domain, RefreshGhostFieldsUpdatesOnlyTheNamedFields) {
  for (const Scenario& scenario : GhostScenarios()) {
    SCOPED_TRACE(scenario.name);
    Domain domain;
    ASSERT_EQ(domain.Setup(World(), scenario.spec), 0);
    Particles particles = MakeParticles(scenario.spec, scenario.n_global, 0.0, 17);
    ASSERT_EQ(domain.Redistribute(&particles, nullptr, true), 0);
    ASSERT_EQ(domain.BuildGhosts(&particles, scenario.width), 0);
    const Particles before = particles;
    for (std::size_t i = 0; i < particles.n_owned; ++i) {
      particles.x[i] += 1e-9 * std::cos(3.0 * i);
      particles.vx[i] -= 0.75, particles.ax[i] += 2.0;
      particles.density[i] *= 1.25, particles.energy[i] += 3.0;
    }
    Particles full = particles;
    ASSERT_EQ(domain.RefreshGhostFields(&particles, {"density", "x", "vx"}), 0);
    ASSERT_EQ(domain.RefreshGhosts(&full), 0);
    ASSERT_GT(particles.n_ghost(), 0u);
    for (std::size_t g = particles.n_owned; g < particles.size(); ++g) {
      EXPECT_EQ(particles.density[g], full.density[g]);
      EXPECT_EQ(particles.x[g], full.x[g]);
      EXPECT_EQ(particles.vx[g], full.vx[g]);
      EXPECT_EQ(particles.energy[g], before.energy[g]);
      EXPECT_EQ(particles.ax[g], before.ax[g]);
      EXPECT_EQ(particles.y[g], before.y[g]);
    }
  }
  Domain domain;
  ASSERT_EQ(domain.Setup(World(), MakeSpec(1, BoundaryKind::kWall, BoundaryKind::kWall)), 0);
  Particles particles = MakeParticles(domain.spec(), 50, 0.0, 2);
  ASSERT_EQ(domain.Redistribute(&particles, nullptr, true), 0);
  ASSERT_EQ(domain.BuildGhosts(&particles, 0.1), 0);
  std::string message;
  PetscPushErrorHandler(CaptureError, &message);
  const PetscErrorCode error = domain.RefreshGhostFields(&particles, {"densty"});
  PetscPopErrorHandler();
  EXPECT_NE(error, 0);
  EXPECT_EQ(message, "Domain::RefreshGhostFields: there is no particle field \"densty\"");
}

// A non-finite position on one rank stops Redistribute on every rank with the particle's id.
TEST(Domain, NonFinitePositionIsAnErrorOnEveryRank) {
  using K = BoundaryKind;
  Domain domain;
  ASSERT_EQ(domain.Setup(World(), MakeSpec(2, K::kWall, K::kWall, K::kOpen, K::kOpen)), 0);
  Particles particles = MakeParticles(domain.spec(), 40, 0.0, 4);
  ASSERT_EQ(domain.Redistribute(&particles, nullptr, true), 0);
  for (std::size_t i = 0; i < particles.n_owned; ++i) {
    if (particles.id[i] == 6) particles.y[i] = std::nan("");
  }
  std::string message;
  PetscPushErrorHandler(CaptureError, &message);
  const PetscErrorCode error = domain.Redistribute(&particles, nullptr, false);
  PetscPopErrorHandler();
  EXPECT_NE(error, 0);
  EXPECT_EQ(message, "particle 6 has a non-finite position");
}

}  // namespace
}  // namespace undex::sph
