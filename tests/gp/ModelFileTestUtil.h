#pragma once
// Helpers of the model-file load tests: corrupt a file's text, expect a load error.
#include <gtest/gtest.h>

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
    CostModel::load(path, object);
    FAIL() << "expected an error containing '" << fragment << "'";
  } catch (const std::exception& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(fragment), std::string::npos) << w;
    EXPECT_NE(w.find(path), std::string::npos) << w;
  }
}

}  // namespace ompl_deform::gp::test
