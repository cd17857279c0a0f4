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

// Per-particle records of kGroups groups of 32 bytes (4 doubles or 8 floats), 32-byte aligned
// (one group per vector load).
template <int kGroups, class T = double>
class PackedRecords {
 public:
  static constexpr int kLanes = static_cast<int>(32 / sizeof(T));
  static constexpr int kFields = kLanes * kGroups;
  // Zeroed records in storage of their own.
  explicit PackedRecords(std::size_t n) : PackedRecords(n, &storage_, true) {}
  // Records in caller-kept storage (reused between calls; zeroed when `zero`).
  PackedRecords(std::size_t n, std::vector<T>* storage, bool zero) {
    if (storage->size() < n * kFields + kLanes) storage->resize(n * kFields + kLanes);
    const auto address = reinterpret_cast<std::uintptr_t>(storage->data());
    const std::size_t skip = ((32 - address % 32) % 32) / sizeof(T);
    records_ = storage->data() + skip;
    if (zero) std::fill(records_, records_ + n * kFields, T(0));
  }
  T* record(std::size_t particle) { return records_ + particle * kFields; }
  const T* record(std::size_t particle) const { return records_ + particle * kFields; }

 private:
  std::vector<T> storage_;
  T* records_ = nullptr;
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

// A row's indices[0, n) to out[0, n) and `pad` to out[n, n_padded) (inline: a library copy
// call per row costs about as much as the copy). n <= n_padded.
inline void CopyPaddedRow(const std::int32_t* indices, std::int64_t n, std::int64_t n_padded,
                          std::int32_t pad, std::int32_t* out) {
  std::int64_t k = 0;
#if defined(__AVX__)
  for (; k + 8 <= n; k += 8) {
    __m256i block = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(indices + k));
    asm("" : "+x"(block));  // (opaque to GCC, which would turn the loop into a memcpy call)
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + k), block);
  }
#endif
  for (; k < n_padded; ++k) out[k] = k < n ? indices[k] : pad;  // (a select: not a memcpy)
}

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

// The single-precision records of the mixed-precision loop (fluid_rates.hpp FluidPrecision):
// groups of eight floats, a row staged eight neighbours at a time. The same contract as the
// double functions above: values are copied, never changed; a record field receives a row's
// updates in row order, also where an index repeats.
#if defined(__AVX__)
// A 4 x 4 transpose within each 128-bit half: v[r] holds rows r of two 4 x 4 blocks (low and
// high half); afterwards v[c] holds their columns c.
inline void Transpose4x4InHalves(__m256 v[4]) {
  const __m256 u0 = _mm256_unpacklo_ps(v[0], v[1]);
  const __m256 u1 = _mm256_unpackhi_ps(v[0], v[1]);
  const __m256 u2 = _mm256_unpacklo_ps(v[2], v[3]);
  const __m256 u3 = _mm256_unpackhi_ps(v[2], v[3]);
  v[0] = _mm256_shuffle_ps(u0, u2, _MM_SHUFFLE(1, 0, 1, 0));
  v[1] = _mm256_shuffle_ps(u0, u2, _MM_SHUFFLE(3, 2, 3, 2));
  v[2] = _mm256_shuffle_ps(u1, u3, _MM_SHUFFLE(1, 0, 1, 0));
  v[3] = _mm256_shuffle_ps(u1, u3, _MM_SHUFFLE(3, 2, 3, 2));
}

// Fields [offset, offset + 4) of the eight records r[0..8) to rows[offset + f][k, k + 8):
// v_m = (r_m | r_(m+4)) per half, transposed.
inline void StageFourFieldsOfEight(const float* const r[8], int offset, float* const* rows,
                                   std::int64_t k) {
  __m256 v[4];
  for (int m = 0; m < 4; ++m) {
    v[m] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_load_ps(r[m] + offset)),
                                _mm_load_ps(r[m + 4] + offset), 1);
  }
  Transpose4x4InHalves(v);
  for (int field = 0; field < 4; ++field) _mm256_storeu_ps(rows[offset + field] + k, v[field]);
}
#endif

// Packs fields[f][0, n) - shifts[f], rounded to float, into field f of the records 0..n-1 for
// f < n_fields (a multiple of 4, at most the records' fields).
template <int kGroups>
inline void PackRecords(const double* const* fields, const double* shifts, std::size_t n,
                        int n_fields, PackedRecords<kGroups, float>* records) {
  std::size_t k = 0;
#if defined(__AVX__)
  for (; k + 8 <= n; k += 8) {
    for (int offset = 0; offset < n_fields; offset += 4) {
      __m256 v[4];
      for (int field = 0; field < 4; ++field) {
        const double* source = fields[offset + field] + k;
        const __m256d shift = _mm256_set1_pd(shifts[offset + field]);
        const __m128 low = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_loadu_pd(source), shift));
        const __m128 high = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_loadu_pd(source + 4), shift));
        v[field] = _mm256_insertf128_ps(_mm256_castps128_ps256(low), high, 1);
      }
      Transpose4x4InHalves(v);  // v[m]: particle k + m (low half) and k + m + 4 (high)
      for (int m = 0; m < 4; ++m) {
        _mm_store_ps(records->record(k + m) + offset, _mm256_castps256_ps128(v[m]));
        _mm_store_ps(records->record(k + m + 4) + offset, _mm256_extractf128_ps(v[m], 1));
      }
    }
  }
#endif
  for (; k < n; ++k) {
    for (int field = 0; field < n_fields; ++field) {
      records->record(k)[field] = static_cast<float>(fields[field][k] - shifts[field]);
    }
  }
}

