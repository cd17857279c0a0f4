// Staging of a neighbour row's particle data for the SIMD pair loops on targets without gather
// instructions worth using (AVX2 and older; on AMD Zen GCC emulates each gathered lane with a
// scalar load and an insert): the loop's per-neighbour inputs are packed per particle in groups
// of four doubles, and a row's neighbours are copied group by group into contiguous per-field
// buffers by 4 x 4 in-register transposes, which the pair loop then reads with plain vector
// loads. The values are copied, never changed, so the loop's results do not depend on the path.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace undex::sph {

// Per-particle records of kGroups x 4 doubles, 32-byte aligned (one group per vector load).
template <int kGroups>
class PackedRecords {
 public:
  static constexpr int kFields = 4 * kGroups;
  // Zeroed records in storage of their own.
  explicit PackedRecords(std::size_t n) : PackedRecords(n, &storage_, true) {}
  // Records in caller-kept storage (reused between calls; zeroed when `zero`).
  PackedRecords(std::size_t n, std::vector<double>* storage, bool zero) {
    if (storage->size() < n * kFields + 4) storage->resize(n * kFields + 4);
    const auto address = reinterpret_cast<std::uintptr_t>(storage->data());
    const std::size_t skip = ((32 - address % 32) % 32) / sizeof(double);
    records_ = storage->data() + skip;
    if (zero) std::fill(records_, records_ + n * kFields, 0.0);
  }
  double* record(std::size_t particle) { return records_ + particle * kFields; }
  const double* record(std::size_t particle) const { return records_ + particle * kFields; }

 private:
  std::vector<double> storage_;
  double* records_ = nullptr;
};

#if defined(__AVX__)
// The 4 x 4 transpose: vectors[v][lane] becomes vectors[lane][v].
inline void Transpose4x4(__m256d vectors[4]) {
  const __m256d even01 = _mm256_unpacklo_pd(vectors[0], vectors[1]);
  const __m256d odd01 = _mm256_unpackhi_pd(vectors[0], vectors[1]);
  const __m256d even23 = _mm256_unpacklo_pd(vectors[2], vectors[3]);
  const __m256d odd23 = _mm256_unpackhi_pd(vectors[2], vectors[3]);
  vectors[0] = _mm256_permute2f128_pd(even01, even23, 0x20);
  vectors[1] = _mm256_permute2f128_pd(odd01, odd23, 0x20);
  vectors[2] = _mm256_permute2f128_pd(even01, even23, 0x31);
  vectors[3] = _mm256_permute2f128_pd(odd01, odd23, 0x31);
}
#endif

// Copies field f of the records of indices[0, n) to rows[f][0, n) for every field f.
template <int kGroups>
inline void StageRow(const PackedRecords<kGroups>& records, const std::int32_t* indices,
                     std::int64_t n, double* const* rows) {
  constexpr int kFields = PackedRecords<kGroups>::kFields;
  std::int64_t k = 0;
#if defined(__AVX__)
  for (; k + 4 <= n; k += 4) {
    const double* r0 = records.record(static_cast<std::size_t>(indices[k]));
    const double* r1 = records.record(static_cast<std::size_t>(indices[k + 1]));
    const double* r2 = records.record(static_cast<std::size_t>(indices[k + 2]));
    const double* r3 = records.record(static_cast<std::size_t>(indices[k + 3]));
    for (int group = 0; group < kGroups; ++group) {
      const int offset = 4 * group;
      __m256d fields[4] = {_mm256_load_pd(r0 + offset), _mm256_load_pd(r1 + offset),
                           _mm256_load_pd(r2 + offset), _mm256_load_pd(r3 + offset)};
      Transpose4x4(fields);
      for (int field = 0; field < 4; ++field)
        _mm256_storeu_pd(rows[offset + field] + k, fields[field]);
    }
  }
#endif
  for (; k < n; ++k) {
    const double* record = records.record(static_cast<std::size_t>(indices[k]));
    for (int field = 0; field < kFields; ++field) rows[field][k] = record[field];
  }
}

// Packs fields[f][0, n) into field f of the records 0..n-1 (all 4 kGroups fields), and back:
// UnpackRecords copies field f of the records to fields[f][0, n) for f < n_fields.
template <int kGroups>
inline void PackRecords(const double* const* fields, std::size_t n,
                        PackedRecords<kGroups>* records) {
  constexpr int kFields = PackedRecords<kGroups>::kFields;
  std::size_t k = 0;
#if defined(__AVX__)
  for (; k + 4 <= n; k += 4) {
    for (int group = 0; group < kGroups; ++group) {
      const int offset = 4 * group;
      __m256d vectors[4];
      for (int field = 0; field < 4; ++field)
        vectors[field] = _mm256_loadu_pd(fields[offset + field] + k);
      Transpose4x4(vectors);
      for (int lane = 0; lane < 4; ++lane)
        _mm256_store_pd(records->record(k + lane) + offset, vectors[lane]);
    }
  }
#endif
  for (; k < n; ++k) {
    for (int field = 0; field < kFields; ++field) records->record(k)[field] = fields[field][k];
  }
}

