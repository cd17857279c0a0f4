// libFuzzer harness of the checkpoint reader (io/checkpoint.cpp): the first byte picks
// - raw: the rest of the input is DIR/checkpoint.h5 as it stands (seeds: checkpoints of short
// runs),
// - built: the rest drives a well-formed HDF5 file whose attributes, datasets, lengths and types
//   the input chooses (each present or not, of the right or a wrong type and length), so that the
//   reader's own checks are exercised beyond what random bytes get past the HDF5 library.
// Then ReadCheckpoint reads it. Any outcome but a crash, a hang or a sanitizer report passes.
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_common.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_io.hpp"
#include "sph/particles.hpp"

namespace {

// A value of the interesting kinds for a count, a length or a version: small, negative, huge.
std::int64_t PickInteger(FuzzedDataProvider& input) {
  static const std::int64_t kSpecial[] = {0,
                                          1,
                                          2,
                                          3,
                                          -1,
                                          -2,
                                          4,
                                          1000,
                                          1ll << 31,
                                          (1ll << 31) - 1,
                                          1ll << 40,
                                          1ll << 62,
                                          std::numeric_limits<std::int64_t>::min()};
  if (input.ConsumeBool()) return input.PickValueInArray(kSpecial);
  return input.ConsumeIntegralInRange<std::int64_t>(-8, 64);
}

double PickReal(FuzzedDataProvider& input) {
  static const double kSpecial[] = {0.0,
                                    1e-6,
                                    -1.0,
                                    1e308,
                                    std::numeric_limits<double>::infinity(),
                                    -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::quiet_NaN()};
  if (input.ConsumeBool()) return input.PickValueInArray(kSpecial);
  return input.ConsumeFloatingPoint<double>();
}

// One of the native types the checkpoint uses, so that a wrong type is tried too.
hid_t PickType(FuzzedDataProvider& input, hid_t right) {
  if (input.ConsumeIntegralInRange(0, 3) != 0) return right;
  switch (input.ConsumeIntegralInRange(0, 4)) {
    case 0:
      return H5T_NATIVE_INT;
    case 1:
      return H5T_NATIVE_LONG;
    case 2:
      return H5T_NATIVE_DOUBLE;
    case 3:
      return H5T_NATIVE_INT64;
    default:
      return H5T_NATIVE_FLOAT;
  }
}

// Writes a scalar attribute of the chosen type holding `value` (converted by HDF5).
void WriteAttribute(hid_t object, const char* name, hid_t type, double value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attribute);
  H5Sclose(space);
}

