#pragma once
#include <cstddef>
#include <cstdint>

namespace ompl_deform::cost {

/** \brief 64-bit FNV-1a hash of \p n bytes at \p data: the checksum of data-set rows and
    roadmap files (a corruption check, not a cryptographic hash). */
inline std::uint64_t fnv1a64(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace ompl_deform::cost