template <int kGroups>
inline void UnpackRecords(const PackedRecords<kGroups>& records, std::size_t n, int n_fields,
                          double* const* fields) {
  std::size_t k = 0;
#if defined(__AVX__)
  for (; k + 4 <= n; k += 4) {
    for (int group = 0; group < kGroups && 4 * group < n_fields; ++group) {
      const int offset = 4 * group;
      __m256d vectors[4];
      for (int lane = 0; lane < 4; ++lane)
        vectors[lane] = _mm256_load_pd(records.record(k + lane) + offset);
      Transpose4x4(vectors);
      for (int field = 0; field < 4 && offset + field < n_fields; ++field)
        _mm256_storeu_pd(fields[offset + field] + k, vectors[field]);
    }
  }
#endif
  for (; k < n; ++k) {
    for (int field = 0; field < n_fields; ++field) fields[field][k] = records.record(k)[field];
  }
}

// Adds rows[f][0, n) to field f of the records of indices[0, n) for the fields f < n_fields
// (the others are left alone), except that field max_field takes the larger of the two instead
// of the sum. Each record field receives exactly the operations a scalar loop over k of
// `record[f] += rows[f][k]` would apply, in row order, also where an index repeats (the pair
// loops pad a row to whole vectors by repeating one particle): the four updates of a block are
// applied one after the other.
template <int kGroups>
inline void AddRowToRecords(const std::int32_t* indices, std::int64_t n, const double* const* rows,
                            int n_fields, int max_field, PackedRecords<kGroups>* records) {
  constexpr int kFields = PackedRecords<kGroups>::kFields;
  std::int64_t k = 0;
#if defined(__AVX__)
  for (; k + 4 <= n; k += 4) {
    double* targets[4];
    for (int lane = 0; lane < 4; ++lane) {
      targets[lane] = records->record(static_cast<std::size_t>(indices[k + lane]));
    }
    for (int group = 0; group < kGroups && 4 * group < n_fields; ++group) {
      const int offset = 4 * group;
      const int max_lane = max_field - offset;  // the maximum's place in the group, if there
      if (n_fields - offset == 2) {
        // Two fields: pairs of them, one 128-bit half per neighbour.
        const __m256d first = _mm256_loadu_pd(rows[offset] + k);
        const __m256d second = _mm256_loadu_pd(rows[offset + 1] + k);
        const __m256d even = _mm256_unpacklo_pd(first, second);  // neighbours 0 and 2
        const __m256d odd = _mm256_unpackhi_pd(first, second);   // neighbours 1 and 3
        const __m128d pairs[4] = {_mm256_castpd256_pd128(even), _mm256_castpd256_pd128(odd),
                                  _mm256_extractf128_pd(even, 1), _mm256_extractf128_pd(odd, 1)};
        const __m128d max_mask =
            _mm_castsi128_pd(_mm_set_epi64x(max_lane == 1 ? -1 : 0, max_lane == 0 ? -1 : 0));
        for (int lane = 0; lane < 4; ++lane) {
          double* target = targets[lane] + offset;
          const __m128d old = _mm_load_pd(target);
          // max(new, old) is the scalar `new > old ? new : old`
          const __m128d updated =
              _mm_blendv_pd(_mm_add_pd(old, pairs[lane]), _mm_max_pd(pairs[lane], old), max_mask);
          _mm_store_pd(target, updated);
        }
        continue;
      }
      // Four fields of four neighbours, transposed to one vector per neighbour.
      __m256d lanes[4];
      for (int field = 0; field < 4; ++field)
        lanes[field] = _mm256_loadu_pd(rows[offset + field] + k);
      Transpose4x4(lanes);
      const bool has_max = max_lane >= 0 && max_lane < 4;
      const __m256d max_mask =
          _mm256_castsi256_pd(_mm256_set_epi64x(max_lane == 3 ? -1 : 0, max_lane == 2 ? -1 : 0,
                                                max_lane == 1 ? -1 : 0, max_lane == 0 ? -1 : 0));
      for (int lane = 0; lane < 4; ++lane) {
        double* target = targets[lane] + offset;
        const __m256d old = _mm256_load_pd(target);
        __m256d updated = _mm256_add_pd(old, lanes[lane]);
        if (has_max) {
          updated = _mm256_blendv_pd(updated, _mm256_max_pd(lanes[lane], old), max_mask);
        }
        _mm256_store_pd(target, updated);
      }
    }
  }
#endif
  for (; k < n; ++k) {
    double* record = records->record(static_cast<std::size_t>(indices[k]));
    for (int field = 0; field < n_fields && field < kFields; ++field) {
      const double value = rows[field][k];
      record[field] = field == max_field ? (value > record[field] ? value : record[field])
                                         : record[field] + value;
    }
  }
}

// Contiguous per-row buffers: n_fields arrays of the longest row's length rounded up to whole
// vectors of four.
class RowBuffers {
 public:
  RowBuffers(const std::vector<std::int64_t>& offsets, int n_fields) {
    if (n_fields == 0) return;  // (the path that stages nothing does not pay for the scan)
    std::int64_t longest = 0;
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
      longest = std::max(longest, offsets[i + 1] - offsets[i]);
    }
    stride_ = static_cast<std::size_t>((longest + 3) / 4 * 4);
    storage_.assign(stride_ * static_cast<std::size_t>(n_fields), 0.0);
  }
  double* field(int index) { return storage_.data() + stride_ * static_cast<std::size_t>(index); }
  std::size_t stride() const { return stride_; }

 private:
  std::size_t stride_ = 0;
  std::vector<double> storage_;
};

}  // namespace undex::sph
