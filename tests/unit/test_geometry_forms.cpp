// The axisymmetric (r-z rings) and spherical (r shells) forms of the SPH equations on uniform
// lattices (mirror walls at the axis and the axial ends, open at the outer radius): a uniform
// state at rest feels no force, also next to the axis and the centre, and a uniform radial
// expansion v_r = a r has the divergence (1 + k) a of its geometry (k = 1 rings, k = 2 shells),
// which only the geometric source term supplies (exactly, or next to the axis within the
// lattice's kernel moment error with the compatible axis form). Particles within 2h of the open
// outer radius (a free surface) are left out.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "materials/material_library.hpp"
#include "sph/fluid_solver.hpp"

namespace undex::sph {
namespace {

constexpr double kSpacing = 1e-2;
constexpr int kCellsR = 24, kCellsZ = 12;

// An ideal-gas lattice (rho 1, p 1) of rings (2D) or shells (1D) on r in [0, kCellsR dx], the
// axial range [-kCellsZ dx / 2, kCellsZ dx / 2] in 2D; radial velocity rate * r.
Particles RadialLattice(Geometry geometry, double rate) {
  Particles p;
  p.dim = geometry == Geometry::kAxisymmetric ? 2 : 1;
  p.geometry = geometry;
  const int n_z = p.dim == 2 ? kCellsZ : 1;
  for (int j = 0; j < n_z; ++j) {
    for (int i = 0; i < kCellsR; ++i) {
      const std::size_t k = p.Append();
      p.x[k] = (i + 0.5) * kSpacing;
      p.y[k] = p.dim == 2 ? (j + 0.5 - 0.5 * n_z) * kSpacing : 0.0;
      p.vx[k] = rate * p.x[k];
      p.density[k] = 1.0;
      p.mass[k] = std::pow(kSpacing, p.dim) / GeometryWeight(geometry, p.x[k], kSpacing);
      p.energy[k] = 2.5;  // p = (1.4 - 1) rho e = 1
      p.material[k] = 0;
      p.id[k] = static_cast<std::int64_t>(k);
    }
  }
  p.n_owned = p.size();
  return p;
}

DomainSpec ClosedBox(Geometry geometry) {
  DomainSpec spec;
  spec.dim = geometry == Geometry::kAxisymmetric ? 2 : 1;
  spec.geometry = geometry;
  spec.lower = {0.0, -0.5 * kCellsZ * kSpacing, -0.5};
  spec.upper = {kCellsR * kSpacing, 0.5 * kCellsZ * kSpacing, 0.5};
  for (auto& sides : spec.boundary) sides = {BoundaryKind::kWall, BoundaryKind::kWall};
  spec.boundary[0][1] = BoundaryKind::kOpen;  // the outer radius (a mirror there is refused)
  return spec;
}

// The solver set up on the lattice (continuity density, h = 1.3 dx kept fixed): Setup
// evaluates and stores the initial rates.
void SetUpSolver(Geometry geometry, double rate, const materials::MaterialLibrary& materials,
                 FluidSolver* solver, AxisForm axis_form = AxisForm::kCompatible) {
  FluidOptions options;
  options.density = DensityMode::kContinuity;
  options.h_mode = SmoothingLengthMode::kFixed;
  options.axis_form = axis_form;
  solver->SetOptions(PETSC_COMM_WORLD, options);
  ASSERT_EQ(solver->Setup(&materials, ClosedBox(geometry), RadialLattice(geometry, rate)), 0);
}

class GeometryForms : public ::testing::TestWithParam<Geometry> {};

TEST_P(GeometryForms, UniformStateAtRestFeelsNoForce) {
  materials::MaterialLibrary materials;
  ASSERT_EQ(materials.SetFromOptions(PETSC_COMM_WORLD), 0);
  FluidSolver solver;
  SetUpSolver(GetParam(), 0.0, materials, &solver);
  const Particles& p = solver.particles();
  const double scale = 1.0 / kSpacing;  // p / (rho dx): the size of one unbalanced pair force
  double largest = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.x[i] > (kCellsR - 2.6) * kSpacing) continue;  // the free surface at the outer radius
    largest = std::max({largest, std::fabs(p.ax[i]), std::fabs(p.ay[i]),
                        std::fabs(p.density_rate[i]), std::fabs(p.energy_rate[i])});
  }
  std::printf("VERIFY geometry %d rest largest_rate_over_scale %.3g\n",
              static_cast<int>(GetParam()), largest / scale);
  EXPECT_LT(largest, 1e-12 * scale);
}

