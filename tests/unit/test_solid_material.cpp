// Unit tests of solid materials in the material library: the built-in steel, options of a
// user-named solid, and fluids and solids side by side. (Bad input: tests/cli/solid.cases.)
#include <gtest/gtest.h>
#include <petscsys.h>

#include <string>
#include <utility>
#include <vector>

#include "materials/material_library.hpp"
#include "support/scoped_options.hpp"

namespace undex::materials {
namespace {

using test_support::OptionList;
using test_support::ScopedOptions;

TEST(SolidMaterial, BuiltinSteelNextToAir) {
  ScopedOptions options(OptionList{{"-materials", "air,steel"}});
  MaterialLibrary library;
  ASSERT_EQ(library.SetFromOptions(PETSC_COMM_WORLD), 0);
  EXPECT_EQ(library.size(), 1);  // fluids
  EXPECT_EQ(library.Find("air"), 0);
  EXPECT_EQ(library.Find("steel"), -1);
  ASSERT_EQ(library.n_solids(), 1);
  EXPECT_EQ(library.FindSolidId("steel"), 0);
  EXPECT_EQ(library.FindSolidId("air"), -1);
  const SolidMaterial* steel = library.FindSolid("steel");
  ASSERT_NE(steel, nullptr);
  const SolidMaterialParameters& parameters = steel->parameters;
  EXPECT_EQ(parameters.model, SolidModel::kJ2);
  EXPECT_EQ(parameters.youngs_modulus, 210e9);
  EXPECT_EQ(parameters.poisson_ratio, 0.3);
  EXPECT_EQ(parameters.density, 7850.0);
  EXPECT_EQ(parameters.yield_stress, 235e6);
  EXPECT_EQ(parameters.rate_law, RateLaw::kCowperSymonds);
  EXPECT_EQ(parameters.cowper_symonds_d, 40.4);
  EXPECT_EQ(parameters.cowper_symonds_q, 5.0);
  EXPECT_TRUE(parameters.damage_plastic);
  EXPECT_EQ(library.SolidNames(), std::vector<std::string>{"steel"});
  int id = -1;
  EXPECT_EQ(library.LookupSolid(PETSC_COMM_WORLD, "-shell_part_plate_material", "steel", &id), 0);
  EXPECT_EQ(id, 0);
}

TEST(SolidMaterial, OptionsOverrideSteelAndDefineNewSolids) {
  ScopedOptions options(OptionList{{"-materials", "water_like,steel,aluminium"},
                                   {"-material_water_like_eos", "stiffened"},
                                   {"-material_steel_yield", "3.55e8"},
                                   {"-material_steel_hardening", "power"},
                                   {"-material_steel_hardening_K", "6e8"},
                                   {"-material_steel_hardening_n", "0.3"},
                                   {"-material_steel_rate_law", "johnson_cook"},
                                   {"-material_steel_johnson_cook_C", "0.015"},
                                   {"-material_steel_damage_shear", "true"},
                                   {"-material_steel_damage_shear_critical", "0.3"},
                                   {"-material_steel_damage_combination", "sum"},
                                   {"-material_aluminium_model", "elastic"},
                                   {"-material_aluminium_E", "7e10"},
                                   {"-material_aluminium_nu", "0.33"},
                                   {"-material_aluminium_rho", "2700"}});
  MaterialLibrary library;
  ASSERT_EQ(library.SetFromOptions(PETSC_COMM_WORLD), 0);
  EXPECT_EQ(library.size(), 1);
  EXPECT_STREQ(library[0].eos->TypeName(), "stiffened");
  ASSERT_EQ(library.n_solids(), 2);
  const SolidMaterialParameters& steel = library.FindSolid("steel")->parameters;
  EXPECT_EQ(steel.yield_stress, 3.55e8);
  EXPECT_EQ(steel.hardening, HardeningLaw::kPower);
  EXPECT_EQ(steel.hardening_coefficient, 6e8);
  EXPECT_EQ(steel.hardening_exponent, 0.3);
  EXPECT_EQ(steel.rate_law, RateLaw::kJohnsonCook);
  EXPECT_EQ(steel.johnson_cook_c, 0.015);
  EXPECT_TRUE(steel.damage_shear);
  EXPECT_EQ(steel.critical_shear_strain, 0.3);
  EXPECT_EQ(steel.damage_combination, DamageCombination::kSum);
  const SolidMaterialParameters& aluminium = library.FindSolid("aluminium")->parameters;
  EXPECT_EQ(aluminium.model, SolidModel::kElastic);
  EXPECT_EQ(aluminium.youngs_modulus, 7e10);
  EXPECT_EQ(aluminium.poisson_ratio, 0.33);
  EXPECT_EQ(aluminium.density, 2700.0);
  EXPECT_FALSE(aluminium.damage_plastic);  // no plastic strain in an elastic material
  // sqrt(7e10 / (2700 (1 - 0.33^2))) = 5393.9 m/s
  EXPECT_NEAR(ElasticWaveSpeed(aluminium), 5393.9, 0.1);
  EXPECT_NE(DescribeSolid(steel).find("johnson_cook"), std::string::npos);
}

TEST(SolidMaterial, UserNamedPlasticSolidStartsNeutral) {
  ScopedOptions options(OptionList{{"-materials", "alloy"},
                                   {"-material_alloy_model", "j2"},
                                   {"-material_alloy_E", "7e10"},
                                   {"-material_alloy_nu", "0.33"},
                                   {"-material_alloy_rho", "2700"},
                                   {"-material_alloy_yield", "2.7e8"}});
  MaterialLibrary library;
  ASSERT_EQ(library.SetFromOptions(PETSC_COMM_WORLD), 0);
  EXPECT_EQ(library.size(), 0);
  const SolidMaterial* alloy = library.FindSolid("alloy");
  ASSERT_NE(alloy, nullptr);
  // Nothing of the steel leaks in: perfectly plastic, rate-insensitive, no damage.
  EXPECT_EQ(alloy->parameters.model, SolidModel::kJ2);
  EXPECT_EQ(alloy->parameters.yield_stress, 2.7e8);
  EXPECT_EQ(alloy->parameters.hardening_modulus, 0.0);
  EXPECT_EQ(alloy->parameters.rate_law, RateLaw::kNone);
  EXPECT_FALSE(alloy->parameters.damage_plastic);
  EXPECT_FALSE(alloy->parameters.damage_total_strain);
  EXPECT_FALSE(alloy->parameters.damage_shear);
}

}  // namespace
}  // namespace undex::materials
