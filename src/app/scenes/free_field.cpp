// The free-field explosion scene (-scene free_field): a JWL charge (sphere, cylinder or slab,
// given by mass or radius) with its detonation (programmed burn from a point, line or plane, or
// instantaneous) in a box of water at rest, on one lattice of spacing -sph_dx, in 1, 2 or 3 D.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "app/scenes/scene_builders.hpp"
#include "core/options.hpp"
#include "materials/jwl.hpp"
#include "materials/mie_gruneisen.hpp"
#include "materials/tait.hpp"
#include "materials/water_polynomial.hpp"
#include "sph/detonation.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/kernels.hpp"

namespace undex::scenes {
namespace {

enum class ChargeShape : int { kSphere = 0, kCylinder = 1, kSlab = 2 };
enum class Detonation : int { kPoint = 0, kLine = 1, kPlane = 2, kInstantaneous = 3 };

const char* const kShapeNames[] = {"sphere", "cylinder", "slab"};
const char* const kDetonationNames[] = {"point", "line", "plane", "instantaneous"};
const char* const kBoundaryNames[] = {"open", "wall"};
const char* const kSymmetryNames[] = {"none", "axisymmetric", "spherical"};

constexpr double kPi = 3.14159265358979323846;
constexpr long long kMaxLatticePoints = 50000000;

struct Charge {
  ChargeShape shape = ChargeShape::kSphere;
  double center[3] = {0, 0, 0};
  double radius = 0.0;
  double half_length = 0.0;  // cylinder (3D): half its length along z
  int dim = 3;
  // The cylinder's axis: z in 3D, y (the symmetry axis) when axisymmetric; -1: none (2D planar,
  // where the cylinder is a disc).
  int cylinder_axis = 2;
  // Inside: the slab |x - cx| <= r; the sphere (a disc in 2D); the cylinder along its axis, of
  // length 2 half_length (a disc in 2D). Only the active coordinates count.
  bool Contains(const double x[3], double tolerance = 0.0) const {
    const double r = radius + tolerance;
    double d[3] = {0, 0, 0};
    for (int axis = 0; axis < dim; ++axis) d[axis] = x[axis] - center[axis];
    const double dx = d[0], dy = d[1], dz = d[2];
    switch (shape) {
      case ChargeShape::kSlab:
        return std::fabs(dx) <= r;
      case ChargeShape::kCylinder: {
        if (cylinder_axis < 0) return dx * dx + dy * dy <= r * r;
        if (std::fabs(d[cylinder_axis]) > half_length + tolerance) return false;
        const double radial2 = dx * dx + dy * dy + dz * dz - d[cylinder_axis] * d[cylinder_axis];
        return radial2 <= r * r;
      }
      case ChargeShape::kSphere:
      default:
        return dx * dx + dy * dy + dz * dz <= r * r;
    }
  }
  // Half-extent along an active axis (the slab spans the box in y and z).
  double HalfExtent(int axis) const {
    if (shape == ChargeShape::kSlab) return axis == 0 ? radius : 0.0;
    if (shape == ChargeShape::kCylinder && axis == cylinder_axis) return half_length;
    return radius;
  }
};

// The radius of a charge of `mass` (kg in 3D, kg/m in 2D, kg/m^2 for a slab or in 1D) at density
// rho0; aspect = length / diameter of a 3D cylinder.
double RadiusFromMass(ChargeShape shape, int dim, double mass, double rho0, double aspect) {
  if (shape == ChargeShape::kSlab || dim == 1) return mass / (2.0 * rho0);
  if (dim == 2) return std::sqrt(mass / (kPi * rho0));
  if (shape == ChargeShape::kCylinder) return std::cbrt(mass / (2.0 * kPi * aspect * rho0));
  return std::cbrt(3.0 * mass / (4.0 * kPi * rho0));
}

// The reference density rho0 of a water EOS (the water starts there, at the ambient pressure);
// false for other EOS types.
bool WaterReferenceDensity(const materials::EquationOfState& eos, double* rho0) {
  if (const auto* polynomial = dynamic_cast<const materials::WaterPolynomial*>(&eos)) {
    *rho0 = polynomial->constants().rho0;
  } else if (const auto* mie = dynamic_cast<const materials::MieGruneisen*>(&eos)) {
    *rho0 = mie->constants().rho0;
  } else if (const auto* tait = dynamic_cast<const materials::Tait*>(&eos)) {
    *rho0 = tait->constants().rho0;
  } else {
    return false;
  }
  return true;
}

// S = dx^d sum over the lattice Z^d (spacing dx) of W(|k| dx, h) with h = h_over_dx dx, self
// included: a uniform lattice of particles of mass rho dx^d has the summation density S rho.
double LatticeKernelSum(const sph::Kernel& kernel, double h_over_dx) {
  const int reach = static_cast<int>(std::ceil(sph::kKernelSupport * h_over_dx));
  const int reach_y = kernel.dim > 1 ? reach : 0, reach_z = kernel.dim > 2 ? reach : 0;
  double sum = 0.0;
  for (int k = -reach_z; k <= reach_z; ++k) {
    for (int j = -reach_y; j <= reach_y; ++j) {
      for (int i = -reach; i <= reach; ++i) {
        sum += kernel.Value(std::sqrt(double(i * i + j * j + k * k)), h_over_dx);
      }
    }
  }
  return sum;
}

// The mass factor 1/S that makes the summation density of the lattice equal the material's
// density, with h = eta (m/rho)^(1/d) of the corrected mass (a fixed point, converged in a few
// passes: S depends weakly on h).
double LatticeMassFactor(const sph::Kernel& kernel, double eta) {
  double factor = 1.0;
  for (int pass = 0; pass < 8; ++pass) {
    factor = 1.0 / LatticeKernelSum(kernel, eta * std::pow(factor, 1.0 / kernel.dim));
  }
  return factor;
}

PetscErrorCode ReadTriple(MPI_Comm comm, PetscOptionItems* items, const char* option,
                          const char* help, double value[3], PetscBool* set) {
  PetscReal buffer[3] = {value[0], value[1], value[2]};
  PetscInt n = 3;
  PetscOptionItems* PetscOptionsObject = items;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsRealArray(option, help, nullptr, buffer, &n, set));
  PetscCheck(!*set || n == 3, comm, PETSC_ERR_USER_INPUT,
             "-charge_%s needs 3 components x,y,z, got %d", option + 1, static_cast<int>(n));
  for (int k = 0; k < 3; ++k) value[k] = buffer[k];
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode CreateFreeField(MPI_Comm comm, const materials::MaterialLibrary& materials,
                               FluidScene* scene, ChargeUnderPlate* under_plate) {
  PetscInt dim = 3, shape = 0, detonation = 0, n_box = 6, n_boundary = 6, symmetry = 0;
  PetscBool dim_set = PETSC_FALSE;
  PetscReal mass = 0.0, radius = 0.0, aspect = 1.0, spacing = 0.0, ambient = 101325.0;
  PetscReal box[6] = {0, 0, 0, 0, 0, 0};
  PetscBool mass_set = PETSC_FALSE, radius_set = PETSC_FALSE, box_set = PETSC_FALSE;
  PetscBool spacing_set = PETSC_FALSE, point_set = PETSC_FALSE, direction_set = PETSC_FALSE;
  PetscBool center_set = PETSC_FALSE, help = PETSC_FALSE, hydrostatic = PETSC_FALSE;
  char charge_material[64] = "tnt", water_material[64] = "water", air_material[64] = "air";
  PetscReal air_layer = 0.0, air_density = 1.2;
  char* boundary_text[6] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
  double center[3] = {0, 0, 0}, point[3] = {0, 0, 0}, direction[3] = {1, 0, 0};
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "scene_", "Scene geometry", nullptr);
  PetscCall(PetscOptionsInt("-dim", "Dimension of the free_field scene: 1, 2 or 3 (planar)",
                            nullptr, dim, &dim, &dim_set));
  PetscCall(PetscOptionsEList("-symmetry",
                              "free_field geometry: none (planar, -scene_dim), axisymmetric (2D "
                              "r-z, x = r, y = the axis) or spherical (1D, x = r)",
                              nullptr, kSymmetryNames, 3, kSymmetryNames[symmetry], &symmetry,
                              nullptr));
  PetscOptionsEnd();
  const auto geometry = static_cast<sph::Geometry>(symmetry);
  const bool curvilinear = geometry != sph::Geometry::kPlanar;
  if (curvilinear) {
    const PetscInt implied = geometry == sph::Geometry::kAxisymmetric ? 2 : 1;
    PetscCheck(!dim_set || dim == implied, comm, PETSC_ERR_USER_INPUT,
               "-scene_dim %d is not allowed with -scene_symmetry %s: that geometry is %dD",
               static_cast<int>(dim), kSymmetryNames[symmetry], static_cast<int>(implied));
    dim = implied;
  }
  PetscOptionsBegin(comm, "charge_", "Explosive charge (free_field scene)", nullptr);
  PetscCall(PetscOptionsString("-material", "Charge material (a JWL material)", nullptr,
                               charge_material, charge_material, sizeof(charge_material), nullptr));
  PetscCall(PetscOptionsEList("-shape",
                              "Charge shape: sphere (a disc in 2D), cylinder along z, slab "
                              "|x - cx| <= r (the 1D charge)",
                              nullptr, kShapeNames, 3, kShapeNames[shape], &shape, nullptr));
  PetscCall(PetscOptionsReal("-mass",
                             "Charge mass [kg; kg/m in 2D; kg/m^2 for a slab or in 1D] (give "
                             "this or -charge_radius)",
                             nullptr, mass, &mass, &mass_set));
  PetscCall(PetscOptionsReal("-radius",
                             "Charge radius [m] (the slab's half thickness; give this or "
                             "-charge_mass)",
                             nullptr, radius, &radius, &radius_set));
  PetscCall(PetscOptionsReal("-aspect", "Length/diameter of a 3D cylindrical charge", nullptr,
                             aspect, &aspect, nullptr));
  PetscCall(ReadTriple(comm, PetscOptionsObject, "-center", "Charge centre x,y,z [m]", center,
                       &center_set));
  PetscCall(PetscOptionsEList("-detonation",
                              "Detonation: programmed burn from a point, line or plane, or "
                              "instantaneous (all the charge burnt at t = 0)",
                              nullptr, kDetonationNames, 4, kDetonationNames[detonation],
                              &detonation, nullptr));
  PetscCall(ReadTriple(comm, PetscOptionsObject, "-detonation_point",
                       "Detonation point (or a point of the line/plane) x,y,z [m]; default the "
                       "charge centre",
                       point, &point_set));
  PetscCall(ReadTriple(comm, PetscOptionsObject, "-detonation_direction",
                       "Direction of the detonation line, or normal of the plane", direction,
                       &direction_set));
  PetscOptionsEnd();
  PetscOptionsBegin(comm, "water_", "Water domain (free_field scene)", nullptr);
  PetscCall(PetscOptionsString("-material", "Water material", nullptr, water_material,
                               water_material, sizeof(water_material), nullptr));
  PetscCall(PetscOptionsRealArray("-box",
                                  "Water box xmin,xmax[,ymin,ymax[,zmin,zmax]] for the scene's "
                                  "dimension [m] (default: 10 charge radii around the charge)",
                                  nullptr, box, &n_box, &box_set));
  PetscCall(PetscOptionsStringArray("-boundary",
                                    "Water box sides: one of open|wall for all, or one per side "
                                    "(xmin,xmax,ymin,...); open: leaving particles are removed",
                                    nullptr, boundary_text, &n_boundary, nullptr));
  PetscCall(PetscOptionsReal("-pressure",
                             "Ambient water pressure [Pa] (at the free surface with "
                             "-water_hydrostatic)",
                             nullptr, ambient, &ambient, nullptr));
  PetscCall(PetscOptionsBool("-hydrostatic",
                             "Start the water at p_ambient + rho0 |g| depth below the box face "
                             "opposite to -sph_gravity (the free surface)",
                             nullptr, hydrostatic, &hydrostatic, nullptr));
  PetscOptionsEnd();
  PetscOptionsBegin(comm, "air_", "Air above the free surface (free_field scene)", nullptr);
  PetscCall(PetscOptionsReal(
      "-layer",
      "Thickness [m] of an air layer on the water box's upper side of its "
      "last axis (y in 2D and axisymmetric, z in 3D); 0 = none (needs -sph_interface "
      "volume with continuity density, or -sph_density number)",
      nullptr, air_layer, &air_layer, nullptr));
  PetscCall(PetscOptionsString("-material",
                               "Air material (a gas; the built-in air is an ideal gas)", nullptr,
                               air_material, air_material, sizeof(air_material), nullptr));
  PetscCall(PetscOptionsReal("-density", "Air density [kg/m^3] at the free surface", nullptr,
                             air_density, &air_density, nullptr));
  PetscOptionsEnd();
  PetscOptionsBegin(comm, "sph_", "SPH lattice (free_field scene)", nullptr);
  PetscCall(PetscOptionsReal("-dx",
                             "Particle spacing of the free_field lattice, charge and water [m] "
                             "(default: a tenth of the charge radius)",
                             nullptr, spacing, &spacing, &spacing_set));
  PetscOptionsEnd();
  std::string boundary_names[6];
  int n_boundary_names = static_cast<int>(n_boundary);
  for (int k = 0; k < n_boundary_names; ++k) {
    boundary_names[k] = boundary_text[k] ? boundary_text[k] : "";
    PetscCall(PetscFree(boundary_text[k]));
  }
  // -help lists the options of every scene with their defaults; nothing to build.
  PetscCall(PetscOptionsHasHelp(nullptr, &help));
  if (help) PetscFunctionReturn(0);

