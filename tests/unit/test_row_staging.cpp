// The row staging of the pair loops on targets without SIMD gathers and scatters
// (row_staging.hpp): staged rows are exact copies of the records, packing and unpacking copy the
// fields, and the record updates equal the scalar sums and maxima bit for bit, for rows of every
// length modulo the vector width; and the same for the single-precision records of the
// mixed-precision loop (rounding once, on packing, and widening exactly on unpacking).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "sph/row_staging.hpp"

namespace undex::sph {
namespace {

constexpr int kGroups = 3;
constexpr int kFields = 4 * kGroups;

// A row of n distinct indices into `count` particles, in random order.
std::vector<std::int32_t> RandomRow(std::size_t count, std::size_t n, std::mt19937* generator) {
  std::vector<std::int32_t> all(count);
  std::iota(all.begin(), all.end(), 0);
  std::shuffle(all.begin(), all.end(), *generator);
  return {all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n)};
}

TEST(RowStaging, StagedRowsCopyTheRecords) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const std::size_t count = 50;
  PackedRecords<kGroups> records(count);
  for (std::size_t k = 0; k < count; ++k) {
    for (int field = 0; field < kFields; ++field) records.record(k)[field] = value(generator);
  }
  for (std::size_t n : {0, 1, 3, 4, 5, 8, 11, 41}) {
    const std::vector<std::int32_t> row = RandomRow(count, n, &generator);
    const std::vector<std::int64_t> offsets = {0, static_cast<std::int64_t>(n)};
    RowBuffers buffers(offsets, kFields);
    double* rows[kFields];
    for (int field = 0; field < kFields; ++field) rows[field] = buffers.field(field);
    StageRow(records, row.data(), static_cast<std::int64_t>(n), rows);
    for (std::size_t k = 0; k < n; ++k) {
      for (int field = 0; field < kFields; ++field) {
        ASSERT_EQ(rows[field][k], records.record(static_cast<std::size_t>(row[k]))[field])
            << "row length " << n << ", entry " << k << ", field " << field;
      }
    }
  }
}

// Packing fields into records and unpacking them (all fields, or the first n_fields) copies
// every value, for counts of every length modulo the vector width.
TEST(RowStaging, PackedRecordsRoundTripTheFields) {
  std::mt19937 generator(5);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (std::size_t count : {0, 1, 3, 4, 9, 30}) {
    std::vector<std::vector<double>> fields(kFields, std::vector<double>(count));
    const double* inputs[kFields];
    for (int field = 0; field < kFields; ++field) {
      for (double& entry : fields[field]) entry = value(generator);
      inputs[field] = fields[field].data();
    }
    PackedRecords<kGroups> records(count);
    PackRecords(inputs, count, &records);
    for (std::size_t k = 0; k < count; ++k) {
      for (int field = 0; field < kFields; ++field) {
        ASSERT_EQ(records.record(k)[field], fields[field][k])
            << "count " << count << ", record " << k << ", field " << field;
      }
    }
    for (int n_fields : {kFields, 6}) {
      std::vector<std::vector<double>> outputs(kFields, std::vector<double>(count, 7.0));
      double* targets[kFields];
      for (int field = 0; field < kFields; ++field) targets[field] = outputs[field].data();
      UnpackRecords(records, count, n_fields, targets);
      for (int field = 0; field < kFields; ++field) {
        for (std::size_t k = 0; k < count; ++k) {
          ASSERT_EQ(outputs[field][k], field < n_fields ? fields[field][k] : 7.0)
              << "count " << count << ", " << n_fields << " fields, entry " << k << ", field "
              << field;
        }
      }
    }
  }
}

