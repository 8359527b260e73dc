#include "ompl_deform/cost/AtomicFile.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "ompl_deform/io/OutputFile.h"

namespace ompl_deform::cost {

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  io::OutputFile::checkTarget(path);
  io::OutputFile::checkTarget(tmp);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot open for writing");
    try {
      write(out);
    } catch (...) {
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(tmp + ": write failed (disk full?)");
    }
  }
  try {
    io::OutputFile::checkTarget(path);  // it may have been replaced while we wrote
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp + " into place");
  }
}

}  // namespace ompl_deform::cost
