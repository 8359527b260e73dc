#include "ompl_deform/util/OutputFile.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "ompl_deform/util/IoError.h"

namespace ompl_deform::util {
namespace {

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string folderOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

/* The same output twice (e.g. --svg x --csv ./x) although neither exists yet. */
std::string normalised(const std::string& path) {
  std::error_code ec;
  const auto p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  return ec ? path : p.string();
}

}  // namespace

void OutputFile::checkTarget(const std::string& path) {
  if (path.empty()) throw IoError("output path is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOTDIR) return;  // a parent is not a folder: checkFolder() says so
    if (errno == ENOENT) {
      struct stat link {};
      if (::lstat(path.c_str(), &link) == 0)  // a dangling symlink would be replaced
        throw IoError(path +
                      ": output is a dangling symbolic link; remove it or choose "
                      "another output path");
      return;
    }
    throw IoError(path + ": cannot inspect the output path: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode))
    throw IoError(path + ": output exists and is " + kindOf(st.st_mode) +
                  ", not a regular file; refusing to replace it");
}

void OutputFile::checkFolder(const std::string& path) {
  const std::string dir = folderOf(path);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    throw IoError(path + ": output folder '" + dir + "' does not exist");
  if (!S_ISDIR(st.st_mode)) throw IoError(path + ": '" + dir + "' is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw IoError(path + ": output folder '" + dir + "' is not writable");
}

void OutputFile::check(const std::string& path) {
  checkTarget(path);
  checkFolder(path);
}

bool OutputFile::sameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void OutputFile::checkAll(const std::vector<Named>& outputs, const std::vector<Named>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [option, path] = outputs[i];
    if (path.empty()) continue;
    try {
      check(path);
    } catch (const IoError& e) {
      throw IoError(option + ": " + e.what());
    }
    for (const auto& [inOption, inPath] : inputs)
      if (!inPath.empty() && sameFile(path, inPath))
        throw IoError(option + ": " + path + " is the input " + inOption + " (" + inPath +
                      "); refusing to overwrite an input");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].second.empty() && normalised(outputs[j].second) == normalised(path))
        throw IoError(option + ": " + path + " is also the output " + outputs[j].first);
  }
}

}  // namespace ompl_deform::util