// All fields, and the loops' partial sets (six: the maximum in a group of two; ten: in a group
// of four, then a group of two); the fields past n_fields stay as they were.
TEST(RowStaging, RecordUpdatesEqualScalarSumsAndMaxima) {
  for (int n_fields : {kFields, 10, 6}) {
    std::mt19937 generator(11);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    const std::size_t count = 60;
    const int max_field = 5;
    PackedRecords<kGroups> records(count);
    std::vector<double> expected(count * kFields);
    for (std::size_t k = 0; k < count; ++k) {
      for (int field = 0; field < kFields; ++field) {
        records.record(k)[field] = expected[k * kFields + field] = value(generator);
      }
    }
    // Several rows in turn, so that records receive several updates; and the same rows padded
    // to whole vectors with one more particle repeated (as the pair loops pad a row with i), whose
    // updates in one block must apply one after the other.
    const std::pair<std::size_t, bool> rows_in_turn[] = {
        {1, false},  {2, false}, {4, false}, {7, false}, {12, false}, {41, false},
        {43, false}, {1, true},  {2, true},  {7, true},  {41, true}};
    for (const auto& [length, padded] : rows_in_turn) {
      std::vector<std::int32_t> row = RandomRow(count, length + 1, &generator);
      const std::int32_t repeated = row.back();
      row.pop_back();
      while (padded && row.size() % 4 != 0) row.push_back(repeated);
      const std::size_t n = row.size();
      const std::vector<std::int64_t> offsets = {0, static_cast<std::int64_t>(n)};
      RowBuffers buffers(offsets, kFields);
      double* rows[kFields];
      for (int field = 0; field < kFields; ++field) {
        rows[field] = buffers.field(field);
        for (std::size_t k = 0; k < n; ++k) rows[field][k] = value(generator);
      }
      AddRowToRecords(row.data(), static_cast<std::int64_t>(n), rows, n_fields, max_field,
                      &records);
      for (std::size_t k = 0; k < n; ++k) {
        for (int field = 0; field < n_fields; ++field) {
          double& target = expected[static_cast<std::size_t>(row[k]) * kFields + field];
          target = field == max_field ? std::max(target, rows[field][k]) : target + rows[field][k];
        }
      }
      for (std::size_t k = 0; k < count; ++k) {
        for (int field = 0; field < kFields; ++field) {
          ASSERT_EQ(records.record(k)[field], expected[k * kFields + field])
              << n_fields << " fields, after a row of " << n << ": particle " << k << ", field "
              << field;
        }
      }
    }
  }
}

// The single-precision records (two groups of eight floats, twelve fields staged as the
// mixed-precision loop stages them): staged rows are exact copies.
TEST(RowStagingSingle, StagedRowsCopyTheRecords) {
  std::mt19937 generator(17);
  std::uniform_real_distribution<float> value(-1.0f, 1.0f);
  const std::size_t count = 60;
  constexpr int kStaged = 12;
  PackedRecords<2, float> records(count);
  for (std::size_t k = 0; k < count; ++k) {
    for (int field = 0; field < 16; ++field) records.record(k)[field] = value(generator);
  }
  for (std::size_t n : {0, 1, 7, 8, 9, 16, 41}) {
    const std::vector<std::int32_t> row = RandomRow(count, n, &generator);
    std::vector<std::vector<float>> buffers(kStaged, std::vector<float>(n));
    float* rows[kStaged];
    for (int field = 0; field < kStaged; ++field) rows[field] = buffers[field].data();
    StageRow(records, row.data(), static_cast<std::int64_t>(n), kStaged, rows);
    for (std::size_t k = 0; k < n; ++k) {
      for (int field = 0; field < kStaged; ++field) {
        ASSERT_EQ(rows[field][k], records.record(static_cast<std::size_t>(row[k]))[field])
            << "row length " << n << ", entry " << k << ", field " << field;
      }
    }
  }
}

