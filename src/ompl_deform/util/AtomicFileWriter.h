#pragma once
#include <fstream>
#include <functional>
#include <ostream>
#include <string>

namespace ompl_deform::util {

/** \brief Writes a file atomically: output goes to "<path>.tmp.<pid>" (unique per process),
    which commit() renames to \p path. If commit() is never reached (an exception, a failed
    stream) the temporary file is removed, so no half-written file is left and an existing file
    at \p path is untouched. The stream uses the classic locale. An existing target that is not
    a regular file (device, FIFO, directory, also through a symlink) is refused
    (OutputFile::checkTarget) before opening and again before the rename. Every error is an
    IoError naming \p path. */
class AtomicFileWriter {
 public:
  /** \brief Open "<path>.tmp.<pid>" for writing; throws IoError naming \p path, also if
      \p path exists and is not a regular file. */
  explicit AtomicFileWriter(const std::string& path);
  /** \brief Remove the temporary file unless commit() succeeded. */
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /** \brief Write \p path atomically with the contents \p fill puts into the stream. */
  static void write(const std::string& path, const std::function<void(std::ostream&)>& fill);

  /** \brief The stream to write the contents to. */
  std::ostream& stream() { return out_; }
  /** \brief Flush and close the temporary file, checking that every write succeeded; throws
      IoError naming the path (and removes the temporary file) on failure. Idempotent. */
  void close();
  /** \brief close(), then rename the temporary file to the target path; throws IoError
      naming the path (and removes the temporary file) on any failure. */
  void commit();
  /** \brief The target path. */
  const std::string& path() const { return path_; }
  /** \brief The temporary file's path. */
  const std::string& temporaryPath() const { return tmp_; }

 private:
  std::string path_;
  std::string tmp_;
  std::ofstream out_;
  bool closed_ = false;
  bool committed_ = false;
};

}  // namespace ompl_deform::util
