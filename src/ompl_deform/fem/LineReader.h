#pragma once
#include <fstream>
#include <string>
#include <vector>

namespace ompl_deform::fem {

/** \brief Line-oriented tokenizer used by the mesh file readers.

    Keeps the 1-based number of the current line so that every error it raises reads
    "<path>:<line>: <message>". Lines holding no token (blank or comment-only) are skipped.
    At end of file, errors name the last line of the file. Numbers are parsed
    locale-independently and must be finite. */
class LineReader {
 public:
  /** \brief Open \p path; \p comment starts a comment that runs to the end of the line ('\0'
      disables comments). Throws FemError if the file cannot be opened, is not a regular file
      or exceeds util::InputFile::kMaxMeshBytes; lines longer than util::InputFile::kMaxLineBytes
     fail.
   */
  LineReader(const std::string& path, char comment);

  /** \brief Advance to the next line holding at least one token; false at end of file. */
  bool next();
  /** \brief Advance like next(); at end of file throw "unexpected end of file, expected
      <expected>". */
  void require(const std::string& expected);

  /** \brief Tokens (whitespace separated) of the current line. */
  const std::vector<std::string>& tokens() const { return tokens_; }
  /** \brief Number of tokens on the current line. */
  std::size_t size() const { return tokens_.size(); }
  /** \brief Token \p i of the current line (must exist). */
  const std::string& token(std::size_t i) const { return tokens_.at(i); }
  /** \brief 1-based number of the current line. */
  int lineNumber() const { return line_; }
  /** \brief The path given to the constructor. */
  const std::string& path() const { return path_; }
  /** \brief "<path>:<line>" of the current line. */
  std::string where() const;
  /** \brief "<path>:<line>" of another line \p line of this file. */
  std::string where(int line) const;

  /** \brief Throw FemError "<path>:<line>: <message>" for the current line. */
  [[noreturn]] void fail(const std::string& message) const;
  /** \brief Throw unless the current line has between \p min and \p max tokens; \p what
      describes the record. */
  void expectTokens(std::size_t min, std::size_t max, const std::string& what) const;
  /** \brief Parse token \p i as a finite double; \p what names the value in errors. */
  double toDouble(std::size_t i, const std::string& what) const;
  /** \brief Parse token \p i as an integer; \p what names the value in errors. */
  long long toInt(std::size_t i, const std::string& what) const;
  /** \brief Parse token \p i as an integer in [lo, hi]; \p what names the value in errors. */
  long long toInt(std::size_t i, const std::string& what, long long lo, long long hi) const;

 private:
  std::string path_;
  char comment_;
  std::ifstream in_;
  std::string text_;
  std::vector<std::string> tokens_;
  int line_ = 0;
};

}  // namespace ompl_deform::fem
