#pragma once
// Temporary folders of the tests: unique, and removed with their files when done, so that test
// runs leave nothing behind in the temporary directory.
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace ompl_deform::test {

/** \brief A new empty folder under the temporary directory (a unique name, from mkdtemp),
    removed with its contents when the object is destroyed. */
class ScratchFolder {
 public:
  /** \brief Create "<temp>/<prefix>_XXXXXX"; throws std::runtime_error if that fails. */
  explicit ScratchFolder(const std::string& prefix = "ompl_deform_test") {
    std::string templ = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (!::mkdtemp(templ.data())) throw std::runtime_error("cannot create " + templ);
    path_ = templ;
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  /** \brief The folder. */
  const std::filesystem::path& path() const { return path_; }
  /** \brief The path of \p name in the folder. */
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /** \brief Write \p text to file(\p name) and return its path. */
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = file(name);
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

/** \brief This test process's scratch folder, removed at exit. */
inline const ScratchFolder& processScratch() {
  static const ScratchFolder folder;
  return folder;
}

}  // namespace ompl_deform::test
