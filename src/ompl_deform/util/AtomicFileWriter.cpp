#include "ompl_deform/util/AtomicFileWriter.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <locale>

#include "ompl_deform/util/IoError.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::util {

AtomicFileWriter::AtomicFileWriter(const std::string& path)
    : path_(path), tmp_(path + ".tmp." + std::to_string(::getpid())) {
  OutputFile::checkTarget(path_);
  OutputFile::checkTarget(tmp_);
  out_.imbue(std::locale::classic());
  out_.open(tmp_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out_)
    throw IoError(path_ + ": cannot open '" + tmp_ + "' for writing: " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  if (out_.is_open()) out_.close();
  std::remove(tmp_.c_str());
}

void AtomicFileWriter::write(const std::string& path,
                             const std::function<void(std::ostream&)>& fill) {
  AtomicFileWriter file(path);
  fill(file.stream());
  file.commit();
}

void AtomicFileWriter::close() {
  if (closed_) return;
  out_.flush();
  bool ok = static_cast<bool>(out_);
  out_.close();
  ok = ok && !out_.fail();
  if (!ok) {
    const int err = errno;
    std::remove(tmp_.c_str());
    throw IoError(path_ + ": writing '" + tmp_ + "' failed: " + std::strerror(err));
  }
  closed_ = true;
}

void AtomicFileWriter::commit() {
  close();
  try {
    OutputFile::checkTarget(path_);  // replaced while we wrote?
  } catch (...) {
    std::remove(tmp_.c_str());
    throw;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp_.c_str());
    throw IoError(path_ + ": cannot rename '" + tmp_ + "' to the target: " + std::strerror(err));
  }
  committed_ = true;
}

}  // namespace ompl_deform::util
