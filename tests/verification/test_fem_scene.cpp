// The structural scene end to end (-scene shell through RunShellScene): options in, summary.json
// and fields.h5/xmf out, with the figures of the run; a typo in an option is an error.
#include <gtest/gtest.h>
#include <petscsys.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "app/run_context.hpp"
#include "app/shell_scene.hpp"
#include "support/scoped_options.hpp"

namespace {

using undex::test_support::PushedOptions;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The number after "key": in a JSON text (first occurrence), NaN when missing.
double JsonNumber(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return NAN;
  return std::atof(json.c_str() + at + key.size() + 3);
}

TEST(FemScene, ShellSceneWritesTheOutputContract) {
  const std::string dir = std::string(P_tmpdir) + "/undex_fem_scene";
  mkdir(dir.c_str(), 0755);
  std::remove((dir + "/summary.json").c_str());
  PushedOptions options(
      "-shell_plate_size 0.5,0.5 -shell_plate_cells 6,6 -shell_part_plate_thickness 0.005 "
      "-shell_initial_velocity 0,0,20 -shell_bc_edge_xmin clamped -shell_bc_edge_xmax clamped "
      "-shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped");
  undex::RunContext context;
  context.case_name = "fem_scene_test";
  context.output_dir = dir;
  context.end_time = 1e-3;
  undex::materials::MaterialLibrary materials;
  ASSERT_EQ(undex::RunShellScene(PETSC_COMM_WORLD, context, materials), 0);
  const std::string summary = ReadText(dir + "/summary.json");
  ASSERT_FALSE(summary.empty());
  EXPECT_NE(summary.find("\"scene\": \"shell\""), std::string::npos);
  EXPECT_DOUBLE_EQ(JsonNumber(summary, "final_time"), 1e-3);
  EXPECT_GT(JsonNumber(summary, "steps"), 10.0);
  EXPECT_GT(JsonNumber(summary, "centre_deflection_peak"), 0.005);  // figures.structure
  EXPECT_NEAR(JsonNumber(summary, "mass"), 7850.0 * 0.005 * 0.25, 1e-9);
  EXPECT_EQ(JsonNumber(summary, "eroded_cells"), 0.0);
  const double initial = JsonNumber(summary, "initial_kinetic_energy");  // budgets.structure
  const double total = JsonNumber(summary, "kinetic_energy") +
                       JsonNumber(summary, "internal_energy") +
                       JsonNumber(summary, "hourglass_energy");
  // The scene equalises its last steps to land on the end time; that one step change perturbs
  // the leapfrog energy measure by O(change), so the budget closes to 0.1% here, not round-off.
  EXPECT_NEAR(total / initial, 1.0, 1e-3);
  const std::string xmf = ReadText(dir + "/fields.xmf");
  EXPECT_NE(xmf.find("Quadrilateral"), std::string::npos);
  EXPECT_NE(xmf.find("fields.h5:/shell/frame_000020/"), std::string::npos);  // 20 + the first
  EXPECT_EQ(xmf.find("frame_000021"), std::string::npos);
  struct stat info;
  EXPECT_EQ(stat((dir + "/fields.h5").c_str(), &info), 0);
}

TEST(FemScene, MisspelledOptionIsAnError) {
  const std::string dir = std::string(P_tmpdir) + "/undex_fem_scene_typo";
  mkdir(dir.c_str(), 0755);
  PushedOptions options("-fem_plate_cels 4,4");
  undex::RunContext context;
  context.output_dir = dir;
  context.end_time = 1e-4;
  undex::materials::MaterialLibrary materials;
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  const PetscErrorCode error = undex::RunShellScene(PETSC_COMM_WORLD, context, materials);
  PetscPopErrorHandler();
  EXPECT_EQ(error, PETSC_ERR_USER_INPUT);
}

}  // namespace
