// Named fluid materials read from options; see material_library.hpp.
#include "materials/material_library.hpp"

#include "core/options.hpp"

namespace undex::materials {

bool BuiltinMaterial(const std::string& name, std::string* eos_type, ParameterDefaults* defaults) {
  if (name == "air") {  // dry air near room temperature
    *eos_type = "ideal";
    *defaults = {{"gamma", 1.4}};
    return true;
  }
  if (name == "tnt") {  // TNT products, JWL (Dobratz & Crawford 1985, LLNL Explosives Handbook)
    *eos_type = "jwl";
    *defaults = {{"rho0", 1630.0}, {"A", 3.712e11}, {"B", 3.231e9}, {"R1", 4.15},    {"R2", 0.95},
                 {"omega", 0.30},  {"e0", 4.29e6},  {"D", 6930.0},  {"p_cj", 21.0e9}};
    return true;
  }
  if (name == "water") {  // linear-polynomial water (docs/theory/eos.md); also mie_gruneisen, tait
    *eos_type = "polynomial";
    *defaults = {{"rho0", 1000.0}, {"a1", 2.19e9}, {"a2", 9.224e9},
                 {"a3", 8.767e9},  {"b0", 0.4934}, {"b1", 1.3937}};
    return true;
  }
  return false;
}

PetscErrorCode MaterialLibrary::SetFromOptions(MPI_Comm comm) {
  // Every built-in fluid by default, so a scene can name air, tnt or water without -materials.
  std::vector<std::string> names = {"air", "tnt", "water"};
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Materials", nullptr);
  PetscCall(OptionsGetNameList(PetscOptionsObject, "-materials",
                               "Comma-separated names of the materials in the scene", &names,
                               nullptr));
  PetscOptionsEnd();
  PetscCheck(!names.empty(), comm, PETSC_ERR_USER_INPUT, "-materials: give at least one name");
  materials_.clear();
  solids_.clear();
  const std::vector<std::string>& types = EosTypeNames();
  std::vector<const char*> type_list;
  for (const std::string& type : types) type_list.push_back(type.c_str());
  for (const std::string& name : names) {
    PetscCheck(Find(name) < 0 && FindSolidId(name) < 0, comm, PETSC_ERR_USER_INPUT,
               "-materials: %s is listed twice", name.c_str());
    const std::string prefix = "material_" + name + "_";
    const std::string title = "Material " + name;
    // A solid: the built-in steel, or any name given -material_<name>_model.
    bool solid = false;
    PetscCall(ReadSolid(comm, name, &solid));
    if (solid) continue;
    std::string eos_type;
    ParameterDefaults defaults;
    const bool builtin = BuiltinMaterial(name, &eos_type, &defaults);
    char chosen[64] = "";
    PetscBool set = PETSC_FALSE;
    std::unique_ptr<EquationOfState> eos;
    PetscOptionsBegin(comm, prefix.c_str(), title.c_str(), nullptr);
    PetscCall(PetscOptionsString("-eos", "Equation of state type", nullptr,
                                 builtin ? eos_type.c_str() : "", chosen, sizeof(chosen), &set));
    if (!set) PetscCall(PetscStrncpy(chosen, eos_type.c_str(), sizeof(chosen)));
    PetscCheck(builtin || set, comm, PETSC_ERR_USER_INPUT,
               "material %s of -materials is not built in: set -%seos (one of %s) for a fluid or "
               "-%smodel "
               "(elastic or j2) for a solid",
               name.c_str(), prefix.c_str(), JoinNames(types).c_str(), prefix.c_str());
    eos = CreateEos(chosen);
    PetscCheck(eos, comm, PETSC_ERR_USER_INPUT, "-%seos %s: unknown equation of state (one of %s)",
               prefix.c_str(), chosen, JoinNames(types).c_str());
    if (eos_type != chosen) defaults.clear();  // built-in constants belong to the built-in EOS
    PetscCall(eos->SetFromOptions(PetscOptionsObject, prefix, defaults));
    PetscOptionsEnd();
    Add(name, std::move(eos));
  }
  PetscFunctionReturn(0);
}

int MaterialLibrary::Add(const std::string& name, std::unique_ptr<EquationOfState> eos) {
  materials_.push_back({name, std::move(eos)});
  return size() - 1;
}

int MaterialLibrary::Find(const std::string& name) const {
  for (int id = 0; id < size(); ++id) {
    if (materials_[id].name == name) return id;
  }
  return -1;
}

PetscErrorCode MaterialLibrary::Lookup(MPI_Comm comm, const char* option, const std::string& name,
                                       int* id) const {
  PetscFunctionBeginUser;
  *id = Find(name);
  PetscCheck(*id >= 0 || FindSolidId(name) < 0, comm, PETSC_ERR_USER_INPUT,
             "%s %s: is a solid material; a fluid is needed here", option, name.c_str());
  PetscCheck(*id >= 0, comm, PETSC_ERR_USER_INPUT,
             "%s %s: unknown material (the scene's materials are %s; add it to -materials)", option,
             name.c_str(), JoinNames(Names()).c_str());
  PetscFunctionReturn(0);
}

std::vector<std::string> MaterialLibrary::Names() const {
  std::vector<std::string> names;
  for (const FluidMaterial& material : materials_) names.push_back(material.name);
  return names;
}

PetscErrorCode MaterialLibrary::ReadSolid(MPI_Comm comm, const std::string& name, bool* solid) {
  const std::string prefix = "material_" + name + "_";
  const std::string title = "Material " + name;
  SolidMaterialParameters parameters;
  PetscBool has_model = PETSC_FALSE, has_eos = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsHasName(nullptr, prefix.c_str(), "-model", &has_model));
  PetscCall(PetscOptionsHasName(nullptr, prefix.c_str(), "-eos", &has_eos));
  const bool builtin = BuiltinSolidMaterial(name, &parameters);
  if (!builtin) parameters = UserSolidDefaults();
  *solid = builtin || has_model;
  if (!*solid) PetscFunctionReturn(0);
  PetscCheck(!has_eos, comm, PETSC_ERR_USER_INPUT,
             "-%seos: material %s is a solid (-%smodel); a solid has no equation of state",
             prefix.c_str(), name.c_str(), prefix.c_str());
  PetscOptionsBegin(comm, prefix.c_str(), title.c_str(), nullptr);
  PetscCall(SolidParametersSetFromOptions(PetscOptionsObject, comm, prefix, &parameters));
  PetscOptionsEnd();
  AddSolid(name, parameters);
  PetscFunctionReturn(0);
}

