// The named materials of a run (-materials air,water,steel,...): fluids, each with its equation
// of state, and solids (shell materials). A particle's material id is its fluid index here.
#pragma once
#include "materials/eos.hpp"
#include "materials/solid_material.hpp"

namespace undex::materials {

struct FluidMaterial {
  std::string name;
  std::unique_ptr<EquationOfState> eos;
};

class MaterialLibrary {
 public:
  // Reads -materials and every -material_<name>_* option. Built-in names (air, steel) come with
  // defaults; any other name needs -material_<name>_eos (a fluid) or -material_<name>_model (a
  // solid). Collective on comm.
  PetscErrorCode SetFromOptions(MPI_Comm comm);

  // Adds a material programmatically (tests, benchmarks). Returns its id.
  int Add(const std::string& name, std::unique_ptr<EquationOfState> eos);

  // Fluids: ids 0 .. size()-1.
  int size() const { return static_cast<int>(materials_.size()); }
  const FluidMaterial& operator[](int id) const { return materials_[id]; }
  // The id of a material, or -1 when it is not in the library.
  int Find(const std::string& name) const;
  // The id of a material named by an option; errors (naming the option) when it is unknown.
  PetscErrorCode Lookup(MPI_Comm comm, const char* option, const std::string& name, int* id) const;
  std::vector<std::string> Names() const;

  // Solids, with their own ids 0 .. n_solids()-1.
  int AddSolid(const std::string& name, const SolidMaterialParameters& parameters);
  // The solid a structure's option names (e.g. -shell_part_plate_material steel): the library's,
  // or, where -materials did not list it, read now by the library's rules (the built-in steel, or a
  // name with -material_<name>_model and its constants) and added, so that every solid is read
  // once, here. Errors name the option: a fluid's name, an unknown one. Collective.
  PetscErrorCode SolidFor(MPI_Comm comm, const char* option, const std::string& name,
                          SolidMaterialParameters* parameters);
  int n_solids() const { return static_cast<int>(solids_.size()); }
  const SolidMaterial& solid(int id) const { return solids_[id]; }
  // The solid id of a material, or -1 when it is not a solid of the library.
  int FindSolidId(const std::string& name) const;
  // The solid of that name, or nullptr. The library owns it.
  const SolidMaterial* FindSolid(const std::string& name) const;
  // The solid id of a material named by an option; errors (naming the option) when it is not a
  // solid of the library.
  PetscErrorCode LookupSolid(MPI_Comm comm, const char* option, const std::string& name,
                             int* id) const;
  std::vector<std::string> SolidNames() const;

 private:
  std::vector<FluidMaterial> materials_;
  std::vector<SolidMaterial> solids_;
  // Reads -material_<name>_* as a solid where the name is one (built in, or -material_<name>_model
  // given) and adds it; *solid false (nothing read) otherwise. Collective.
  PetscErrorCode ReadSolid(MPI_Comm comm, const std::string& name, bool* solid);
};

// Built-in materials: the EOS type and the parameter defaults for a name, or false.
bool BuiltinMaterial(const std::string& name, std::string* eos_type, ParameterDefaults* defaults);

}  // namespace undex::materials