// Packing rounds field - shift to float once (what a scalar cast gives); unpacking widens the
// first n_fields of one-group records to double exactly and leaves the other outputs alone.
TEST(RowStagingSingle, PackingRoundsOnceAndUnpackingWidensExactly) {
  std::mt19937 generator(19);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  constexpr int kPacked = 12;
  for (std::size_t count : {0, 1, 7, 8, 9, 30}) {
    std::vector<std::vector<double>> fields(kPacked, std::vector<double>(count));
    const double* inputs[kPacked];
    double shifts[kPacked];
    for (int field = 0; field < kPacked; ++field) {
      for (double& entry : fields[field]) entry = 10.0 + value(generator);
      inputs[field] = fields[field].data();
      shifts[field] = field < 3 ? 10.0 + 0.1 * field : 0.0;
    }
    PackedRecords<2, float> records(count);
    PackRecords(inputs, shifts, count, kPacked, &records);
    for (std::size_t k = 0; k < count; ++k) {
      for (int field = 0; field < kPacked; ++field) {
        ASSERT_EQ(records.record(k)[field], static_cast<float>(fields[field][k] - shifts[field]))
            << "count " << count << ", record " << k << ", field " << field;
      }
    }
    PackedRecords<1, float> sums(count);
    for (std::size_t k = 0; k < count; ++k) {
      for (int field = 0; field < 8; ++field) sums.record(k)[field] = records.record(k)[field];
    }
    for (int n_fields : {8, 6}) {
      std::vector<std::vector<double>> outputs(8, std::vector<double>(count, 7.0));
      double* targets[8];
      for (int field = 0; field < 8; ++field) targets[field] = outputs[field].data();
      UnpackRecords(sums, count, n_fields, targets);
      for (int field = 0; field < 8; ++field) {
        for (std::size_t k = 0; k < count; ++k) {
          const double expected =
              field < n_fields ? static_cast<double>(sums.record(k)[field]) : 7.0;
          ASSERT_EQ(outputs[field][k], expected) << "count " << count << ", " << n_fields
                                                 << " fields, entry " << k << ", field " << field;
        }
      }
    }
  }
}

// As RecordUpdatesEqualScalarSumsAndMaxima, for the float records of the sums (eight fields; the
// loop updates six with the maximum in the fifth place), rows padded to whole vectors of eight.
TEST(RowStagingSingle, RecordUpdatesEqualScalarSumsAndMaxima) {
  for (int n_fields : {8, 6}) {
    std::mt19937 generator(23);
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    const std::size_t count = 60;
    const int max_field = 5;
    PackedRecords<1, float> records(count);
    std::vector<float> expected(count * 8);
    for (std::size_t k = 0; k < count; ++k) {
      for (int field = 0; field < 8; ++field) {
        records.record(k)[field] = expected[k * 8 + field] = value(generator);
      }
    }
    const std::pair<std::size_t, bool> rows_in_turn[] = {
        {1, false},  {3, false}, {8, false}, {9, false}, {16, false}, {41, false},
        {47, false}, {1, true},  {3, true},  {9, true},  {41, true}};
    for (const auto& [length, padded] : rows_in_turn) {
      std::vector<std::int32_t> row = RandomRow(count, length + 1, &generator);
      const std::int32_t repeated = row.back();
      row.pop_back();
      while (padded && row.size() % 8 != 0) row.push_back(repeated);
      const std::size_t n = row.size();
      std::vector<std::vector<float>> buffers(8, std::vector<float>(n));
      float* rows[8];
      for (int field = 0; field < 8; ++field) {
        rows[field] = buffers[field].data();
        for (std::size_t k = 0; k < n; ++k) rows[field][k] = value(generator);
      }
      AddRowToRecords(row.data(), static_cast<std::int64_t>(n), rows, n_fields, max_field,
                      &records);
      for (std::size_t k = 0; k < n; ++k) {
        for (int field = 0; field < n_fields; ++field) {
          float& target = expected[static_cast<std::size_t>(row[k]) * 8 + field];
          target = field == max_field ? std::max(target, rows[field][k]) : target + rows[field][k];
        }
      }
      for (std::size_t k = 0; k < count; ++k) {
        for (int field = 0; field < 8; ++field) {
          ASSERT_EQ(records.record(k)[field], expected[k * 8 + field])
              << n_fields << " fields, after a row of " << n << ": particle " << k << ", field "
              << field;
        }
      }
    }
  }
}

}  // namespace
}  // namespace undex::sph
