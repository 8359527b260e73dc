#include "ompl_deform/util/InputFile.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "ompl_deform/util/IoError.h"

namespace ompl_deform::util {

std::uint64_t InputFile::checkedSize(const std::string& path, std::uint64_t maxBytes,
                                     const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw IoError(path + ": cannot open " + what + ": " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw IoError(path + ": " + what + " is a directory");
  if (!S_ISREG(st.st_mode)) throw IoError(path + ": " + what + " is not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > maxBytes)
    throw IoError(path + ": " + what + " is " + std::to_string(size) +
                  " bytes, larger than the limit of " + std::to_string(maxBytes) + " bytes");
  return size;
}

std::string InputFile::readAll(const std::string& path, std::uint64_t maxBytes,
                               const std::string& what) {
  const std::uint64_t size = checkedSize(path, maxBytes, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open " + what + ": " + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw IoError(path + ": read error: " + std::strerror(errno));
  return text;
}

InputFile::Line InputFile::getLine(std::istream& in, std::string& line, std::size_t maxBytes) {
  line.clear();
  char chunk[1 << 16];
  for (;;) {
    in.getline(chunk, sizeof chunk);
    const std::streamsize got = in.gcount();
    if (in.eof()) {  // the last line has no '\n' (or there is no line left)
      line.append(chunk, static_cast<std::size_t>(got));
      if (line.size() > maxBytes) return Line::TooLong;
      return line.empty() ? Line::End : Line::Ok;
    }
    if (in.bad()) return Line::End;
    if (in.fail()) {  // the chunk filled up before the '\n'
      in.clear();
      line.append(chunk, static_cast<std::size_t>(got));
      if (line.size() > maxBytes) return Line::TooLong;
      continue;
    }
    line.append(chunk, static_cast<std::size_t>(got - 1));  // without the '\n'
    return line.size() > maxBytes ? Line::TooLong : Line::Ok;
  }
}

}  // namespace ompl_deform::util
