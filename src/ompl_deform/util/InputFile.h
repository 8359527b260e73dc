#pragma once
#include <cstdint>
#include <istream>
#include <string>

namespace ompl_deform::util {

/** \brief Size limits of the readers: every reader checks its file's size against a cap of
    its kind before reading, reads lines of bounded length and checks the counts a header
    declares against the bytes that remain, so that a huge or lying file fails at once instead
    of being loaded whole. Errors are IoError naming the path. */
class InputFile {
 public:
  /** \brief Caps in bytes by file kind (documented in README "Limits"). */
  static constexpr std::uint64_t kMiB = 1ull << 20;
  /** \brief Scene, FEM scene and benchmark config YAML/INI files. */
  static constexpr std::uint64_t kMaxConfigBytes = 16 * kMiB;
  /** \brief Surface (OBJ, STL) and volume (TetGen, Gmsh) meshes. */
  static constexpr std::uint64_t kMaxMeshBytes = 1024 * kMiB;
  /** \brief Data sets, GP model files and roadmap files. */
  static constexpr std::uint64_t kMaxDataBytes = 4096 * kMiB;
  /** \brief Longest line of a text format (a data-set or model JSON header included). */
  static constexpr std::size_t kMaxLineBytes = 16 * kMiB;

  /** \brief Size of \p path in bytes; throws if it is missing, not a regular file (a FIFO or
      device could block or never end) or larger than \p maxBytes; \p what names the kind of
      file ("scene file"). */
  static std::uint64_t checkedSize(const std::string& path, std::uint64_t maxBytes,
                                   const std::string& what);
  /** \brief checkedSize(), then the whole file as a string. */
  static std::string readAll(const std::string& path, std::uint64_t maxBytes,
                             const std::string& what);
  /** \brief What getLine() found. */
  enum class Line { Ok, End, TooLong };
  /** \brief std::getline that stops after \p maxBytes bytes (TooLong; the rest of the line is
      not read) instead of growing the string to the size of the file. */
  static Line getLine(std::istream& in, std::string& line, std::size_t maxBytes = kMaxLineBytes);
  /** \brief True if \p count records of at least \p minBytes bytes each fit in \p available
      bytes (no overflow). */
  static bool fits(std::uint64_t count, std::uint64_t minBytes, std::uint64_t available) {
    return minBytes == 0 || count <= available / minBytes;
  }
};

}  // namespace ompl_deform::util
