// The row staging of the pair loops on targets without SIMD gathers and scatters
// (row_staging.hpp): staged rows are exact copies of the records, and the record updates equal
// the scalar sums and maxima bit for bit, for rows of every length modulo the vector width.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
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

TEST(RowStaging, RecordUpdatesEqualScalarSumsAndMaxima) {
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
  // Several rows in turn, so that records receive several updates.
  for (std::size_t n : {1, 2, 4, 7, 12, 41, 43}) {
    const std::vector<std::int32_t> row = RandomRow(count, n, &generator);
    const std::vector<std::int64_t> offsets = {0, static_cast<std::int64_t>(n)};
    RowBuffers buffers(offsets, kFields);
    double* rows[kFields];
    for (int field = 0; field < kFields; ++field) {
      rows[field] = buffers.field(field);
      for (std::size_t k = 0; k < n; ++k) rows[field][k] = value(generator);
    }
    AddRowToRecords(row.data(), static_cast<std::int64_t>(n), rows, max_field, &records);
    for (std::size_t k = 0; k < n; ++k) {
      for (int field = 0; field < kFields; ++field) {
        double& target = expected[static_cast<std::size_t>(row[k]) * kFields + field];
        target = field == max_field ? std::max(target, rows[field][k]) : target + rows[field][k];
      }
    }
    for (std::size_t k = 0; k < count; ++k) {
      for (int field = 0; field < kFields; ++field) {
        ASSERT_EQ(records.record(k)[field], expected[k * kFields + field])
            << "after a row of " << n << ": particle " << k << ", field " << field;
      }
    }
  }
}

}  // namespace
}  // namespace undex::sph