  PetscCheck(dim >= 1 && dim <= 3, comm, PETSC_ERR_USER_INPUT,
             "-scene_dim = %d is not allowed: must be 1, 2 or 3", static_cast<int>(dim));
  PetscCheck(mass_set != radius_set, comm, PETSC_ERR_USER_INPUT,
             "-charge_mass and -charge_radius: give exactly one of them (%s given)",
             mass_set ? "both" : "neither");
  PetscCheck(!mass_set || mass > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-charge_mass = %g is not allowed: must be > 0", mass);
  PetscCheck(!radius_set || radius > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-charge_radius = %g is not allowed: must be > 0", radius);
  PetscCheck(aspect > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-charge_aspect = %g is not allowed: must be > 0", aspect);
  PetscCheck(!spacing_set || spacing > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-sph_dx = %g is not allowed: must be > 0", spacing);
  PetscCheck(ambient >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-water_pressure = %g is not allowed: must be >= 0", ambient);
  PetscCheck(dim > 1 || curvilinear || shape == static_cast<PetscInt>(ChargeShape::kSlab), comm,
             PETSC_ERR_USER_INPUT,
             "-charge_shape %s is not allowed in 1D (-scene_dim 1): the 1D charge is a slab",
             kShapeNames[shape]);
  PetscCheck(
      geometry != sph::Geometry::kSpherical || shape == static_cast<PetscInt>(ChargeShape::kSphere),
      comm, PETSC_ERR_USER_INPUT,
      "-charge_shape %s is not allowed with -scene_symmetry spherical: the charge is a "
      "sphere",
      kShapeNames[shape]);
  PetscCheck(geometry != sph::Geometry::kAxisymmetric ||
                 shape != static_cast<PetscInt>(ChargeShape::kSlab),
             comm, PETSC_ERR_USER_INPUT,
             "-charge_shape slab is not allowed with -scene_symmetry axisymmetric: use sphere or "
             "cylinder (along the axis)");
  int charge_id = -1, water_id = -1;
  PetscCall(materials.Lookup(comm, "-charge_material", charge_material, &charge_id));
  PetscCall(materials.Lookup(comm, "-water_material", water_material, &water_id));
  const auto* jwl = dynamic_cast<const materials::Jwl*>(materials[charge_id].eos.get());
  PetscCheck(jwl, comm, PETSC_ERR_USER_INPUT,
             "-charge_material %s is not allowed: the charge needs a JWL material (its EOS is %s)",
             charge_material, materials[charge_id].eos->TypeName());
  const materials::JwlConstants& explosive = jwl->constants();

  Charge charge;
  charge.shape = static_cast<ChargeShape>(shape);
  charge.dim = static_cast<int>(dim);
  charge.cylinder_axis = geometry == sph::Geometry::kAxisymmetric ? 1 : (dim == 3 ? 2 : -1);
  for (int k = 0; k < 3; ++k) charge.center[k] = k < dim ? center[k] : 0.0;
  // A ring or shell geometry stands for the 3D charge: its mass is in kg.
  charge.radius = radius_set ? radius
                             : RadiusFromMass(charge.shape, curvilinear ? 3 : charge.dim, mass,
                                              explosive.rho0, aspect);
  PetscCheck(!curvilinear || charge.center[0] == 0.0, comm, PETSC_ERR_USER_INPUT,
             "-charge_center = (%g, %g, %g) is not allowed with -scene_symmetry %s: the charge "
             "must be centred on %s (x = 0)",
             center[0], center[1], center[2], kSymmetryNames[symmetry],
             geometry == sph::Geometry::kSpherical ? "the origin" : "the axis");
  charge.half_length = aspect * charge.radius;
  if (!spacing_set) spacing = 0.1 * charge.radius;

  // The water box: given, or 10 charge radii around the charge on every active axis.
  double lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0};
  if (box_set) {
    PetscCheck(n_box == 2 * dim, comm, PETSC_ERR_USER_INPUT,
               "-water_box needs %d values (min,max per axis in %dD), got %d",
               static_cast<int>(2 * dim), static_cast<int>(dim), static_cast<int>(n_box));
  }
  for (int axis = 0; axis < dim; ++axis) {
    lower[axis] = box_set ? box[2 * axis] : charge.center[axis] - 10.0 * charge.radius;
    upper[axis] = box_set ? box[2 * axis + 1] : charge.center[axis] + 10.0 * charge.radius;
    if (curvilinear && axis == 0 && !box_set) lower[axis] = 0.0;  // r from the axis or centre
    PetscCheck(lower[axis] < upper[axis], comm, PETSC_ERR_USER_INPUT,
               "-water_box: axis %d has min %g >= max %g", axis, lower[axis], upper[axis]);
  }
  PetscCheck(!curvilinear || lower[0] == 0.0, comm, PETSC_ERR_USER_INPUT,
             "-water_box: r (x) must start at 0 with -scene_symmetry %s, not at %g",
             kSymmetryNames[symmetry], lower[0]);
  // Boundaries: one name for all sides, or one per side.
  PetscCheck(n_boundary_names == 0 || n_boundary_names == 1 || n_boundary_names == 2 * dim, comm,
             PETSC_ERR_USER_INPUT, "-water_boundary needs 1 or %d names (open|wall), got %d",
             static_cast<int>(2 * dim), n_boundary_names);
  sph::BoundaryKind sides[6];
  for (int k = 0; k < 6; ++k) {
    const std::string name =
        n_boundary_names == 0
            ? "open"
            : boundary_names[n_boundary_names == 1 ? 0
                                                   : std::min(k, 2 * static_cast<int>(dim) - 1)];
    PetscCheck(name == kBoundaryNames[0] || name == kBoundaryNames[1], comm, PETSC_ERR_USER_INPUT,
               "-water_boundary %s: unknown boundary (open or wall)", name.c_str());
    sides[k] = name == kBoundaryNames[1] ? sph::BoundaryKind::kWall : sph::BoundaryKind::kOpen;
  }
  // The axis (r = 0) of a ring or shell geometry is a mirror: with one name for all sides it
  // applies to the others; a per-side list must say wall there.
  if (curvilinear) {
    PetscCheck(n_boundary_names != 2 * dim || sides[0] == sph::BoundaryKind::kWall, comm,
               PETSC_ERR_USER_INPUT,
               "-water_boundary: the first side (r = 0) must be wall with -scene_symmetry %s",
               kSymmetryNames[symmetry]);
    sides[0] = sph::BoundaryKind::kWall;
  }
  if (under_plate) {
    PetscCheck(dim == 3 && !curvilinear, comm, PETSC_ERR_USER_INPUT,
               "-scene plate_charge is 3D planar: -scene_dim 3 and -scene_symmetry none");
    PetscCheck(box_set, comm, PETSC_ERR_USER_INPUT,
               "-water_box is required in scene plate_charge: its upper z side is the plate's "
               "wetted face");
    PetscCheck(!center_set, comm, PETSC_ERR_USER_INPUT,
               "-charge_center is not allowed in scene plate_charge: the charge's axis is on the "
               "water box's symmetry walls and its top -charge_standoff below the plate");
    for (int axis = 0; axis < 2; ++axis) {
      charge.center[axis] = sides[2 * axis] == sph::BoundaryKind::kWall ? lower[axis]
                            : sides[2 * axis + 1] == sph::BoundaryKind::kWall
                                ? upper[axis]
                                : 0.5 * (lower[axis] + upper[axis]);
    }
    charge.center[2] = upper[2] - under_plate->standoff - charge.HalfExtent(2);
    PetscCheck(charge.center[2] - charge.HalfExtent(2) >= lower[2], comm, PETSC_ERR_USER_INPUT,
               "-charge_standoff = %g is not allowed: the charge (radius %g m) would reach below "
               "-water_box's lower z side %g",
               under_plate->standoff, charge.radius, lower[2]);
  }
  const double slack = 1e-9 * spacing;
  for (int axis = 0; axis < dim; ++axis) {
    const double extent = charge.HalfExtent(axis);
    // A wall through the charge's centre is a symmetry plane: the charge is cut there (a half,
    // quarter or eighth of a symmetric scene).
    const bool lower_mirror = sides[2 * axis] == sph::BoundaryKind::kWall &&
                              std::fabs(charge.center[axis] - lower[axis]) <= slack;
    const bool upper_mirror = sides[2 * axis + 1] == sph::BoundaryKind::kWall &&
                              std::fabs(charge.center[axis] - upper[axis]) <= slack;
    PetscCheck((lower_mirror || charge.center[axis] - extent >= lower[axis] - slack) &&
                   (upper_mirror || charge.center[axis] + extent <= upper[axis] + slack),
               comm, PETSC_ERR_USER_INPUT,
               "-charge_center = (%g, %g, %g) is not allowed: the charge (radius %g m) reaches "
               "outside -water_box on axis %d [%g, %g]",
               charge.center[0], charge.center[1], charge.center[2], charge.radius, axis,
               lower[axis], upper[axis]);
  }
  sph::Initiation initiation;
  for (int k = 0; k < 3; ++k) {
    initiation.point[k] = point_set ? (k < dim ? point[k] : 0.0) : charge.center[k];
    initiation.direction[k] = direction[k];
  }
  const auto mode = static_cast<Detonation>(detonation);
  if (mode != Detonation::kInstantaneous) {
    PetscCheck(charge.Contains(initiation.point, 1e-9 * charge.radius), comm, PETSC_ERR_USER_INPUT,
               "-charge_detonation_point = (%g, %g, %g) is not allowed: it lies outside the "
               "charge",
               initiation.point[0], initiation.point[1], initiation.point[2]);
    const double length2 =
        direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2];
    PetscCheck(mode == Detonation::kPoint || length2 > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-charge_detonation_direction = (%g, %g, %g) is not allowed: must be non-zero",
               direction[0], direction[1], direction[2]);
    initiation.geometry = mode == Detonation::kLine    ? sph::InitiationGeometry::kLine
                          : mode == Detonation::kPlane ? sph::InitiationGeometry::kPlane
                                                       : sph::InitiationGeometry::kPoint;
    // A ring or shell geometry keeps only a detonation with its symmetry: a point on the axis
    // (the centre when spherical), the axis as the line, a plane normal to the axis.
    if (curvilinear) {
      const bool along_axis = direction[0] == 0.0 && direction[2] == 0.0;
      const bool allowed =
          geometry == sph::Geometry::kSpherical
              ? mode == Detonation::kPoint && initiation.point[0] == 0.0
              : (mode == Detonation::kPoint && initiation.point[0] == 0.0) ||
                    (mode == Detonation::kLine && initiation.point[0] == 0.0 && along_axis) ||
                    (mode == Detonation::kPlane && along_axis);
      PetscCheck(allowed, comm, PETSC_ERR_USER_INPUT,
                 "-charge_detonation %s at (%g, %g, %g) along (%g, %g, %g) is not allowed with "
                 "-scene_symmetry %s: it must keep the symmetry (a point at r = 0%s)",
                 kDetonationNames[detonation], initiation.point[0], initiation.point[1],
                 initiation.point[2], direction[0], direction[1], direction[2],
                 kSymmetryNames[symmetry],
                 geometry == sph::Geometry::kSpherical
                     ? ""
                     : ", the axis as the line, or a plane normal to the axis y");
    }
  }
  if (curvilinear) {
    PetscReal values[3] = {0, 0, 0};
    PetscInt n_values = 3;
    PetscBool found = PETSC_FALSE;
    PetscCall(PetscOptionsGetRealArray(nullptr, "sph_", "-gravity", values, &n_values, &found));
    PetscCheck(!found || (values[0] == 0.0 &&
                          (geometry == sph::Geometry::kAxisymmetric || values[1] == 0.0)),
               comm, PETSC_ERR_USER_INPUT,
               "-sph_gravity = (%g, %g, %g) is not allowed with -scene_symmetry %s: gravity must "
               "be %s",
               values[0], values[1], values[2], kSymmetryNames[symmetry],
               geometry == sph::Geometry::kSpherical ? "zero" : "along the axis (y)");
  }

  // The lattice: cells of size dx from the box's lower corner, particles at the cell centres.
  long long n_axis[3] = {1, 1, 1};
  long long n_total = 1;
  for (int axis = 0; axis < dim; ++axis) {
    // Counted in double first: a box of overflowing extent must not wrap the count.
    const double n_cells = (upper[axis] - lower[axis]) / spacing;
    PetscCheck(std::isfinite(n_cells) && n_cells * (double)n_total <= (double)kMaxLatticePoints,
               comm, PETSC_ERR_USER_INPUT,
               "-sph_dx = %g is not allowed with a water box of %g m along axis %d (-water_box, "
               "else 10 radii of -charge_radius or -charge_mass): more than %lld particles",
               spacing, upper[axis] - lower[axis], axis, kMaxLatticePoints);
    n_axis[axis] = std::max(1LL, std::llround(n_cells));
    n_total *= n_axis[axis];
    PetscCheck(n_total <= kMaxLatticePoints, comm, PETSC_ERR_USER_INPUT,
               "-sph_dx = %g is not allowed: the water box needs more than %lld particles", spacing,
               kMaxLatticePoints);
  }
  double cell[3] = {1, 1, 1};
  for (int axis = 0; axis < dim; ++axis) cell[axis] = (upper[axis] - lower[axis]) / n_axis[axis];
  // The air layer: rows of the same lattice above the water's upper side of its last axis.
  const int up = static_cast<int>(dim) - 1;
  const long long n_water_up = n_axis[up];
  long long n_air_up = 0;
  PetscCheck(air_layer >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-air_layer = %g is not allowed: must be >= 0 (0 = no air)", air_layer);
  if (air_layer > 0.0) {
    n_air_up = std::max(1LL, std::llround(air_layer / cell[up]));
    n_total = n_total / n_axis[up] * (n_axis[up] + n_air_up);
    n_axis[up] += n_air_up;
    PetscCheck(n_total <= kMaxLatticePoints, comm, PETSC_ERR_USER_INPUT,
               "-air_layer = %g is not allowed: the water box and the air need more than %lld "
               "particles",
               air_layer, kMaxLatticePoints);
  }
  const double air_top = upper[up] + n_air_up * cell[up];
  const double volume = cell[0] * (dim > 1 ? cell[1] : 1.0) * (dim > 2 ? cell[2] : 1.0);
  const materials::EquationOfState& water_eos = *materials[water_id].eos;
  double water_rho0 = 0.0;
  PetscCheck(WaterReferenceDensity(water_eos, &water_rho0), comm, PETSC_ERR_USER_INPUT,
             "-water_material %s is not allowed: it needs a water EOS (polynomial, "
             "mie_gruneisen or tait), not %s",
             water_material, water_eos.TypeName());
  const double water_energy = water_eos.SpecificEnergy(water_rho0, ambient);
  // Hydrostatic start: p = p_ambient + rho0 sum_a g_a (x_a - surface_a), the surface on the face
  // each gravity component points away from; the pressure is carried by e at rho0 (polynomial
  // and Mie-Grueneisen water; a barotropic Tait water cannot take it).
  double gravity[3] = {0, 0, 0}, surface[3] = {0, 0, 0};
  if (hydrostatic) {
    PetscReal values[3] = {0, 0, 0};
    PetscInt n_values = 3;
    PetscBool found = PETSC_FALSE;
    PetscCall(PetscOptionsGetRealArray(nullptr, "sph_", "-gravity", values, &n_values, &found));
    double magnitude = 0.0;
    for (int axis = 0; axis < dim; ++axis) {
      gravity[axis] = found ? values[axis] : 0.0;
      surface[axis] = gravity[axis] < 0.0 ? upper[axis] : lower[axis];
      magnitude += std::fabs(gravity[axis]);
    }
    PetscCheck(magnitude > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-water_hydrostatic needs a non-zero -sph_gravity along the scene's axes");
    PetscCheck(!dynamic_cast<const materials::Tait*>(&water_eos), comm, PETSC_ERR_USER_INPUT,
               "-water_hydrostatic is not allowed with the Tait water %s: its pressure does not "
               "depend on e",
               water_material);
  }
  auto water_energy_at = [&](const double x[3]) {
    if (!hydrostatic) return water_energy;
    double pressure = ambient;
    for (int axis = 0; axis < dim; ++axis) {
      pressure += water_rho0 * gravity[axis] * (x[axis] - surface[axis]);
    }
    return water_eos.SpecificEnergy(water_rho0, pressure);
  };
  // With summation density (the solver's default) the lattice's own kernel sum is off rho0 by a
  // fraction of a percent (+0.35% in 1D with the cubic spline at h = 1.3 dx: 7.7 MPa in water);
  // the masses are scaled so that the summation density of the lattice is each material's
  // density, i.e. the water starts at the ambient pressure. Continuity density needs no factor.
  double mass_factor = 1.0;
  bool number_density = false, volume_interface = false, continuity = false;
  {
    PetscInt kernel_index = 0, density_index = static_cast<PetscInt>(sph::DensityMode::kSummation);
    PetscInt interface_index = static_cast<PetscInt>(sph::InterfaceMode::kNone);
    PetscReal eta = 1.3;
    PetscBool found = PETSC_FALSE;
    PetscCall(PetscOptionsGetEList(nullptr, "sph_", "-kernel", sph::kKernelOptionNames, 2,
                                   &kernel_index, &found));
    PetscCall(PetscOptionsGetEList(nullptr, "sph_", "-density", sph::kDensityOptionNames, 3,
                                   &density_index, &found));
    const auto density_mode = static_cast<sph::DensityMode>(density_index);
    number_density = density_mode == sph::DensityMode::kNumber;
    continuity = density_mode == sph::DensityMode::kContinuity;
    PetscCall(PetscOptionsGetEList(nullptr, "sph_", "-interface", sph::kInterfaceOptionNames, 3,
                                   &interface_index, &found));
    volume_interface =
        static_cast<sph::InterfaceMode>(interface_index) == sph::InterfaceMode::kVolume;
    PetscCall(PetscOptionsGetReal(nullptr, "sph_", "-h_factor", &eta, &found));
    if (density_mode != sph::DensityMode::kContinuity && eta > 0.0) {
      sph::Kernel kernel;
      kernel.type = static_cast<sph::KernelType>(kernel_index);
      kernel.dim = static_cast<int>(dim);
      mass_factor = LatticeMassFactor(kernel, eta);
    }
  }
  int air_id = -1;
  double air_energy = 0.0;
  const materials::EquationOfState* air_eos = nullptr;
  if (n_air_up > 0) {
    PetscCheck(geometry != sph::Geometry::kSpherical, comm, PETSC_ERR_USER_INPUT,
               "-air_layer is not allowed with -scene_symmetry spherical: the air lies above the "
               "water (use none or axisymmetric)");
    PetscCheck(number_density || (volume_interface && continuity), comm, PETSC_ERR_USER_INPUT,
               "-air_layer needs -sph_interface volume with -sph_density continuity (or, planar, "
               "-sph_density number): the standard pair terms do not balance the 1:%g density "
               "jump at the free surface",
               water_rho0 / (air_density > 0.0 ? air_density : 1.0));
    PetscCheck(air_density > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-air_density = %g is not allowed: must be > 0", air_density);
    PetscCall(materials.Lookup(comm, "-air_material", air_material, &air_id));
    air_eos = materials[air_id].eos.get();
    double sideways = 0.0;  // gravity off the up axis
    for (int axis = 0; axis < up; ++axis) sideways += std::fabs(gravity[axis]);
    PetscCheck(!hydrostatic || (gravity[up] < 0.0 && sideways == 0.0), comm, PETSC_ERR_USER_INPUT,
               "-water_hydrostatic with -air_layer needs -sph_gravity along -%c only (the air on "
               "top)",
               "xyz"[up]);
    air_energy = air_eos->SpecificEnergy(air_density, ambient);
    // An open side faces vacuum unless the solver is told the pressure outside.
    bool any_open = false;
    for (int side = 0; side < 2 * dim; ++side) {
      any_open = any_open || sides[side] == sph::BoundaryKind::kOpen;
    }
    PetscReal open_pressure = 0.0;
    PetscBool found = PETSC_FALSE;
    PetscCall(PetscOptionsGetReal(nullptr, "sph_", "-open_pressure", &open_pressure, &found));
    PetscCheck(!any_open || open_pressure > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-air_layer with an open side needs -sph_open_pressure (e.g. %g, the ambient "
               "pressure): the air would expand into vacuum there",
               ambient);
  }
  // The air's pressure, hydrostatic like the water's when asked (its weight across the layer is
  // rho_air |g| H, a few Pa for a metre).
  auto air_energy_at = [&](const double x[3]) {
    if (!hydrostatic) return air_energy;
    return air_eos->SpecificEnergy(air_density,
                                   ambient + air_density * gravity[up] * (x[up] - surface[up]));
  };
  RankShare share;
  PetscCall(GetRankShare(comm, &share));
  scene->particles.dim = static_cast<int>(dim);
  long long n_charge = 0;
  for (long long k = 0; k < n_total; ++k) {
    const long long index[3] = {k % n_axis[0], (k / n_axis[0]) % n_axis[1],
                                k / (n_axis[0] * n_axis[1])};
    double x[3] = {0, 0, 0};
    for (int axis = 0; axis < dim; ++axis) x[axis] = lower[axis] + (index[axis] + 0.5) * cell[axis];
    const bool in_air = index[up] >= n_water_up;
    const bool in_charge = !in_air && charge.Contains(x);
    if (in_charge) ++n_charge;
    if (!share.Owns(k)) continue;
    ParticleState state;
    state.x = x[0], state.y = x[1], state.z = x[2];
    state.density = in_charge ? explosive.rho0 : in_air ? air_density : water_rho0;
    // A ring or shell carries c r^k times its lattice cell (its area mass is rho dx^d).
    state.mass =
        state.density * volume * mass_factor / sph::GeometryWeight(geometry, x[0], 1.3 * spacing);
    state.energy = in_charge ? explosive.e0 : in_air ? air_energy_at(x) : water_energy_at(x);
    state.spacing = spacing;
    state.material = in_charge ? charge_id : in_air ? air_id : water_id;
    state.id = k;
    AppendParticle(state, &scene->particles);
    if (in_charge) {
      const std::size_t i = scene->particles.size() - 1;
      scene->particles.lighting_time[i] =
          mode == Detonation::kInstantaneous
              ? -std::numeric_limits<double>::infinity()
              : sph::LightingTime(sph::DistanceFromInitiation(initiation, x), explosive.D);
    }
  }
  if (under_plate) {
    under_plate->water_material = water_id;
    under_plate->water_density = water_rho0;
    under_plate->water_energy = water_energy_at(upper);
    under_plate->ambient_pressure = ambient;
    under_plate->air_density = air_density;
    under_plate->air_material = air_material;
  }
  PetscCheck(n_charge > 0, comm, PETSC_ERR_USER_INPUT,
             "-sph_dx = %g is not allowed: no lattice particle lies inside the charge (radius %g "
             "m); use a spacing below the charge radius",
             spacing, charge.radius);
  PetscCall(PetscInfo(nullptr, "free_field: %lld charge particles\n", n_charge));

  scene->domain.dim = static_cast<int>(dim);
  scene->domain.geometry = geometry;
  for (int axis = 0; axis < 3; ++axis) {
    scene->domain.lower[axis] = axis < dim ? lower[axis] : -0.5;
    scene->domain.upper[axis] = axis < dim ? (axis == up ? air_top : upper[axis]) : 0.5;
    scene->domain.boundary[axis] = {axis < dim ? sides[2 * axis] : sph::BoundaryKind::kOpen,
                                    axis < dim ? sides[2 * axis + 1] : sph::BoundaryKind::kOpen};
  }
  // Default end: the water shock (about 1500 m/s) has run half the shortest way to the box.
  double shortest = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < dim; ++axis) {
    if (!(curvilinear && axis == 0))
      shortest = std::min(shortest, charge.center[axis] - lower[axis]);
    shortest = std::min(shortest, upper[axis] - charge.center[axis]);
  }
  scene->end_time = 0.5 * std::max(shortest, charge.radius) / 1500.0;
  scene->spacing = spacing;
  // A sphere in 3D or in a ring or shell geometry is a whole (or a symmetric part of a) 3D
  // spherical charge: its probes are compared with Cole's law.
  if (charge.shape == ChargeShape::kSphere && (dim == 3 || curvilinear)) {
    FluidScene::ColeReference cole;
    cole.charge_mass = 4.0 / 3.0 * kPi * std::pow(charge.radius, 3) * explosive.rho0;
    cole.charge_radius = charge.radius;
    for (int k = 0; k < 3; ++k) cole.center[k] = charge.center[k];
    scene->cole = cole;
  }
  PetscFunctionReturn(0);
}

}  // namespace undex::scenes
