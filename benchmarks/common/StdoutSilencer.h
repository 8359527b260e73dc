#pragma once
// Silences the process's stdout (file descriptor 1) for its lifetime: Bullet's
// btSoftBodyHelpers::CreateFromTetGenData prints node and tet counts there, which would mix
// into the benchmark tables.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace ompl_deform::bench {

/** \brief RAII redirect of stdout to /dev/null; restores it on destruction. */
class StdoutSilencer {
 public:
  StdoutSilencer() {
    std::fflush(stdout);
    saved_ = dup(STDOUT_FILENO);
    null_ = open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null_ >= 0) dup2(null_, STDOUT_FILENO);
  }
  ~StdoutSilencer() {
    std::fflush(stdout);
    if (saved_ >= 0 && null_ >= 0) dup2(saved_, STDOUT_FILENO);
    if (null_ >= 0) close(null_);
    if (saved_ >= 0) close(saved_);
  }
  StdoutSilencer(const StdoutSilencer&) = delete;
  StdoutSilencer& operator=(const StdoutSilencer&) = delete;

 private:
  int saved_ = -1, null_ = -1;
};

}  // namespace ompl_deform::bench
