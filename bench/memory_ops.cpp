// Benchmark (not a test): the cost of the pair loop's memory operations on this machine, one
// core. The fluid force loop (src/sph/fluid_rates.cpp) reads 12 fields of each neighbour j
// through its index (SIMD gathers) and adds to 6 accumulators of j (gather, add, scatter); this
// measures those two operations alone, over a 64k-entry field (the L2-resident working set of
// a 64k-particle box's hot fields is of that order) with neighbour-list-like indices (each row of
// 40 distinct indices within 2000 entries of a base that moves along the field), written as the
// force loop is (`omp simd`, so the compiler emits the same gathers and scatters), and the same
// read-modify-write as a scalar loop for comparison.
// Run: build/bench/memory_ops [rows per pass, default 26214]
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace {

constexpr int kField = 1 << 16;  // entries of one field
constexpr int kRow = 40;         // unique pairs per particle in the benchmark box
constexpr int kSpread = 2000;    // neighbours lie within this many entries of the base
constexpr int kPasses = 40;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  const long rows = argc > 1 ? std::atol(argv[1]) : 26214;
  std::vector<double> field(kField), accumulator(kField, 0.0);
  for (int k = 0; k < kField; ++k) field[k] = 1e-3 * k;
  std::vector<std::int32_t> indices(rows * kRow);
  std::mt19937 random(7);
  for (long i = 0; i < rows; ++i) {
    const int base = static_cast<int>((i * 3) % kField);
    std::vector<int> row;
    while (static_cast<int>(row.size()) < kRow) {  // distinct in a row, as in the neighbour list
      const int j = (base + static_cast<int>(random() % kSpread)) % kField;
      bool seen = false;
      for (const int k : row) seen = seen || k == j;
      if (!seen) row.push_back(j);
    }
    for (int k = 0; k < kRow; ++k) indices[i * kRow + k] = row[k];
  }
  const std::int32_t* __restrict index = indices.data();
  const double* __restrict in = field.data();
  double* __restrict out = accumulator.data();
  const double n_elements = static_cast<double>(kPasses) * rows * kRow;

  double checksum = 0.0;
  auto start = std::chrono::steady_clock::now();
  for (int pass = 0; pass < kPasses; ++pass) {
    for (long i = 0; i < rows; ++i) {
      double sum = 0.0;
#pragma omp simd reduction(+ : sum)
      for (long k = i * kRow; k < (i + 1) * kRow; ++k) sum += in[index[k]];
      checksum += sum;
    }
  }
  const double gather = Seconds(start) / n_elements * 1e9;

  start = std::chrono::steady_clock::now();
  for (int pass = 0; pass < kPasses; ++pass) {
    for (long i = 0; i < rows; ++i) {
      const double add = 1e-9 * i;
#pragma omp simd
      for (long k = i * kRow; k < (i + 1) * kRow; ++k) out[index[k]] += add;
    }
  }
  const double scatter = Seconds(start) / n_elements * 1e9;

  start = std::chrono::steady_clock::now();
  for (int pass = 0; pass < kPasses; ++pass) {
    for (long i = 0; i < rows; ++i) {
      const double add = 1e-9 * i;
      for (long k = i * kRow; k < (i + 1) * kRow; ++k) out[index[k]] += add;
    }
  }
  const double scalar = Seconds(start) / n_elements * 1e9;
  for (const double v : accumulator) checksum += v;

  std::printf("gathered load (SIMD): %.3f ns per element\n", gather);
  std::printf("gathered add (SIMD gather + scatter): %.3f ns per element\n", scatter);
  std::printf("gathered add (scalar): %.3f ns per element\n", scalar);
  std::printf(
      "the force loop's 12 loads + 6 adds per pair: %.2f ns per pair (SIMD), %.2f ns with "
      "scalar adds\n",
      12 * gather + 6 * scatter, 12 * gather + 6 * scalar);
  std::printf("(checksum %g)\n", checksum);
  return 0;
}
