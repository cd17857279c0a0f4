// Solid material options and the built-in mild steel; see solid_material.hpp. The sources of the
// steel constants are listed in docs/theory/materials.md (section "Built-in steel").
#include "materials/solid_material.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace undex::materials {

namespace {

const char* const kModelNames[] = {"elastic", "j2"};
const char* const kHardeningNames[] = {"linear", "power"};
const char* const kRateLawNames[] = {"none", "cowper_symonds", "johnson_cook"};
const char* const kCombinationNames[] = {"max", "sum"};

// A NaN default marks a constant a user-named solid must give (see UserSolidDefaults).
PetscErrorCode CheckGiven(MPI_Comm comm, const std::string& prefix, const char* option,
                          const char* help, double value) {
  PetscFunctionBeginUser;
  PetscCheck(!std::isnan(value), comm, PETSC_ERR_USER_INPUT,
             "-%s%s is required for a solid that is not built in (%s)", prefix.c_str(), option + 1,
             help);
  PetscFunctionReturn(0);
}

// Reads a positive real option and checks it (> 0, or >= 0 when zero_allowed).
PetscErrorCode ReadPositive(PetscOptionItems* PetscOptionsObject, MPI_Comm comm,
                            const std::string& prefix, const char* option, const char* help,
                            const char* quantity, bool zero_allowed, double* value) {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsReal(option, help, nullptr, *value, value, nullptr));
  PetscCall(CheckGiven(comm, prefix, option, help, *value));
  const bool ok = zero_allowed ? *value >= 0.0 : *value > 0.0;
  PetscCheck(ok && std::isfinite(*value), comm, PETSC_ERR_USER_INPUT,
             "-%s%s = %g is not allowed: %s must be %s", prefix.c_str(), option + 1, *value,
             quantity, zero_allowed ? ">= 0" : "> 0");
  PetscFunctionReturn(0);
}

}  // namespace

bool BuiltinSolidMaterial(const std::string& name, SolidMaterialParameters* parameters) {
  if (name == "steel") {
    // Mild steel, Q235-like: the SolidMaterialParameters defaults are these constants.
    // E, nu: EN 1993-1-1 sec. 3.2.6; rho: 7850 kg/m^3 (GB/T 700 data sheets, EN 1991-1-1);
    // sigma_y = 235 MPa, sigma_u >= 370 MPa, elongation after fracture >= 26 %: GB/T 700-2006
    // for t <= 16 mm; H and K, n: fits through (eps_p, sigma) = (ln 1.2, 1.2 * 370 MPa), i.e. the
    // minimum tensile strength at an assumed 20 % uniform elongation; Cowper-Symonds D = 40.4/s,
    // q = 5: Jones, Structural Impact (1989), ch. 8; failure strain 0.26: the GB/T 700
    // minimum elongation used as an element-scale failure strain.
    *parameters = SolidMaterialParameters{};
    return true;
  }
  return false;
}

SolidMaterialParameters UserSolidDefaults() {
  constexpr double kRequired = std::numeric_limits<double>::quiet_NaN();
  SolidMaterialParameters material;
  material.density = kRequired;
  material.youngs_modulus = kRequired;
  material.poisson_ratio = kRequired;
  material.yield_stress = kRequired;
  material.hardening_modulus = 0.0;  // perfectly plastic unless given
  material.hardening_coefficient = kRequired;
  material.hardening_exponent = kRequired;
  material.rate_law = RateLaw::kNone;
  material.cowper_symonds_d = kRequired;
  material.cowper_symonds_q = kRequired;
  material.johnson_cook_c = kRequired;
  material.damage_plastic = false;
  material.failure_d1 = kRequired;
  material.critical_total_strain = kRequired;
  material.critical_shear_strain = kRequired;
  return material;
}

