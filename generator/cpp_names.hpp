// cpp_names.hpp — the names a description may give: those the emitted C++ compiles with.
//
// A parameter becomes a field of the kernels' Params, and the mechanism their namespace and file
// names. A macro of a header the kernels or their users include (NAN and M_PI of <cmath>; linux
// in GNU mode), a name C++ reserves (__x, _X, a__b) or one the emitted code declares next to
// the mechanism's (a mechanism named std, Kernels or Params) broke the build of the emitted
// files. One set of rules holds for every kind of name, so that one list says what is refused.
// Header-only: the fuzz build links only the loader and the parser.
#pragma once

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "message_text.hpp"

namespace mechgen {

namespace cpp_names_detail {

// Object-like macros (a function-like one is only expanded before '('), by the header that
// defines them: those of GCC 12's and Clang 14's <cmath>, <array> and <string_view> (what the
// kernels include), and the standard ones of a few headers their users include with them.
inline const std::map<std::string, std::string>& macros() {
  struct Group {
    const char* header;
    const char* names;  // separated by spaces
  };
  static const Group groups[] = {
      {"<cmath>",
       "FP_ILOGB0 FP_ILOGBNAN FP_INFINITE FP_INT_DOWNWARD FP_INT_TONEAREST "
       "FP_INT_TONEARESTFROMZERO FP_INT_TOWARDZERO FP_INT_UPWARD FP_LLOGB0 FP_LLOGBNAN "
       "FP_NAN FP_NORMAL FP_SUBNORMAL FP_ZERO HUGE_VAL HUGE_VALF HUGE_VALL HUGE_VAL_F128 "
       "HUGE_VAL_F32 HUGE_VAL_F32X HUGE_VAL_F64 HUGE_VAL_F64X INFINITY MATH_ERREXCEPT "
       "MATH_ERRNO MAXFLOAT M_1_PI M_1_PIf M_1_PIf128 M_1_PIf32 M_1_PIf32x M_1_PIf64 "
       "M_1_PIf64x M_1_PIl M_2_PI M_2_PIf M_2_PIf128 M_2_PIf32 M_2_PIf32x M_2_PIf64 "
       "M_2_PIf64x M_2_PIl M_2_SQRTPI M_2_SQRTPIf M_2_SQRTPIf128 M_2_SQRTPIf32 "
       "M_2_SQRTPIf32x M_2_SQRTPIf64 M_2_SQRTPIf64x M_2_SQRTPIl M_E M_Ef M_Ef128 M_Ef32 "
       "M_Ef32x M_Ef64 M_Ef64x M_El M_LN10 M_LN10f M_LN10f128 M_LN10f32 M_LN10f32x M_LN10f64 "
       "M_LN10f64x M_LN10l M_LN2 M_LN2f M_LN2f128 M_LN2f32 M_LN2f32x M_LN2f64 M_LN2f64x "
       "M_LN2l M_LOG10E M_LOG10Ef M_LOG10Ef128 M_LOG10Ef32 M_LOG10Ef32x M_LOG10Ef64 "
       "M_LOG10Ef64x M_LOG10El M_LOG2E M_LOG2Ef M_LOG2Ef128 M_LOG2Ef32 M_LOG2Ef32x "
       "M_LOG2Ef64 M_LOG2Ef64x M_LOG2El M_PI M_PI_2 M_PI_2f M_PI_2f128 M_PI_2f32 M_PI_2f32x "
       "M_PI_2f64 M_PI_2f64x M_PI_2l M_PI_4 M_PI_4f M_PI_4f128 M_PI_4f32 M_PI_4f32x "
       "M_PI_4f64 M_PI_4f64x M_PI_4l M_PIf M_PIf128 M_PIf32 M_PIf32x M_PIf64 M_PIf64x M_PIl "
       "M_SQRT1_2 M_SQRT1_2f M_SQRT1_2f128 M_SQRT1_2f32 M_SQRT1_2f32x M_SQRT1_2f64 "
       "M_SQRT1_2f64x M_SQRT1_2l M_SQRT2 M_SQRT2f M_SQRT2f128 M_SQRT2f32 M_SQRT2f32x "
       "M_SQRT2f64 M_SQRT2f64x M_SQRT2l NAN SNAN SNANF SNANF128 SNANF32 SNANF32X SNANF64 "
       "SNANF64X SNANL math_errhandling"},
      {"<cstdlib>",
       "BIG_ENDIAN BYTE_ORDER EXIT_FAILURE EXIT_SUCCESS FD_SETSIZE LITTLE_ENDIAN MB_CUR_MAX "
       "NFDBITS NULL PDP_ENDIAN RAND_MAX WCONTINUED WEXITED WNOHANG WNOWAIT WSTOPPED "
       "WUNTRACED"},
      {"<cstdint>",
       "INT16_MAX INT16_MIN INT16_WIDTH INT32_MAX INT32_MIN INT32_WIDTH INT64_MAX INT64_MIN "
       "INT64_WIDTH INT8_MAX INT8_MIN INT8_WIDTH INTMAX_MAX INTMAX_MIN INTMAX_WIDTH "
       "INTPTR_MAX INTPTR_MIN INTPTR_WIDTH INT_FAST16_MAX INT_FAST16_MIN INT_FAST16_WIDTH "
       "INT_FAST32_MAX INT_FAST32_MIN INT_FAST32_WIDTH INT_FAST64_MAX INT_FAST64_MIN "
       "INT_FAST64_WIDTH INT_FAST8_MAX INT_FAST8_MIN INT_FAST8_WIDTH INT_LEAST16_MAX "
       "INT_LEAST16_MIN INT_LEAST16_WIDTH INT_LEAST32_MAX INT_LEAST32_MIN INT_LEAST32_WIDTH "
       "INT_LEAST64_MAX INT_LEAST64_MIN INT_LEAST64_WIDTH INT_LEAST8_MAX INT_LEAST8_MIN "
       "INT_LEAST8_WIDTH PTRDIFF_MAX PTRDIFF_MIN PTRDIFF_WIDTH SIG_ATOMIC_MAX SIG_ATOMIC_MIN "
       "SIG_ATOMIC_WIDTH SIZE_MAX SIZE_WIDTH UINT16_MAX UINT16_WIDTH UINT32_MAX UINT32_WIDTH "
       "UINT64_MAX UINT64_WIDTH UINT8_MAX UINT8_WIDTH UINTMAX_MAX UINTMAX_WIDTH UINTPTR_MAX "
       "UINTPTR_WIDTH UINT_FAST16_MAX UINT_FAST16_WIDTH UINT_FAST32_MAX UINT_FAST32_WIDTH "
       "UINT_FAST64_MAX UINT_FAST64_WIDTH UINT_FAST8_MAX UINT_FAST8_WIDTH UINT_LEAST16_MAX "
       "UINT_LEAST16_WIDTH UINT_LEAST32_MAX UINT_LEAST32_WIDTH UINT_LEAST64_MAX "
       "UINT_LEAST64_WIDTH UINT_LEAST8_MAX UINT_LEAST8_WIDTH WCHAR_MAX WCHAR_MIN WCHAR_WIDTH "
       "WINT_MAX WINT_MIN WINT_WIDTH"},
      {"<cwchar>", "WEOF"},
      {"<climits>",
       "CHAR_BIT CHAR_MAX CHAR_MIN CHAR_WIDTH INT_MAX INT_MIN INT_WIDTH LLONG_MAX LLONG_MIN "
       "LLONG_WIDTH LONG_MAX LONG_MIN LONG_WIDTH MB_LEN_MAX SCHAR_MAX SCHAR_MIN SCHAR_WIDTH "
       "SHRT_MAX SHRT_MIN SHRT_WIDTH UCHAR_MAX UCHAR_WIDTH UINT_MAX UINT_WIDTH ULLONG_MAX "
       "ULLONG_WIDTH ULONG_MAX ULONG_WIDTH USHRT_MAX USHRT_WIDTH"},
      {"<cfloat>",
       "DBL_DECIMAL_DIG DBL_DIG DBL_EPSILON DBL_HAS_SUBNORM DBL_MANT_DIG DBL_MAX "
       "DBL_MAX_10_EXP DBL_MAX_EXP DBL_MIN DBL_MIN_10_EXP DBL_MIN_EXP DBL_TRUE_MIN "
       "DECIMAL_DIG FLT_DECIMAL_DIG FLT_DIG FLT_EPSILON FLT_EVAL_METHOD FLT_HAS_SUBNORM "
       "FLT_MANT_DIG FLT_MAX FLT_MAX_10_EXP FLT_MAX_EXP FLT_MIN FLT_MIN_10_EXP FLT_MIN_EXP "
       "FLT_RADIX FLT_ROUNDS FLT_TRUE_MIN LDBL_DECIMAL_DIG LDBL_DIG LDBL_EPSILON "
       "LDBL_HAS_SUBNORM LDBL_MANT_DIG LDBL_MAX LDBL_MAX_10_EXP LDBL_MAX_EXP LDBL_MIN "
       "LDBL_MIN_10_EXP LDBL_MIN_EXP LDBL_TRUE_MIN"},
      {"<cstdio>", "BUFSIZ EOF FILENAME_MAX FOPEN_MAX L_tmpnam SEEK_CUR SEEK_END SEEK_SET TMP_MAX"},
      {"<cerrno>",
       "E2BIG EACCES EADDRINUSE EADDRNOTAVAIL EAFNOSUPPORT EAGAIN EALREADY EBADF EBADMSG "
       "EBUSY ECANCELED ECHILD ECONNABORTED ECONNREFUSED ECONNRESET EDEADLK EDESTADDRREQ "
       "EDOM EEXIST EFAULT EFBIG EHOSTUNREACH EIDRM EILSEQ EINPROGRESS EINTR EINVAL EIO "
       "EISCONN EISDIR ELOOP EMFILE EMLINK EMSGSIZE ENAMETOOLONG ENETDOWN ENETRESET "
       "ENETUNREACH ENFILE ENOBUFS ENODATA ENODEV ENOENT ENOEXEC ENOLCK ENOLINK ENOMEM "
       "ENOMSG ENOPROTOOPT ENOSPC ENOSR ENOSTR ENOSYS ENOTCONN ENOTDIR ENOTEMPTY "
       "ENOTRECOVERABLE ENOTSOCK ENOTSUP ENOTTY ENXIO EOPNOTSUPP EOVERFLOW EOWNERDEAD EPERM "
       "EPIPE EPROTO EPROTONOSUPPORT EPROTOTYPE ERANGE EROFS ESPIPE ESRCH ETIME ETIMEDOUT "
       "ETXTBSY EWOULDBLOCK EXDEV errno"},
      {"GCC and Clang in GNU mode (-std=gnu++20)", "linux unix"},
  };
  static const std::map<std::string, std::string> table = [] {
    std::map<std::string, std::string> t;
    for (const Group& g : groups) {
      std::istringstream names(g.names);
      for (std::string name; names >> name;) t.emplace(name, g.header);
    }
    return t;
  }();
  return table;
}

inline bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

inline bool is_keyword(const std::string& s) {
  static const std::set<std::string> keywords = {"alignas",       "alignof",     "and",
                                                 "and_eq",        "asm",         "auto",
                                                 "bitand",        "bitor",       "bool",
                                                 "break",         "case",        "catch",
                                                 "char",          "char8_t",     "char16_t",
                                                 "char32_t",      "class",       "compl",
                                                 "concept",       "const",       "consteval",
                                                 "constexpr",     "constinit",   "const_cast",
                                                 "continue",      "co_await",    "co_return",
                                                 "co_yield",      "decltype",    "default",
                                                 "delete",        "do",          "double",
                                                 "dynamic_cast",  "else",        "enum",
                                                 "explicit",      "export",      "extern",
                                                 "false",         "float",       "for",
                                                 "friend",        "goto",        "if",
                                                 "inline",        "int",         "long",
                                                 "mutable",       "namespace",   "new",
                                                 "noexcept",      "not",         "not_eq",
                                                 "nullptr",       "operator",    "or",
                                                 "or_eq",         "private",     "protected",
                                                 "public",        "register",    "reinterpret_cast",
                                                 "requires",      "return",      "short",
                                                 "signed",        "sizeof",      "static",
                                                 "static_assert", "static_cast", "struct",
                                                 "switch",        "template",    "this",
                                                 "thread_local",  "throw",       "true",
                                                 "try",           "typedef",     "typeid",
                                                 "typename",      "union",       "unsigned",
                                                 "using",         "virtual",     "void",
                                                 "volatile",      "wchar_t",     "while",
                                                 "xor",           "xor_eq"};
  return keywords.count(s) != 0;
}

// Reserved for the implementation anywhere ([lex.name]): a double underscore, or an underscore
// and a capital letter first.
inline bool is_reserved(const std::string& s) {
  return s.find("__") != std::string::npos ||
         (s.size() > 1 && s[0] == '_' && std::isupper(static_cast<unsigned char>(s[1])));
}

// What the emitted code declares in the mechanism's namespace mechgen::NAME or relies on there,
// which a mechanism of that name would hide or clash with (templates/kernel.*.mustache).
inline std::string emitted_clash(const std::string& s) {
  if (s == "std") return "would hide namespace std inside the mechanism's namespace";
  if (s == "Kernels" || s == "Params")
    return "is a name of the emitted code (struct " + s + " in the mechanism's namespace)";
  return "";
}

}  // namespace cpp_names_detail

// Why `name` cannot name a `kind` ("parameter", "mechanism", "frame", ...), or "" when it can.
// Quotes the name with quote() (message_text.hpp): the name may hold any character.
inline std::string name_problem(const std::string& name, const std::string& kind) {
  namespace detail = cpp_names_detail;
  const std::string shown_name = quote(name);
  if (!detail::is_identifier(name))
    return shown_name + " is not a valid " + kind +
           " name (letters, digits and '_', not starting with a digit)";
  if (detail::is_keyword(name)) return shown_name + " is a C++ keyword and cannot name a " + kind;
  if (name.rfind("mg_", 0) == 0)
    return shown_name + " is reserved: names starting with 'mg_' belong to mechgen";
  if (detail::is_reserved(name))
    return shown_name +
           " is reserved in C++ (names with '__' or starting with '_' and a capital "
           "letter) and cannot name a " +
           kind;
  if (auto it = detail::macros().find(name); it != detail::macros().end())
    return shown_name + " is a macro of " + it->second + " and cannot name a " + kind;
  if (kind == "mechanism")
    if (const std::string clash = detail::emitted_clash(name); !clash.empty())
      return shown_name + " " + clash + " and cannot name a mechanism";
  return "";
}

}  // namespace mechgen
