// SPH shell output; see shell_particle_output.hpp. Each rank writes its owned particles as
// contiguous rows.
#include "sph_shell/shell_particle_output.hpp"

#include <cstdint>
#include <cstdio>
#include <vector>

#include "io/hdf5_io.hpp"

namespace undex::sph_shell {

namespace {

// Membrane forces [N/m] and moments [N m/m] per particle, in its co-rotational frame.
const char* const kResultantNames[6] = {"N_xx", "N_yy", "N_xy", "M_xx", "M_yy", "M_xy"};
const char* const kVectorNames[4] = {"coordinates", "displacement", "velocity", "director"};

}  // namespace

PetscErrorCode WriteShellParticlesGroup(hid_t file, const std::string& group_path,
                                        const SphShellSolver& solver, double time, bool* ok) {
  PetscFunctionBeginUser;
  MPI_Comm comm = solver.comm();
  std::vector<double> vectors[4], plastic_strain, damage, resultants, broken_bonds;
  solver.OutputFields(&vectors[0], &vectors[1], &vectors[2], &vectors[3], &plastic_strain, &damage,
                      &resultants, &broken_bonds);
  const long local = static_cast<long>(plastic_strain.size());
  long offset = 0;
  PetscCallMPI(MPI_Exscan(&local, &offset, 1, MPI_LONG, MPI_SUM, comm));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) offset = 0;
  const hsize_t rows = local, start = offset, global_rows = solver.global_particles();
  io::Hdf5QuietErrors quiet;
  io::Hdf5Id links(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(links.get(), 1);
  io::Hdf5Id group(H5Gcreate2(file, group_path.c_str(), links.get(), H5P_DEFAULT, H5P_DEFAULT));
  bool good = group.valid();
  // One vertex cell per particle: the XDMF Polyvertex connectivity (without it ParaView reads the
  // points but renders nothing).
  std::vector<std::int64_t> vertex(local);
  for (long k = 0; k < local; ++k) vertex[k] = offset + k;
  good = good && io::WriteRows(group.get(), "vertex", H5T_NATIVE_INT64, vertex.data(), rows, 0,
                               start, global_rows) >= 0;
  for (int v = 0; v < 4; ++v)
    good = good && io::WriteRows(group.get(), kVectorNames[v], H5T_NATIVE_DOUBLE, vectors[v].data(),
                                 rows, 3, start, global_rows) >= 0;
  good = good && io::WriteRows(group.get(), "plastic_strain", H5T_NATIVE_DOUBLE,
                               plastic_strain.data(), rows, 0, start, global_rows) >= 0;
  good = good && io::WriteRows(group.get(), "damage", H5T_NATIVE_DOUBLE, damage.data(), rows, 0,
                               start, global_rows) >= 0;
  good = good && io::WriteRows(group.get(), "broken_bonds", H5T_NATIVE_DOUBLE, broken_bonds.data(),
                               rows, 0, start, global_rows) >= 0;
  std::vector<double> component(local);
  for (int c = 0; c < 6; ++c) {
    for (long i = 0; i < local; ++i) component[i] = resultants[6 * i + c];
    good = good && io::WriteRows(group.get(), kResultantNames[c], H5T_NATIVE_DOUBLE,
                                 component.data(), rows, 0, start, global_rows) >= 0;
  }
  good = good && io::WriteScalarAttribute(group.get(), "time", H5T_NATIVE_DOUBLE, &time) >= 0;
  *ok = good;
  PetscFunctionReturn(0);
}

std::string ShellParticlesXdmfGrid(const std::string& name, const std::string& h5_file_name,
                                   const std::string& group_path, long n_particles,
                                   const double* time) {
  std::string text;
  char line[1024];
  const std::string path = h5_file_name + ":/" + group_path + "/";
  std::snprintf(line, sizeof(line), "<Grid Name=\"%s\" GridType=\"Uniform\">\n", name.c_str());
  text += line;
  if (time) {
    std::snprintf(line, sizeof(line), "<Time Value=\"%.17g\"/>\n", *time);
    text += line;
  }
  std::snprintf(line, sizeof(line),
                "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%ld\" "
                "NodesPerElement=\"1\">\n<DataItem Dimensions=\"%ld\" NumberType=\"Int\" "
                "Precision=\"8\" Format=\"HDF\">%svertex</DataItem>\n</Topology>\n"
                "<Geometry GeometryType=\"XYZ\">\n<DataItem Dimensions=\"%ld 3\" "
                "NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%scoordinates</DataItem>\n"
                "</Geometry>\n",
                n_particles, n_particles, path.c_str(), n_particles, path.c_str());
  text += line;
  for (int v = 1; v < 4; ++v) {
    std::snprintf(line, sizeof(line),
                  "<Attribute Name=\"%s\" AttributeType=\"Vector\" Center=\"Node\">\n"
                  "<DataItem Dimensions=\"%ld 3\" NumberType=\"Float\" Precision=\"8\" "
                  "Format=\"HDF\">%s%s</DataItem>\n</Attribute>\n",
                  kVectorNames[v], n_particles, path.c_str(), kVectorNames[v]);
    text += line;
  }
  for (const char* field :
       {"plastic_strain", "damage", "broken_bonds", kResultantNames[0], kResultantNames[1],
        kResultantNames[2], kResultantNames[3], kResultantNames[4], kResultantNames[5]}) {
    std::snprintf(line, sizeof(line),
                  "<Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n"
                  "<DataItem Dimensions=\"%ld\" NumberType=\"Float\" Precision=\"8\" "
                  "Format=\"HDF\">%s%s</DataItem>\n</Attribute>\n",
                  field, n_particles, path.c_str(), field);
    text += line;
  }
  text += "</Grid>\n";
  return text;
}

io::FieldWriter::CompanionGrid ShellParticlesFieldGrid(const SphShellSolver& solver,
                                                       std::function<double()> time) {
  io::FieldWriter::CompanionGrid grid;
  grid.group = "shell";
  grid.write = [&solver, time](hid_t file, const std::string& frame) {
    bool good = false;
    const PetscErrorCode error =
        WriteShellParticlesGroup(file, "shell/" + frame, solver, time(), &good);
    return error == 0 && good;
  };
  grid.xdmf = [&solver](const std::string& frame, const double* frame_time) {
    return ShellParticlesXdmfGrid("shell", "fields.h5", "shell/" + frame, solver.global_particles(),
                                  frame_time);
  };
  return grid;
}

PetscErrorCode ShellParticlesFiguresJson(const SphShellSolver& solver, io::Json* figures) {
  double max_plastic_strain = 0.0, max_damage = 0.0;
  PetscFunctionBeginUser;
  PetscCall(solver.MaxPlasticStrainAndDamage(&max_plastic_strain, &max_damage));
  figures->Set("particles", solver.global_particles())
      .Set("mass", solver.total_mass())
      .Set("steps", solver.steps())
      .Set("time_step", solver.time_step())
      .Set("stable_time_step", solver.stable_dt())
      .Set("max_plastic_strain", max_plastic_strain)
      .Set("max_damage", max_damage);
  PetscFunctionReturn(0);
}

io::Json ShellParticlesEnergyJson(const SphShellSolver& solver) {
  const ShellEnergies& e = solver.energies();
  return io::Json::Object()
      .Set("initial_kinetic_energy", e.initial_kinetic)
      .Set("kinetic_energy", e.kinetic)
      .Set("internal_energy", e.internal)
      .Set("mode_control_energy", e.mode_control)
      .Set("external_work", e.external_work)
      .Set("damped_energy", e.damped);
}

}  // namespace undex::sph_shell