// The same lattice and velocities in the planar geometry have the same area masses, hence the
// same plane pair sums: the ring or shell form must add -k rho H to drho/dt with the hoop rate
// H = v_r / r = a. Exactly from 2h outwards and, with -sph_axis_form conservative, next to the
// axis as well, and always in the spherical form; within 2h of the axis of the rings the
// compatible form takes H partly from the kernel estimate of dv_r/dr (= a within the lattice's
// kernel moment error). The plane part is -rho a within that error. The energy: the rings'
// compatible form gives de/dt = (p / rho^2) drho/dt up to r = h (the energy follows the
// density's dilatation; no viscosity in an expansion); the conservative form's hoop work falls
// short there (the (1 - 2F) of docs/theory/sph.md, "Reduced dimensions"), but not next to the
// centre of the shells.
TEST_P(GeometryForms, RadialExpansionHasTheGeometricDivergence) {
  materials::MaterialLibrary materials;
  ASSERT_EQ(materials.SetFromOptions(PETSC_COMM_WORLD), 0);
  const double rate = 3.0;  // v_r = 3 r [1/s]
  for (const AxisForm axis_form : {AxisForm::kCompatible, AxisForm::kConservative}) {
    SCOPED_TRACE(axis_form == AxisForm::kCompatible ? "compatible" : "conservative");
    FluidSolver solver, plane;
    SetUpSolver(GetParam(), rate, materials, &solver, axis_form);
    Particles lattice = RadialLattice(GetParam(), rate);
    for (std::size_t i = 0; i < lattice.size(); ++i) {
      lattice.mass[i] *= GeometryWeight(GetParam(), lattice.x[i], kSpacing);  // the area mass
    }
    lattice.geometry = Geometry::kPlanar;
    DomainSpec plane_box = ClosedBox(GetParam());
    plane_box.geometry = Geometry::kPlanar;
    FluidOptions options = solver.options();
    plane.SetOptions(PETSC_COMM_WORLD, options);
    ASSERT_EQ(plane.Setup(&materials, plane_box, std::move(lattice)), 0);
    const Particles& p = solver.particles();
    const Particles& q = plane.particles();
    ASSERT_EQ(p.n_owned, q.n_owned);
    const int k = GeometryExponent(GetParam());
    const double h = 1.3 * kSpacing;
    double worst = 0.0, worst_near_axis = 0.0, worst_plane = 0.0, worst_energy = 0.0;
    int n_next_to_axis = 0, n_within_h = 0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      ASSERT_EQ(p.id[i], q.id[i]);
      if (p.x[i] > kCellsR * kSpacing - 2.0 * h) continue;   // the free surface at the outer radius
      const double expected = q.density_rate[i] - k * rate;  // rho = 1, v_r / r = rate
      const double error = std::fabs(p.density_rate[i] / expected - 1.0);
      worst_plane = std::max(worst_plane, std::fabs(q.density_rate[i] / -rate - 1.0));
      if (p.x[i] < 2.0 * h) {
        ++n_next_to_axis;
        worst_near_axis = std::max(worst_near_axis, error);
      } else {
        worst = std::max(worst, error);
      }
      if (p.x[i] < h) {
        ++n_within_h;
        const double compatible = p.pressure[i] / (p.density[i] * p.density[i]) * p.density_rate[i];
        worst_energy = std::max(worst_energy, std::fabs(p.energy_rate[i] / compatible - 1.0));
      }
    }
    std::printf(
        "VERIFY geometry %d axis_form %d expansion geometric_term_error %.3g near_axis %.3g "
        "plane_moment_error %.3g energy_vs_density_within_h %.3g\n",
        static_cast<int>(GetParam()), static_cast<int>(axis_form), worst, worst_near_axis,
        worst_plane, worst_energy);
    EXPECT_GT(n_next_to_axis, 0);
    EXPECT_GT(n_within_h, 0);
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(worst_plane, 0.03);
    if (axis_form == AxisForm::kConservative || GetParam() == Geometry::kSpherical) {
      // The exact hoop rate; the energy correction reaches the hoop work next to the centre of
      // the shells (even weight) but not next to the axis of the rings.
      EXPECT_LT(worst_near_axis, 1e-12);
      if (GetParam() == Geometry::kSpherical) {
        EXPECT_LT(worst_energy, 0.03);
      } else {
        EXPECT_GT(worst_energy, 0.1);
      }
    } else {
      EXPECT_LT(worst_near_axis, 0.03);
      EXPECT_LT(worst_energy, 1e-12);
    }
  }
}

// The weight is 1 / (c r^k) from h/4 outwards, so the lattice (first column at r = dx/2 with
// h = 1.3 dx) is untouched, and holds its h/4 value closer to the axis: a particle on the axis
// gets a finite area mass, not 1 / (c 1e-9 h)^k.
TEST_P(GeometryForms, WeightIsBoundedNextToTheAxis) {
  const Geometry geometry = GetParam();
  const int k = GeometryExponent(geometry);
  const double c = geometry == Geometry::kAxisymmetric ? 2.0 * M_PI : 4.0 * M_PI;
  const double h = 1.3 * kSpacing;
  for (const double r : {0.5 * kSpacing, 0.3 * h, 0.25 * h, 3.0 * kSpacing}) {
    EXPECT_NEAR(GeometryWeight(geometry, r, h) * c * std::pow(r, k), 1.0, 1e-14) << r;
  }
  const double at_floor = GeometryWeight(geometry, 0.25 * h, h);
  for (const double r : {0.0, 1e-9 * h, 0.1 * h, -0.2 * h}) {
    EXPECT_EQ(GeometryWeight(geometry, r, h), at_floor) << r;
  }
}

INSTANTIATE_TEST_SUITE_P(RingsAndShells, GeometryForms,
                         ::testing::Values(Geometry::kAxisymmetric, Geometry::kSpherical));

}  // namespace
}  // namespace undex::sph
