#include "ompl_deform/fem/LineReader.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/io/InputFile.h"

namespace ompl_deform::fem {

LineReader::LineReader(const std::string& path, char comment) : path_(path), comment_(comment) {
  asFemError(
      [&] { return io::InputFile::checkedSize(path, io::InputFile::kMaxMeshBytes, "file"); });
  in_.open(path, std::ios::in | std::ios::binary);
  if (!in_) throw FemError(path + ": cannot open file: " + std::strerror(errno));
}

bool LineReader::next() {
  tokens_.clear();
  while (tokens_.empty()) {
    const io::InputFile::Line got = io::InputFile::getLine(in_, text_);
    if (got == io::InputFile::Line::End) {
      if (in_.bad()) fail(std::string("read error: ") + std::strerror(errno));
      return false;
    }
    ++line_;
    if (got == io::InputFile::Line::TooLong)
      fail("line longer than " + std::to_string(io::InputFile::kMaxLineBytes) + " bytes");
    std::size_t end = text_.size();
    if (comment_ != '\0') {
      std::size_t c = text_.find(comment_);
      if (c != std::string::npos) end = c;
    }
    std::size_t i = 0;
    auto isSpace = [](char ch) {
      return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n' || ch == '\v' || ch == '\f';
    };
    while (i < end) {
      while (i < end && isSpace(text_[i])) ++i;
      std::size_t start = i;
      while (i < end && !isSpace(text_[i])) ++i;
      if (i > start) tokens_.emplace_back(text_, start, i - start);
    }
  }
  return true;
}

void LineReader::require(const std::string& expected) {
  if (!next()) fail("unexpected end of file, expected " + expected);
}

std::string LineReader::where() const { return where(line_); }

std::string LineReader::where(int line) const { return path_ + ":" + std::to_string(line); }

void LineReader::fail(const std::string& message) const {
  throw FemError(where() + ": " + message);
}

void LineReader::expectTokens(std::size_t min, std::size_t max, const std::string& what) const {
  if (tokens_.size() >= min && tokens_.size() <= max) return;
  std::ostringstream s;
  s << what << ": expected ";
  if (min == max)
    s << min;
  else
    s << min << " to " << max;
  s << " values, found " << tokens_.size();
  fail(s.str());
}

namespace {
// std::from_chars rejects a leading '+', which printf-style writers may emit.
const char* skipPlus(const std::string& t) {
  return (t.size() > 1 && t[0] == '+') ? t.data() + 1 : t.data();
}
}  // namespace

double LineReader::toDouble(std::size_t i, const std::string& what) const {
  const std::string& t = token(i);
  double v = 0.0;
  const char* first = skipPlus(t);
  const char* last = t.data() + t.size();
  auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) fail(what + " '" + t + "' is out of range");
  if (ec != std::errc() || ptr != last) fail(what + " '" + t + "' is not a number");
  if (!std::isfinite(v)) fail(what + " '" + t + "' is not finite");
  return v;
}

long long LineReader::toInt(std::size_t i, const std::string& what) const {
  const std::string& t = token(i);
  long long v = 0;
  const char* first = skipPlus(t);
  const char* last = t.data() + t.size();
  auto [ptr, ec] = std::from_chars(first, last, v, 10);
  if (ec == std::errc::result_out_of_range) fail(what + " '" + t + "' is out of range");
  if (ec != std::errc() || ptr != last) fail(what + " '" + t + "' is not an integer");
  return v;
}

long long LineReader::toInt(std::size_t i, const std::string& what, long long lo,
                            long long hi) const {
  long long v = toInt(i, what);
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << what << " " << v << " is outside [" << lo << ", " << hi << "]";
    fail(s.str());
  }
  return v;
}

}  // namespace ompl_deform::fem
