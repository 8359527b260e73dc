#pragma once
// Helpers of the model-file load tests: corrupt a file's text, expect a load error.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "ompl_deform/gp/CostModel.h"

namespace ompl_deform::gp::test {

/** \brief \p s with the first occurrence of \p from (which must exist) replaced by \p to. */
inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/** \brief Loading \p path (for \p object if given) fails with an error naming the file and
    containing \p fragment. */
inline void expectLoadError(const std::string& path, const std::string& fragment,
                            const std::string& object = "") {
  try {
    CostModel::read(path, object);
    FAIL() << "expected an error containing '" << fragment << "'";
  } catch (const std::exception& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(fragment), std::string::npos) << w;
    EXPECT_NE(w.find(path), std::string::npos) << w;
  }
}

/** \brief Standard FNV-1a 64 of \p s (offset basis 14695981039346656037), written out here
    independently of the library, as 16 hex digits. */
inline std::string fnv1aHex(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/** \brief A version 4 model file \p v4 whose lines 1-2 were edited, with line 3
    (header_checksum) recomputed so that the edit reaches the field checks. */
inline std::string withHeaderChecksum(const std::string& v4) {
  const std::size_t e1 = v4.find('\n'), e2 = v4.find('\n', e1 + 1), e3 = v4.find('\n', e2 + 1);
  return v4.substr(0, e2 + 1) + "header_checksum " + fnv1aHex(v4.substr(0, e2 + 1)) + v4.substr(e3);
}

/** \brief The version 3 file of the version 4 file \p v4, as the previous release wrote it:
    no line 3, payload checksum FNV-1a over 64-bit words from 1469598103934665603. */
inline std::string asVersion3(const std::string& v4) {
  EXPECT_EQ(v4.rfind("ompl_deform_gp_model 4\n", 0), 0u);
  const std::size_t e1 = v4.find('\n'), e2 = v4.find('\n', e1 + 1), e3 = v4.find('\n', e2 + 1);
  const std::string payload = v4.substr(e3 + 1, v4.size() - 5 - (e3 + 1));  // before "\nend\n"
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i + 8 <= payload.size(); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, payload.data() + i, 8);
    h ^= w;
    h *= 1099511628211ull;
  }
  char sum[17];
  std::snprintf(sum, sizeof sum, "%016llx", static_cast<unsigned long long>(h));
  std::string header = v4.substr(e1 + 1, e2 - e1);
  const std::size_t at = header.find("\"payload_checksum\":\"") + 20;
  header.replace(at, 16, sum);
  return "ompl_deform_gp_model 3\n" + header + payload + "\nend\n";
}

}  // namespace ompl_deform::gp::test
