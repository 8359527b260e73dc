#pragma once
#include <string_view>

namespace ompl_deform::util {

/** \brief Strict, locale-independent number parsing on std::from_chars, shared by every reader
    of our text formats (meshes, data sets, checkpoints, roadmaps, configs, options).

    The whole text must be the number: no leading or trailing space, no trailing characters, no
    hexadecimal unless asked for. A single leading '+' is accepted (printf-style writers emit it).
   Decimal text gives the correctly rounded double. Callers turn the status into their own error
   naming the file, line or field. */
class NumberParser {
 public:
  /** \brief What a parse found. */
  enum class Status {
    Ok,          ///< the whole text is a number
    NotANumber,  ///< empty, malformed or followed by other characters
    OutOfRange,  ///< the value does not fit the type (e.g. "1e400" as a double)
    NotFinite    ///< "nan" or "inf" where finite values are required
  };

  /** \brief Parse all of \p text as a double into \p value; NaN and infinities are refused
      (NotFinite) unless \p allowNonFinite; C99 hexadecimal floats ("-0x1.8p+1", as printf's
      %a writes them) are read only if \p allowHex. \p value is untouched unless the result is
      Ok. */
  static Status parseDouble(std::string_view text, double& value, bool allowNonFinite = false,
                            bool allowHex = false);
  /** \brief Parse all of \p text as a decimal integer into \p value. */
  static Status parseInteger(std::string_view text, long long& value);
  /** \brief Parse all of \p text as a decimal unsigned integer into \p value ('-' refused). */
  static Status parseUnsigned(std::string_view text, unsigned long long& value);

  /** \brief Skip spaces, tabs and carriage returns at the front of \p rest, then remove and
      return the token up to the next one (empty at the end of \p rest). */
  static std::string_view nextToken(std::string_view& rest);
};

}  // namespace ompl_deform::util