// Copies field f of the records 0..n-1, widened to double, to fields[f][0, n) for f < n_fields
// (at most 8).
inline void UnpackRecords(const PackedRecords<1, float>& records, std::size_t n, int n_fields,
                          double* const* fields) {
  std::size_t k = 0;
#if defined(__AVX__)
  for (; k + 8 <= n; k += 8) {
    for (int offset = 0; offset < n_fields; offset += 4) {
      __m256 v[4];
      for (int m = 0; m < 4; ++m) {
        v[m] = _mm256_insertf128_ps(
            _mm256_castps128_ps256(_mm_load_ps(records.record(k + m) + offset)),
            _mm_load_ps(records.record(k + m + 4) + offset), 1);
      }
      Transpose4x4InHalves(v);  // v[f]: field offset + f of particles k..k+8
      for (int field = 0; field < 4 && offset + field < n_fields; ++field) {
        double* target = fields[offset + field] + k;
        _mm256_storeu_pd(target, _mm256_cvtps_pd(_mm256_castps256_ps128(v[field])));
        _mm256_storeu_pd(target + 4, _mm256_cvtps_pd(_mm256_extractf128_ps(v[field], 1)));
      }
    }
  }
#endif
  for (; k < n; ++k) {
    for (int field = 0; field < n_fields; ++field) fields[field][k] = records.record(k)[field];
  }
}

// Copies field f of the records of indices[0, n) to rows[f][0, n) for f < n_fields (rounded up
// to a multiple of four).
template <int kGroups>
inline void StageRow(const PackedRecords<kGroups, float>& records, const std::int32_t* indices,
                     std::int64_t n, int n_fields, float* const* rows) {
  std::int64_t k = 0;
#if defined(__AVX__)
  for (; k + 8 <= n; k += 8) {
    const float* r[8];
    for (int lane = 0; lane < 8; ++lane) {
      r[lane] = records.record(static_cast<std::size_t>(indices[k + lane]));
    }
    for (int offset = 0; offset < n_fields; offset += 4) StageFourFieldsOfEight(r, offset, rows, k);
  }
#endif
  const int n_copied = (n_fields + 3) / 4 * 4;
  for (; k < n; ++k) {
    const float* record = records.record(static_cast<std::size_t>(indices[k]));
    for (int field = 0; field < n_copied; ++field) rows[field][k] = record[field];
  }
}

// Adds rows[f][0, n) to field f of the one-group float records of indices[0, n) for f <
// n_fields (at most 8), except that field max_field takes the larger of the two.
inline void AddRowToRecords(const std::int32_t* indices, std::int64_t n, const float* const* rows,
                            int n_fields, int max_field, PackedRecords<1, float>* records) {
  std::int64_t k = 0;
#if defined(__AVX__)
  // Per field of a record's two 128-bit halves: whether it takes the maximum, and whether it
  // keeps its old value (past n_fields).
  auto mask = [](bool lane0, bool lane1, bool lane2, bool lane3) {
    return _mm_castsi128_ps(
        _mm_set_epi32(lane3 ? -1 : 0, lane2 ? -1 : 0, lane1 ? -1 : 0, lane0 ? -1 : 0));
  };
  const __m128 max_low = mask(max_field == 0, max_field == 1, max_field == 2, max_field == 3);
  const __m128 max_high = mask(max_field == 4, max_field == 5, max_field == 6, max_field == 7);
  const __m128 keep_low = mask(n_fields <= 0, n_fields <= 1, n_fields <= 2, n_fields <= 3);
  const __m128 keep_high = mask(n_fields <= 4, n_fields <= 5, n_fields <= 6, n_fields <= 7);
  for (; k + 8 <= n; k += 8) {
    // Fields of eight neighbours to one 128-bit half per neighbour and group of four fields:
    // halves[g][m] holds fields [4g, 4g + 4) of neighbours m (low) and m + 4 (high).
    __m256 halves[2][4];
    for (int group = 0; group < 2; ++group) {
      for (int field = 0; field < 4; ++field) {
        const int f = 4 * group + field;
        halves[group][field] = f < n_fields ? _mm256_loadu_ps(rows[f] + k) : _mm256_setzero_ps();
      }
      Transpose4x4InHalves(halves[group]);
    }
    for (int lane = 0; lane < 8; ++lane) {
      float* target = records->record(static_cast<std::size_t>(indices[k + lane]));
      const int m = lane % 4;
      const __m128 low =
          lane < 4 ? _mm256_castps256_ps128(halves[0][m]) : _mm256_extractf128_ps(halves[0][m], 1);
      const __m128 high =
          lane < 4 ? _mm256_castps256_ps128(halves[1][m]) : _mm256_extractf128_ps(halves[1][m], 1);
      // max(new, old) is the scalar `new > old ? new : old`
      const __m128 old_low = _mm_load_ps(target);
      const __m128 new_low =
          _mm_blendv_ps(_mm_add_ps(old_low, low), _mm_max_ps(low, old_low), max_low);
      _mm_store_ps(target, _mm_blendv_ps(new_low, old_low, keep_low));
      const __m128 old_high = _mm_load_ps(target + 4);
      const __m128 new_high =
          _mm_blendv_ps(_mm_add_ps(old_high, high), _mm_max_ps(high, old_high), max_high);
      _mm_store_ps(target + 4, _mm_blendv_ps(new_high, old_high, keep_high));
    }
  }
#endif
  for (; k < n; ++k) {
    float* record = records->record(static_cast<std::size_t>(indices[k]));
    for (int field = 0; field < n_fields && field < 8; ++field) {
      const float value = rows[field][k];
      record[field] = field == max_field ? (value > record[field] ? value : record[field])
                                         : record[field] + value;
    }
  }
}

}  // namespace undex::sph