// Writes a 1-D dataset of `length` rows (at most 4096 are stored; longer ones are declared,
// chunked and left unwritten, so the file stays small) of the chosen type.
void WriteDataset(FuzzedDataProvider& input, hid_t location, const char* name, hid_t type,
                  std::int64_t length) {
  if (length < 0) length = 0;
  const hsize_t rows = static_cast<hsize_t>(length);
  const hsize_t stored = rows < 4096 ? rows : 0;
  const hid_t space = H5Screate_simple(1, &rows, nullptr);
  const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
  if (stored == 0 && rows > 0) {
    const hsize_t chunk = 1024;
    H5Pset_chunk(properties, 1, &chunk);
  }
  const hid_t dataset =
      H5Dcreate2(location, name, type, space, H5P_DEFAULT, properties, H5P_DEFAULT);
  if (stored > 0) {
    std::vector<double> values(stored);
    for (double& value : values) value = input.ConsumeBool() ? PickReal(input) : 0.0;
    H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  H5Dclose(dataset);
  H5Pclose(properties);
  H5Sclose(space);
}

// The checkpoint layout of io/checkpoint.cpp, each part present or not, right or wrong.
void BuildCheckpoint(FuzzedDataProvider& input, const std::string& path) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) return;
  const std::int64_t n_ranks = input.ConsumeBool() ? 1 : PickInteger(input);
  const std::int64_t n_particles =
      input.ConsumeBool() ? input.ConsumeIntegralInRange(0, 16) : PickInteger(input);
  const struct {
    const char* name;
    hid_t type;
    double value;
  } attributes[] = {
      {"format_version", H5T_NATIVE_INT, input.ConsumeBool() ? 3.0 : (double)PickInteger(input)},
      {"time", H5T_NATIVE_DOUBLE, PickReal(input)},
      {"step", H5T_NATIVE_LONG, (double)PickInteger(input)},
      {"n_ranks", H5T_NATIVE_INT, (double)n_ranks},
      {"n_particles", H5T_NATIVE_LONG, (double)n_particles},
      {"dim", H5T_NATIVE_INT, input.ConsumeBool() ? 2.0 : (double)PickInteger(input)}};
  for (const auto& attribute : attributes)
    if (input.ConsumeIntegralInRange(0, 7) != 0)
      WriteAttribute(file, attribute.name, PickType(input, attribute.type), attribute.value);
  if (input.ConsumeIntegralInRange(0, 7) != 0) {
    const std::int64_t length = input.ConsumeBool() ? n_ranks : PickInteger(input);
    const hsize_t rows = length < 0 ? 0 : static_cast<hsize_t>(length < 64 ? length : 64);
    std::vector<std::int64_t> counts(rows);
    for (std::int64_t& count : counts)
      count = input.ConsumeBool() ? n_particles : PickInteger(input);
    const hid_t space = H5Screate_simple(1, &rows, nullptr);
    const hid_t dataset = H5Dcreate2(file, "rank_counts", PickType(input, H5T_NATIVE_INT64), space,
                                     H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (rows > 0) H5Dwrite(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, counts.data());
    H5Dclose(dataset);
    H5Sclose(space);
  }
  for (const char* name : {"solver_state", "domain_state"})
    if (input.ConsumeIntegralInRange(0, 7) != 0)
      WriteDataset(input, file, name, PickType(input, H5T_NATIVE_DOUBLE),
                   input.ConsumeIntegralInRange(0, 32));
  if (input.ConsumeIntegralInRange(0, 7) != 0) {
    const hid_t values = H5Gcreate2(file, "values", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const int n_values = input.ConsumeIntegralInRange(0, 4);
    for (int i = 0; i < n_values; ++i) {
      const std::string name = input.ConsumeRandomLengthString(300);
      if (!name.empty() && H5Aexists(values, name.c_str()) == 0)
        WriteAttribute(values, name.c_str(), PickType(input, H5T_NATIVE_DOUBLE), PickReal(input));
    }
    H5Gclose(values);
  }
  if (input.ConsumeIntegralInRange(0, 7) != 0) {
    const hid_t group = H5Gcreate2(file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    undex::sph::Particles particles;
    particles.ForEachField([&](const char* name, auto& field) {
      using Value = typename std::decay_t<decltype(field)>::value_type;
      if (input.ConsumeIntegralInRange(0, 15) == 0) return;
      const std::int64_t length =
          input.ConsumeIntegralInRange(0, 7) ? n_particles : PickInteger(input);
      WriteDataset(input, group, name, PickType(input, undex::io::Hdf5NativeType<Value>()), length);
    });
    H5Gclose(group);
  }
  H5Fclose(file);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  undex::fuzz::InitializePetsc();
  if (size == 0) return 0;
  static const std::string directory = undex::fuzz::ScratchPath(".d");
  mkdir(directory.c_str(), 0700);
  const std::string path = undex::io::CheckpointPath(directory);
  if (data[0] & 1) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the wrong parts are meant: no HDF5 reports
    FuzzedDataProvider input(data + 1, size - 1);
    BuildCheckpoint(input, path);
  } else if (!undex::fuzz::WriteBytes(path, data + 1, size - 1)) {
    return 0;
  }
  undex::sph::Particles particles;
  undex::io::CheckpointState state;
  undex::io::CheckpointInfo info;
  undex::io::ReadCheckpoint(PETSC_COMM_WORLD, directory, &particles, &state, &info);
  std::remove(path.c_str());
  return 0;
}
