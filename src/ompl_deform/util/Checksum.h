#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace ompl_deform::util {

/** \brief Offset basis of the standard 64-bit FNV-1a hash. */
constexpr std::uint64_t kFnv1a64Basis = 14695981039346656037ull;
/** \brief Start value the data-set (version 1), model (versions 1-3) and roadmap (version 2)
    files were written with (the standard basis with its last digit lost); read for them only. */
constexpr std::uint64_t kLegacyFnvBasis = 1469598103934665603ull;

/** \brief The 64-bit FNV prime. */
constexpr std::uint64_t kFnv1a64Prime = 1099511628211ull;

/** \brief One FNV-1a step: xor \p value into \p h, then multiply by the FNV prime. */
constexpr std::uint64_t fnv1a64Step(std::uint64_t h, std::uint64_t value) {
  return (h ^ value) * kFnv1a64Prime;
}

/** \brief 64-bit FNV-1a hash of \p n bytes at \p data, continuing from \p h (the standard
    offset basis by default, so fnv1a64("a", 1) = af63dc4c8601ec8c): the checksum of data-set,
    model and roadmap files (a corruption check, not a cryptographic hash). */
inline std::uint64_t fnv1a64(const char* data, std::size_t n, std::uint64_t h = kFnv1a64Basis) {
  for (std::size_t i = 0; i < n; ++i) h = fnv1a64Step(h, static_cast<unsigned char>(data[i]));
  return h;
}

/** \brief \p h as 16 lower-case hex digits. */
inline std::string toHex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace ompl_deform::util
