#include "ompl_deform/util/NumberParser.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace ompl_deform::util {
namespace {

/* The text from_chars should see: without one leading '+' (which from_chars refuses), and
   empty if another sign follows it ("+-1" is not a number). */
std::string_view withoutPlus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+') {
    if (text[1] == '+' || text[1] == '-') return {};
    text.remove_prefix(1);
  }
  return text;
}

template <class T, class... Args>
NumberParser::Status parse(std::string_view text, T& value, Args... args) {
  text = withoutPlus(text);
  if (text.empty()) return NumberParser::Status::NotANumber;
  const char* last = text.data() + text.size();
  T v{};
  const auto [ptr, ec] = std::from_chars(text.data(), last, v, args...);
  if (ec == std::errc::result_out_of_range) return NumberParser::Status::OutOfRange;
  if (ec != std::errc() || ptr != last) return NumberParser::Status::NotANumber;
  value = v;
  return NumberParser::Status::Ok;
}

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* "0x" after an optional sign: the rest is read as hexadecimal and the sign applied. */
bool isHex(std::string_view text, bool& negative) {
  negative = !text.empty() && text[0] == '-';
  const std::size_t at = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  return text.size() > at + 2 && text[at] == '0' && (text[at + 1] == 'x' || text[at + 1] == 'X') &&
         text[at + 2] != '-' && text[at + 2] != '+';
}

}  // namespace

NumberParser::Status NumberParser::parseDouble(std::string_view text, double& value,
                                               bool allowNonFinite, bool allowHex) {
  double v = 0;
  bool negative = false;
  Status s = Status::NotANumber;
  if (allowHex && isHex(text, negative)) {
    s = parse(text.substr(text.find_first_of("xX") + 1), v, std::chars_format::hex);
    if (negative) v = -v;
  } else {
    s = parse(text, v, std::chars_format::general);
  }
  if (s != Status::Ok) return s;
  if (!allowNonFinite && !std::isfinite(v)) return Status::NotFinite;
  value = v;
  return Status::Ok;
}

NumberParser::Status NumberParser::parseInteger(std::string_view text, long long& value) {
  return parse(text, value, 10);
}

NumberParser::Status NumberParser::parseUnsigned(std::string_view text, unsigned long long& value) {
  if (!text.empty() && text[0] == '-') return Status::NotANumber;
  return parse(text, value, 10);
}

std::string_view NumberParser::nextToken(std::string_view& rest) {
  std::size_t b = 0;
  while (b < rest.size() && isSeparator(rest[b])) ++b;
  std::size_t e = b;
  while (e < rest.size() && !isSeparator(rest[e])) ++e;
  const std::string_view token = rest.substr(b, e - b);
  rest.remove_prefix(e);
  return token;
}

}  // namespace ompl_deform::util