PetscErrorCode MaterialLibrary::SolidFor(MPI_Comm comm, const char* option, const std::string& name,
                                         SolidMaterialParameters* parameters) {
  PetscFunctionBeginUser;
  PetscCheck(Find(name) < 0, comm, PETSC_ERR_USER_INPUT,
             "%s %s: is a fluid material; a solid is needed here", option, name.c_str());
  if (FindSolidId(name) < 0) {
    bool solid = false;
    PetscCall(ReadSolid(comm, name, &solid));
    PetscCheck(solid, comm, PETSC_ERR_USER_INPUT,
               "%s %s: unknown material: a solid that is not built in needs -material_%s_model "
               "(elastic or j2) and its constants",
               option, name.c_str(), name.c_str());
  }
  *parameters = FindSolid(name)->parameters;
  PetscFunctionReturn(0);
}

int MaterialLibrary::AddSolid(const std::string& name, const SolidMaterialParameters& parameters) {
  solids_.push_back({name, parameters});
  return n_solids() - 1;
}

int MaterialLibrary::FindSolidId(const std::string& name) const {
  for (int id = 0; id < n_solids(); ++id) {
    if (solids_[id].name == name) return id;
  }
  return -1;
}

const SolidMaterial* MaterialLibrary::FindSolid(const std::string& name) const {
  const int id = FindSolidId(name);
  return id >= 0 ? &solids_[id] : nullptr;
}

PetscErrorCode MaterialLibrary::LookupSolid(MPI_Comm comm, const char* option,
                                            const std::string& name, int* id) const {
  PetscFunctionBeginUser;
  *id = FindSolidId(name);
  PetscCheck(*id >= 0 || Find(name) < 0, comm, PETSC_ERR_USER_INPUT,
             "%s %s: is a fluid material; a solid is needed here (the scene's solids are %s)",
             option, name.c_str(), JoinNames(SolidNames()).c_str());
  PetscCheck(*id >= 0, comm, PETSC_ERR_USER_INPUT,
             "%s %s: unknown material (the scene's solids are %s; add it to -materials)", option,
             name.c_str(), JoinNames(SolidNames()).c_str());
  PetscFunctionReturn(0);
}

std::vector<std::string> MaterialLibrary::SolidNames() const {
  std::vector<std::string> names;
  for (const SolidMaterial& material : solids_) names.push_back(material.name);
  return names;
}

}  // namespace undex::materials