PetscErrorCode SolidParametersSetFromOptions(PetscOptionItems* PetscOptionsObject, MPI_Comm comm,
                                             const std::string& prefix,
                                             SolidMaterialParameters* parameters) {
  SolidMaterialParameters& material = *parameters;
  PetscInt choice = 0;
  PetscFunctionBeginUser;
  choice = static_cast<PetscInt>(material.model);
  PetscCall(PetscOptionsEList("-model", "Solid constitutive model", nullptr, kModelNames, 2,
                              kModelNames[choice], &choice, nullptr));
  material.model = static_cast<SolidModel>(choice);
  PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-rho", "Density in kg/m^3 (> 0)",
                         "the density", false, &material.density));
  PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-E", "Young's modulus in Pa (> 0)",
                         "Young's modulus", false, &material.youngs_modulus));
  PetscCall(PetscOptionsReal("-nu", "Poisson's ratio, in (-1, 0.5)", nullptr,
                             material.poisson_ratio, &material.poisson_ratio, nullptr));
  PetscCall(
      CheckGiven(comm, prefix, "-nu", "Poisson's ratio, in (-1, 0.5)", material.poisson_ratio));
  PetscCheck(material.poisson_ratio > -1.0 && material.poisson_ratio < 0.5, comm,
             PETSC_ERR_USER_INPUT,
             "-%snu = %g is not allowed: Poisson's ratio must be in (-1, 0.5)", prefix.c_str(),
             material.poisson_ratio);

  if (material.model == SolidModel::kJ2) {
    PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-yield",
                           "Initial (static) yield stress sigma_y in Pa (> 0)", "the yield stress",
                           false, &material.yield_stress));
    choice = static_cast<PetscInt>(material.hardening);
    PetscCall(PetscOptionsEList("-hardening",
                                "Isotropic hardening: linear sigma_y + H eps_p, power sigma_y + K "
                                "eps_p^n",
                                nullptr, kHardeningNames, 2, kHardeningNames[choice], &choice,
                                nullptr));
    material.hardening = static_cast<HardeningLaw>(choice);
    if (material.hardening == HardeningLaw::kLinear) {
      PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-hardening_modulus",
                             "Linear hardening modulus H in Pa (>= 0)", "the hardening modulus",
                             true, &material.hardening_modulus));
    } else {
      PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-hardening_K",
                             "Power-law hardening coefficient K in Pa (>= 0)",
                             "the hardening coefficient", true, &material.hardening_coefficient));
      PetscCall(PetscOptionsReal("-hardening_n", "Power-law hardening exponent n, in (0, 1]",
                                 nullptr, material.hardening_exponent, &material.hardening_exponent,
                                 nullptr));
      PetscCall(CheckGiven(comm, prefix, "-hardening_n",
                           "Power-law hardening exponent n, in (0, 1]",
                           material.hardening_exponent));
      PetscCheck(material.hardening_exponent > 0.0 && material.hardening_exponent <= 1.0, comm,
                 PETSC_ERR_USER_INPUT,
                 "-%shardening_n = %g is not allowed: the hardening exponent must be in (0, 1]",
                 prefix.c_str(), material.hardening_exponent);
    }
    choice = static_cast<PetscInt>(material.rate_law);
    PetscCall(PetscOptionsEList("-rate_law",
                                "Strain-rate law scaling the flow stress: none, cowper_symonds "
                                "1 + (eps_dot/D)^(1/q), johnson_cook 1 + C ln(eps_dot/eps_dot_0)",
                                nullptr, kRateLawNames, 3, kRateLawNames[choice], &choice,
                                nullptr));
    material.rate_law = static_cast<RateLaw>(choice);
    if (material.rate_law == RateLaw::kCowperSymonds) {
      PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-cowper_symonds_D",
                             "Cowper-Symonds D in 1/s (> 0)", "Cowper-Symonds D", false,
                             &material.cowper_symonds_d));
      PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-cowper_symonds_q",
                             "Cowper-Symonds exponent q (> 0)", "Cowper-Symonds q", false,
                             &material.cowper_symonds_q));
    } else if (material.rate_law == RateLaw::kJohnsonCook) {
      PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-johnson_cook_C",
                             "Johnson-Cook rate constant C (>= 0)", "Johnson-Cook C", true,
                             &material.johnson_cook_c));
      PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-johnson_cook_rate0",
                             "Johnson-Cook reference strain rate eps_dot_0 in 1/s (> 0)",
                             "the reference strain rate", false,
                             &material.johnson_cook_reference_rate));
    }

    PetscBool flag = material.damage_plastic ? PETSC_TRUE : PETSC_FALSE;
    PetscCall(PetscOptionsBool("-damage_plastic",
                               "Plastic-strain damage part dD = d eps_p / eps_f(eta, eps_dot)",
                               nullptr, flag, &flag, nullptr));
    material.damage_plastic = flag;
    if (material.damage_plastic) {
      PetscCall(PetscOptionsReal("-failure_d1",
                                 "Failure strain eps_f = [d1 + d2 exp(d3 eta)](1 + d4 ln eps_dot*)"
                                 ": d1",
                                 nullptr, material.failure_d1, &material.failure_d1, nullptr));
      PetscCall(CheckGiven(comm, prefix, "-failure_d1", "the failure strain constant d1",
                           material.failure_d1));
      PetscCall(PetscOptionsReal("-failure_d2", "Failure strain constant d2", nullptr,
                                 material.failure_d2, &material.failure_d2, nullptr));
      PetscCall(PetscOptionsReal("-failure_d3", "Failure strain constant d3", nullptr,
                                 material.failure_d3, &material.failure_d3, nullptr));
      PetscCall(PetscOptionsReal("-failure_d4", "Failure strain rate constant d4", nullptr,
                                 material.failure_d4, &material.failure_d4, nullptr));
      PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-failure_rate0",
                             "Reference strain rate eps_dot_0 of the failure strain in 1/s (> 0)",
                             "the reference strain rate", false, &material.failure_reference_rate));
      PetscCall(PetscOptionsReal("-failure_triaxiality_cutoff",
                                 "No plastic damage at triaxiality eta <= this value", nullptr,
                                 material.failure_triaxiality_cutoff,
                                 &material.failure_triaxiality_cutoff, nullptr));
      // eps_f(eta) is monotone in eta, so positivity at both ends of the plane-stress range
      // (cut-off, 2/3] means positivity everywhere damage accumulates.
      for (double triaxiality : {material.failure_triaxiality_cutoff, 2.0 / 3.0}) {
        const double strain =
            material.failure_d1 + material.failure_d2 * std::exp(material.failure_d3 * triaxiality);
        PetscCheck(strain > 0.0, comm, PETSC_ERR_USER_INPUT,
                   "-%sfailure_d1 = %g is not allowed with -%sfailure_d2 = %g, -%sfailure_d3 = %g "
                   "and -%sfailure_triaxiality_cutoff = %g: the failure strain d1 + d2 exp(d3 "
                   "eta) must be > 0 for eta in [cut-off, 2/3] (it is %g at eta = %g)",
                   prefix.c_str(), material.failure_d1, prefix.c_str(), material.failure_d2,
                   prefix.c_str(), material.failure_d3, prefix.c_str(),
                   material.failure_triaxiality_cutoff, strain, triaxiality);
      }
    }
  } else {
    material.damage_plastic = false;  // an elastic material has no plastic strain
  }

  PetscBool flag = material.damage_total_strain ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-damage_total_strain",
                             "Total-strain damage part D = max eps_eq,total / critical", nullptr,
                             flag, &flag, nullptr));
  material.damage_total_strain = flag;
  if (material.damage_total_strain) {
    PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-damage_total_strain_critical",
                           "Critical equivalent total strain (> 0)", "the critical total strain",
                           false, &material.critical_total_strain));
  }
  flag = material.damage_shear ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-damage_shear",
                             "Transverse-shear damage part D = max |gamma_transverse| / critical",
                             nullptr, flag, &flag, nullptr));
  material.damage_shear = flag;
  if (material.damage_shear) {
    PetscCall(ReadPositive(PetscOptionsObject, comm, prefix, "-damage_shear_critical",
                           "Critical transverse shear strain gamma (> 0)",
                           "the critical shear strain", false, &material.critical_shear_strain));
  }
  choice = static_cast<PetscInt>(material.damage_combination);
  PetscCall(PetscOptionsEList("-damage_combination",
                              "How the damage parts combine: max (any criterion fails the point) "
                              "or sum",
                              nullptr, kCombinationNames, 2, kCombinationNames[choice], &choice,
                              nullptr));
  material.damage_combination = static_cast<DamageCombination>(choice);
  PetscFunctionReturn(0);
}

