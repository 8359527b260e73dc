#include "ompl_deform/fem/LineReader.h"

#include <cerrno>
#include <cstring>
#include <sstream>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/NumberParser.h"

namespace ompl_deform::fem {

LineReader::LineReader(const std::string& path, char comment) : path_(path), comment_(comment) {
  asFemError(
      [&] { return util::InputFile::checkedSize(path, util::InputFile::kMaxMeshBytes, "file"); });
  in_.open(path, std::ios::in | std::ios::binary);
  if (!in_) throw FemError(path + ": cannot open file: " + std::strerror(errno));
}

bool LineReader::next() {
  tokens_.clear();
  while (tokens_.empty()) {
    const util::InputFile::Line got = util::InputFile::getLine(in_, text_);
    if (got == util::InputFile::Line::End) {
      if (in_.bad()) fail(std::string("read error: ") + std::strerror(errno));
      return false;
    }
    ++line_;
    if (got == util::InputFile::Line::TooLong)
      fail("line longer than " + std::to_string(util::InputFile::kMaxLineBytes) + " bytes");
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

double LineReader::toDouble(std::size_t i, const std::string& what) const {
  const std::string& t = token(i);
  double v = 0.0;
  switch (util::NumberParser::parseDouble(t, v)) {
    case util::NumberParser::Status::Ok:
      return v;
    case util::NumberParser::Status::OutOfRange:
      fail(what + " '" + t + "' is out of range");
    case util::NumberParser::Status::NotFinite:
      fail(what + " '" + t + "' is not finite");
    case util::NumberParser::Status::NotANumber:
      break;
  }
  fail(what + " '" + t + "' is not a number");
}

long long LineReader::toInt(std::size_t i, const std::string& what) const {
  const std::string& t = token(i);
  long long v = 0;
  const auto status = util::NumberParser::parseInteger(t, v);
  if (status == util::NumberParser::Status::OutOfRange) fail(what + " '" + t + "' is out of range");
  if (status != util::NumberParser::Status::Ok) fail(what + " '" + t + "' is not an integer");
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
