#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace ompl_deform::cost {

/** \brief Write \p path atomically: \p write fills "<path>.tmp.<pid>", which is renamed onto
    \p path only if every write succeeded; on failure the temporary file is removed and
    std::runtime_error names the file ("cannot open for writing", "write failed (disk full?)",
    "cannot rename ... into place"). An existing \p path that is not a regular file (device,
    FIFO, directory, also through a symlink) is refused with fem::FemError (a std::runtime_error)
    before writing and again before the rename. Used by data-set and GP model files (fem has its own
    fem::AtomicFileWriter because fem depends on nothing of ours). */
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace ompl_deform::cost
