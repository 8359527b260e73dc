#pragma once
#include <string>
#include <utility>
#include <vector>

namespace ompl_deform::util {

/** \brief Checks of the paths a command writes, made before any work starts and again by the
    atomic writers just before they rename into place.

    Writers replace their target by rename, which would replace a device, a FIFO or a
    directory entry with a regular file: existing non-regular targets (also through a symlink)
    are refused. An output that is the same file as one of the command's inputs (compared by
    device and inode, not by name) is refused too. All errors are IoError naming the path. */
class OutputFile {
 public:
  /** \brief A named path: the option it came from (for messages) and the path. */
  using Named = std::pair<std::string, std::string>;

  /** \brief Throw unless \p path is absent or a regular file (symlinks followed), and its
      folder exists, is a folder and is writable. */
  static void check(const std::string& path);
  /** \brief Throw if \p path exists and is not a regular file (symlinks followed). */
  static void checkTarget(const std::string& path);
  /** \brief Throw unless the folder \p path would be created in exists and is writable. */
  static void checkFolder(const std::string& path);
  /** \brief True if \p a and \p b both exist and are the same file (st_dev and st_ino). */
  static bool sameFile(const std::string& a, const std::string& b);
  /** \brief check() every output (empty paths are skipped), then throw if an output is the
      same file as an input or two outputs name the same file. */
  static void checkAll(const std::vector<Named>& outputs, const std::vector<Named>& inputs);
};

}  // namespace ompl_deform::util