std::string DescribeSolid(const SolidMaterialParameters& material) {
  std::ostringstream out;
  out << kModelNames[static_cast<int>(material.model)] << ", rho = " << material.density
      << " kg/m^3, E = " << material.youngs_modulus << " Pa, nu = " << material.poisson_ratio;
  if (material.model == SolidModel::kJ2) {
    out << ", yield = " << material.yield_stress << " Pa, hardening "
        << kHardeningNames[static_cast<int>(material.hardening)];
    if (material.hardening == HardeningLaw::kLinear) {
      out << " H = " << material.hardening_modulus << " Pa";
    } else {
      out << " K = " << material.hardening_coefficient
          << " Pa, n = " << material.hardening_exponent;
    }
    out << ", rate law " << kRateLawNames[static_cast<int>(material.rate_law)];
    if (material.rate_law == RateLaw::kCowperSymonds) {
      out << " D = " << material.cowper_symonds_d << "/s, q = " << material.cowper_symonds_q;
    } else if (material.rate_law == RateLaw::kJohnsonCook) {
      out << " C = " << material.johnson_cook_c
          << ", eps_dot_0 = " << material.johnson_cook_reference_rate << "/s";
    }
  }
  out << ", damage (" << kCombinationNames[static_cast<int>(material.damage_combination)] << "):";
  if (material.damage_plastic) {
    out << " plastic eps_f = [" << material.failure_d1 << " + " << material.failure_d2 << " exp("
        << material.failure_d3 << " eta)](1 + " << material.failure_d4 << " ln eps_dot*)";
  }
  if (material.damage_total_strain) out << " total strain " << material.critical_total_strain;
  if (material.damage_shear) out << " shear " << material.critical_shear_strain;
  if (!material.damage_plastic && !material.damage_total_strain && !material.damage_shear) {
    out << " off";
  }
  return out.str();
}

}  // namespace undex::materials
