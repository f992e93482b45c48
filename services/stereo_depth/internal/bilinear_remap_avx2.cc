// BilinearRemap's loop with AVX2 (see bilinear_remap.h): per eight pixels, two gathers of four
// bytes (the top and bottom sample pairs), a byte multiply-add by the x weights, one 16-bit
// multiply-add by the y weights. Compiled with -mavx2, called only when the CPU has it, and
// defining nothing that code for older CPUs could share.
#include <immintrin.h>

#include "services/stereo_depth/internal/bilinear_remap.h"

namespace pmesh::stereo::internal {
namespace {

// Eight output values (0..255) in 32-bit lanes.
inline __m256i remap8(const int* top_base, const int* bottom_base, const int32_t* offsets,
                      const uint16_t* weights) {
  const __m256i offset = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(offsets));
  const __m256i frac =
      _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(weights)));
  const __m256i c32 = _mm256_set1_epi32(32);
  const __m256i ax = _mm256_and_si256(frac, _mm256_set1_epi32(31));
  const __m256i ay = _mm256_srli_epi32(frac, 5);
  // Bytes (32 - ax, ax, 0, 0) against the samples (p00, p01, p02, p03): p00 (32 - ax) + p01 ax
  // in the low 16 bits, 0 in the high ones.
  const __m256i wx = _mm256_or_si256(_mm256_sub_epi32(c32, ax), _mm256_slli_epi32(ax, 8));
  const __m256i wy = _mm256_or_si256(_mm256_sub_epi32(c32, ay), _mm256_slli_epi32(ay, 16));
  const __m256i top = _mm256_maddubs_epi16(_mm256_i32gather_epi32(top_base, offset, 1), wx);
  const __m256i bottom = _mm256_maddubs_epi16(_mm256_i32gather_epi32(bottom_base, offset, 1), wx);
  const __m256i both = _mm256_or_si256(top, _mm256_slli_epi32(bottom, 16));
  const __m256i sum = _mm256_madd_epi16(both, wy);  // top (32 - ay) + bottom ay
  return _mm256_srli_epi32(_mm256_add_epi32(sum, _mm256_set1_epi32(512)), 10);
}

}  // namespace

void bilinear_remap_avx2(const uint8_t* padded, std::size_t step, const int32_t* offsets,
                         const uint16_t* weights, std::size_t count, uint8_t* out) {
  const int* top_base = reinterpret_cast<const int*>(padded);
  const int* bottom_base = reinterpret_cast<const int*>(padded + step);
  std::size_t i = 0;
  for (; i + 16 <= count; i += 16) {
    const __m256i lo = remap8(top_base, bottom_base, offsets + i, weights + i);
    const __m256i hi = remap8(top_base, bottom_base, offsets + i + 8, weights + i + 8);
    // 32-bit lanes -> 16 bits (in order after the 64-bit permute) -> 16 bytes.
    const __m256i words = _mm256_permute4x64_epi64(_mm256_packus_epi32(lo, hi), 0xD8);
    const __m128i bytes =
        _mm_packus_epi16(_mm256_castsi256_si128(words), _mm256_extracti128_si256(words, 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), bytes);
  }
  // The last few pixels with the plain loop (the same arithmetic).
  bilinear_remap_scalar(padded, step, offsets + i, weights + i, count - i, out + i);
}

}  // namespace pmesh::stereo::internal
