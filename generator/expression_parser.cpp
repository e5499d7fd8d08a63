// expression_parser.cpp — pre-lexer + GiNaC's strict parser.
//
// The pre-lexer checks the whole grammar itself, so GiNaC only ever sees well-formed text in
// which every operand is a hidden identifier (mg_0, mg_1, ...) bound in a private table. GiNaC's
// own lexer therefore never reads a user's name (it would treat `Pi` or `I` as literals) nor a
// number (it reads 0.25 as a float). Numbers are bound to placeholder symbols and put back
// afterwards, power by power, so that 10^(10^9) is refused rather than computed exactly.
#include "expression_parser.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "expansion_bound.hpp"
#include "message_text.hpp"

namespace mechgen {

namespace {

struct Token {
  enum Kind { number, name, op, open, close, comma, end };
  Kind kind;
  std::string text;    // for names: without the primes
  std::size_t offset;  // byte offset in the expression text
  int primes = 0;      // th1' -> 1, th1'' -> 2
};

std::string describe(const Token& t) {
  switch (t.kind) {
    case Token::end:
      return "the end of the expression";
    case Token::name:  // a rate is shown bare: th1' rather than 'th1''
      return t.primes ? t.text + std::string(t.primes, '\'') : "'" + t.text + "'";
    default:
      return "'" + t.text + "'";
  }
}

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// A readable form of a character the lexer does not know (the file is valid UTF-8).
std::string show_char(const std::string& text, std::size_t i) {
  auto c = static_cast<unsigned char>(text[i]);
  if (c >= 0x80) {
    std::size_t n = 1;
    while (i + n < text.size() && (static_cast<unsigned char>(text[i + n]) & 0xC0) == 0x80) ++n;
    std::string shown = "'";  // built in steps: GCC 12 warns falsely (-Wrestrict) on a + chain
    shown += text.substr(i, n);
    shown += '\'';
    return shown;
  }
  if (std::isprint(c)) return std::string("'") + text[i] + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

[[noreturn]] void fail(const Mark& start, std::size_t offset, const std::string& message) {
  throw DescriptionError(Mark{start.file, start.line, start.column + static_cast<int>(offset)},
                         message);
}

// "0.25" -> 1/4, "2.5E+2" -> 250: decimals as exact fractions. Null when the exponent is
// beyond any physical value (and would make CLN build enormous integers).
std::optional<GiNaC::numeric> exact_decimal(const std::string& text) {
  auto e = text.find_first_of("eE");
  std::string mantissa = text.substr(0, e);
  long exponent = 0;
  if (e != std::string::npos) {
    std::string written = text.substr(e + 1);
    if (written.size() > 6) return std::nullopt;
    exponent = std::stol(written);  // accepts a leading sign
  }
  std::string digits;
  for (char c : mantissa)
    if (c == '.')
      exponent -= static_cast<long>(mantissa.size() - mantissa.find('.') - 1);
    else
      digits += c;
  if (exponent > 1000 || exponent < -1000) return std::nullopt;
  auto nonzero = digits.find_first_not_of('0');
  digits = nonzero == std::string::npos ? "0" : digits.substr(nonzero);
  return GiNaC::numeric(digits.c_str()) * GiNaC::numeric(10).power(exponent);
}

// Splits the text into tokens, ending with an `end` token.
std::vector<Token> lex(const std::string& text, const Mark& start) {
  std::vector<Token> tokens;
  for (std::size_t i = 0; i < text.size();) {
    char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
    } else if (is_name_start(c)) {
      std::size_t j = i;
      while (j < text.size() && is_name_char(text[j])) ++j;
      Token t{Token::name, text.substr(i, j - i), i};
      while (j < text.size() && text[j] == '\'') ++t.primes, ++j;
      tokens.push_back(t);
      i = j;
    } else if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      // digits [. digits] [e [+-] digits]; the exponent only when digits follow it.
      std::size_t j = i;
      while (j < text.size() && is_digit(text[j])) ++j;
      if (j < text.size() && text[j] == '.') {
        ++j;
        while (j < text.size() && is_digit(text[j])) ++j;
      }
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (k < text.size() && is_digit(text[k])) {
          while (k < text.size() && is_digit(text[k])) ++k;
          j = k;
        }
      }
      tokens.push_back({Token::number, text.substr(i, j - i), i});
      i = j;
    } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '^') {
      tokens.push_back({Token::op, std::string(1, c), i++});
    } else if (c == '(') {
      tokens.push_back({Token::open, "(", i++});
    } else if (c == ')') {
      tokens.push_back({Token::close, ")", i++});
    } else if (c == ',') {
      tokens.push_back({Token::comma, ",", i++});
    } else {
      fail(start, i, "unexpected character " + show_char(text, i) + " in expression");
    }
  }
  tokens.push_back({Token::end, "", text.size()});
  return tokens;
}

// Powers beyond these are refused: no mechanism needs them, and exact arithmetic on them can
// exhaust memory (10^(10^9) has a billion digits).
constexpr int kMaxExponent = 1024;
// Parentheses (groups and argument lists) nest at most this deep; no mechanism needs more.
constexpr std::size_t kMaxNesting = 100;
// Size of an exact number that a power or a product may compute (numerator and denominator
// bits): 10^6 bits multiply in milliseconds; (2^999)^999 is 998001 bits.
constexpr long kMaxExactBits = 1000000;
struct PowerTooLarge {};
struct ProductTooLarge {};

// Bits of e's exact numeric factor: a number's own, a product's numbers' (2^999 x: 1000).
long exact_bits(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    long bits = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) bits += exact_bits(e.op(i));
    return bits;
  }
  if (!GiNaC::is_a<GiNaC::numeric>(e)) return 0;
  const GiNaC::numeric& v = GiNaC::ex_to<GiNaC::numeric>(e);
  const auto rational_bits = [](const GiNaC::numeric& r) {
    return r.is_rational() ? r.numer().int_length() + r.denom().int_length() : 0;
  };
  return v.is_real() ? rational_bits(v) : rational_bits(v.real()) + rational_bits(v.imag());
}

bool too_large(const GiNaC::ex& base, const GiNaC::ex& exponent) {
  if (!GiNaC::is_a<GiNaC::numeric>(exponent)) return false;
  GiNaC::numeric x = GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(exponent));
  if (x > kMaxExponent) return true;
  return x * exact_bits(base) > kMaxExactBits;
}

// Replaces the placeholders by their numbers bottom-up, checking each power's exponent first.
struct PutNumbersBack : GiNaC::map_function {
  explicit PutNumbersBack(const GiNaC::exmap& n) : numbers(n) {}
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto it = numbers.find(e);
      return it == numbers.end() ? e : it->second;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      GiNaC::ex base = (*this)(e.op(0)), exponent = (*this)(e.op(1));
      if (too_large(base, exponent)) throw PowerTooLarge{};
      // GiNaC's power::eval throws on 0^x with Re(x) <= 0 after the power was allocated, and
      // that power is never freed (found by fuzz_expression: `1/0` leaked 72 bytes). Refuse it
      // before GiNaC sees it, with GiNaC's words.
      if (base.is_zero() && GiNaC::is_a<GiNaC::numeric>(exponent)) {
        const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(exponent);
        if (x.is_zero()) throw std::domain_error("power::eval(): pow(0,0) is undefined");
        if (x.real().is_negative()) throw std::domain_error("power::eval(): division by zero");
        if (x.real().is_zero()) throw std::domain_error("power::eval(): pow(0,I) is undefined");
      }
      return GiNaC::pow(base, exponent);
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
      // Not e.map(): that evaluates a heap copy, which GiNaC leaks when the evaluation throws
      // (log(0), tan(pi/2); found by scripts/test_sanitized.sh). A function built here on the
      // stack is evaluated on its way into an ex and unwinds cleanly.
      GiNaC::exvector arguments;
      for (std::size_t i = 0; i < e.nops(); ++i) arguments.push_back((*this)(e.op(i)));
      return GiNaC::function(GiNaC::ex_to<GiNaC::function>(e).get_serial(), arguments);
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      // Each power passes too_large alone; their product, multiplied one factor at a time, took
      // time quadratic in the count (60 factors of 998001 bits: 5.5 s; found by the fuzzers).
      GiNaC::exvector factors;
      long bits = 0;
      for (std::size_t i = 0; i < e.nops(); ++i) {
        factors.push_back((*this)(e.op(i)));
        bits += exact_bits(factors.back());
        if (bits > kMaxExactBits) throw ProductTooLarge{};
      }
      return GiNaC::mul(factors);
    }
    return e.map(*this);
  }
  const GiNaC::exmap& numbers;
};

// ---- values a double can hold ---------------------------------------------------------------
// The emitted code computes every part of an expression in doubles: a constant beyond double's
// range is printed as inf, a nonzero one below it as 0 (or a denormal that has lost its digits),
// and sqrt(-1) (GiNaC's I), acos(2) or exp(exp(1000)) compute NaN or inf at run time.

// A part of an expression whose value no double holds.
struct BadValue {
  enum Kind { complex, too_large, too_small, division_by_zero, undefined } kind;
  GiNaC::ex part;
};

// Double's largest value and its smallest normal one, exactly.
const GiNaC::numeric& largest_double() {
  static const GiNaC::numeric v = (GiNaC::numeric(2).power(53) - 1) * GiNaC::numeric(2).power(971);
  return v;
}
const GiNaC::numeric& smallest_double() {
  static const GiNaC::numeric v = GiNaC::numeric(2).power(-1022);
  return v;
}

// Whether a double holds the number (a nonzero one rounding to neither 0 nor inf).
bool fits_double(const GiNaC::numeric& v) {
  const GiNaC::numeric magnitude = GiNaC::abs(v);
  return magnitude.is_zero() || (magnitude >= smallest_double() && magnitude <= largest_double());
}

// Throws BadValue when no double holds v (the value of `part`).
void check_double(const GiNaC::numeric& v, const GiNaC::ex& part) {
  if (!v.is_real()) throw BadValue{BadValue::complex, part};
  const GiNaC::numeric magnitude = GiNaC::abs(v);
  if (magnitude > largest_double()) throw BadValue{BadValue::too_large, part};
  if (!magnitude.is_zero() && magnitude < smallest_double())
    throw BadValue{BadValue::too_small, part};
}

// Parts whose value would overflow or underflow by far are refused before CLN computes them
// (exp(1e300) would take its time): ln of their magnitude, when it is that large.
std::optional<double> log_magnitude(const GiNaC::ex& e, const std::vector<GiNaC::numeric>& args) {
  if (GiNaC::is_a<GiNaC::power>(e)) {
    if (args[0].is_zero()) return std::nullopt;
    return args[1].to_double() * std::log(std::fabs(args[0].to_double()));
  }
  if (!GiNaC::is_a<GiNaC::function>(e)) return std::nullopt;
  const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
  if (name == "exp") return args[0].to_double();
  if (name == "sinh" || name == "cosh") return std::fabs(args[0].to_double());
  return std::nullopt;
}

// The value of e from its operands' values, as the emitted code computes it.
GiNaC::numeric combine(const GiNaC::ex& e, const std::vector<GiNaC::numeric>& args) {
  if (auto m = log_magnitude(e, args); m && std::fabs(*m) > 750)
    throw BadValue{*m > 0 ? BadValue::too_large : BadValue::too_small, e};
  GiNaC::numeric v = GiNaC::is_a<GiNaC::mul>(e) ? 1 : 0;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (const auto& a : args) v += a;
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    for (const auto& a : args) v *= a;
  } else {
    GiNaC::ex value;
    try {
      if (GiNaC::is_a<GiNaC::power>(e)) {
        // 0^x with x <= 0 (a division by zero) throws in GiNaC after allocating: refuse it first.
        if (args[0].is_zero() && !args[1].is_positive())
          throw BadValue{args[1].is_zero() ? BadValue::undefined : BadValue::division_by_zero, e};
        value = GiNaC::pow(args[0], args[1]).evalf();
      } else if (GiNaC::is_a<GiNaC::function>(e)) {
        // Built on the stack, as in PutNumbersBack: a throwing evaluation unwinds cleanly.
        const GiNaC::exvector arguments(args.begin(), args.end());
        value = GiNaC::ex(GiNaC::function(GiNaC::ex_to<GiNaC::function>(e).get_serial(), arguments))
                    .evalf();
      }
    } catch (const std::exception&) {  // log(0), atan2(0, 0): poles and undefined values
      throw BadValue{BadValue::undefined, e};
    }
    if (!GiNaC::is_a<GiNaC::numeric>(value)) throw BadValue{BadValue::undefined, e};
    v = GiNaC::ex_to<GiNaC::numeric>(value);
  }
  return v;
}

// The value of e, part by part, when it depends on no symbol but those of `values`; throws
// BadValue at the first part (innermost first) whose value no double holds. Every operand is
// visited, so that a bad constant part is found also beside a coordinate.
std::optional<GiNaC::numeric> evaluate(const GiNaC::ex& e, const GiNaC::exmap& values) {
  std::optional<GiNaC::numeric> v;
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    v = GiNaC::ex_to<GiNaC::numeric>(e);
  } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
    auto it = values.find(e);
    if (it == values.end() || !GiNaC::is_a<GiNaC::numeric>(it->second)) return std::nullopt;
    v = GiNaC::ex_to<GiNaC::numeric>(it->second);
  } else if (GiNaC::is_a<GiNaC::constant>(e)) {
    v = GiNaC::ex_to<GiNaC::numeric>(e.evalf());
  } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e) ||
             GiNaC::is_a<GiNaC::power>(e) || GiNaC::is_a<GiNaC::function>(e)) {
    std::vector<GiNaC::numeric> args;
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (auto a = evaluate(e.op(i), values)) args.push_back(*a);
    if (args.size() != e.nops()) return std::nullopt;
    v = combine(e, args);
  } else {
    return std::nullopt;
  }
  check_double(*v, e);
  return v;
}

std::string bad_value_message(const BadValue& bad, const std::string& when) {
  std::ostringstream part;
  part << bad.part;
  const std::string shown_part = quote(part.str());
  switch (bad.kind) {
    case BadValue::complex:
      if (GiNaC::is_a<GiNaC::numeric>(bad.part))  // GiNaC's I: sqrt(-1), log(-1) = I*pi
        return "expression is not real" + when + ": it holds the imaginary number " + shown_part +
               " (a square root or a logarithm of a negative number)";
      return "expression is not real" + when + ": " + shown_part + " has an imaginary part";
    case BadValue::too_large:
      return "expression is out of double's range" + when + ": " + shown_part +
             " is larger than 1.8e308";
    case BadValue::too_small:
      return "expression is out of double's range" + when + ": " + shown_part +
             " is not 0 but smaller than 2.2e-308";
    case BadValue::division_by_zero:
      return "expression cannot be evaluated" + when + ": " + shown_part + " divides by zero";
    case BadValue::undefined:
      break;
  }
  return "expression cannot be evaluated" + when + ": " + shown_part + " is undefined";
}

}  // namespace

const std::map<std::string, int>& ExpressionParser::functions() {
  // The subset of GiNaC's functions that the emitted C++ (<cmath>) can evaluate.
  static const std::map<std::string, int> table = {
      {"sin", 1},  {"cos", 1},  {"tan", 1},  {"asin", 1}, {"acos", 1}, {"atan", 1}, {"atan2", 2},
      {"sinh", 1}, {"cosh", 1}, {"tanh", 1}, {"sqrt", 1}, {"exp", 1},  {"log", 1},
  };
  return table;
}

void check_values(const GiNaC::ex& e, const GiNaC::exmap& values, const Mark& start,
                  const std::string& when) {
  try {
    evaluate(e, values);
  } catch (const BadValue& bad) {
    throw DescriptionError(start, bad_value_message(bad, when));
  }
}

ExpressionParser::ExpressionParser(const Description& d) {
  std::map<std::string, const Coordinate*> coordinates;
  std::map<std::string, std::string> owner;
  for (const auto& s : d.subsystems)
    for (const auto& c : s.coordinates) {
      coordinates[c.name] = &c;
      owner[c.name] = s.name;
    }
  for (const auto& [name, value] : d.symbols) {
    if (name == "pi" || name.find('\'') != std::string::npos) continue;
    auto c = coordinates.find(name);
    if (c == coordinates.end()) {
      names_[name] = Name{Kind::parameter, value, GiNaC::ex(), ""};
      continue;
    }
    auto rate = d.symbols.find(name + "'");
    names_[name] =
        Name{Kind::coordinate, value,
             rate != d.symbols.end() ? rate->second : GiNaC::ex(c->second->rate), owner[name]};
  }
}

ExpressionParser::ExpressionParser(const Description& d, const Subsystem& scope)
    : ExpressionParser(d) {
  scope_ = scope.name;
}

// One expression's grammar check and translation into GiNaC's syntax, every operand a hidden
// identifier bound in `table` (numbers to placeholder symbols, put back after GiNaC has read
// the text). Errors are thrown at the offending token.
class ExpressionTranslator {
 public:
  ExpressionTranslator(const ExpressionParser& parser, const Mark& start, Allowed allowed, const std::string& what)
      : parser_(parser), start_(start), allowed_(allowed), what_(what) {}

  void translate(const std::vector<Token>& tokens) {
    for (std::size_t k = 0; k < tokens.size(); ++k) {
      const Token& t = tokens[k];
      if (!want_operand_) {
        operator_or_end(t);
      } else if (t.kind == Token::name && tokens[k + 1].kind == Token::open) {
        call(t, tokens[k + 1]);
        ++k;  // the '(' is consumed with the name
        previous_ = &tokens[k];
        continue;
      } else {
        operand(t);
      }
      previous_ = &t;
    }
  }

  std::string out;
  GiNaC::symtab table;
  GiNaC::exmap numbers;  // placeholder symbol -> exact number

 private:
  // One level of parentheses: a plain group or a function's argument list.
  struct Group {
    std::size_t open;          // offset of '('
    const Token* function;     // the called function, or null
    int arguments = 1;         // commas seen + 1
    bool after_power = false;  // a '^' was seen since the last + - * / or ','
  };

  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const { fail(start_, offset, message); }

  std::string bind(const GiNaC::ex& value) {
    std::string id = "mg_" + std::to_string(table.size());
    table[id] = value;
    return id;
  }

  void open_group(const Token& open, const Token* function) {
    // GiNaC's parser, and every recursion over the expression after it, descends once per
    // level: deep nesting would overflow the stack (at about 8000 levels) instead of failing.
    if (groups_.size() > kMaxNesting)
      fail_at(open.offset, "expression nests parentheses deeper than " + std::to_string(kMaxNesting) + " levels");
    groups_.push_back({open.offset, function});
  }

  bool after_open() const {
    return previous_ == nullptr || previous_->kind == Token::open || previous_->kind == Token::comma;
  }

  // Where an operand is expected: a number, a name, '(' or a sign.
  void operand(const Token& t) {
    switch (t.kind) {
      case Token::number: return number(t);
      case Token::name: return name(t);
      case Token::open:
        open_group(t, nullptr);
        out += "(";
        return;
      case Token::op:
        if (t.text == "+" || t.text == "-") return sign(t);
        if (t.text == "*" && previous_ && previous_->kind == Token::op && previous_->text == "*")
          fail_at(previous_->offset, "'**' is not an operator; write x^2 for a power");
        [[fallthrough]];
      case Token::comma: fail_at(t.offset, "expected a number, a name or '(' before " + describe(t));
      case Token::close: return missing_operand_before_close(t);
      case Token::end:
        if (!previous_) fail_at(0, "empty expression");
        fail_at(previous_->offset, "expression ends after " + describe(*previous_));
    }
  }

  void number(const Token& t) {
    auto value = exact_decimal(t.text);
    if (!value || !fits_double(*value))
      fail_at(t.offset, "number " + quote(t.text) + " is out of double's range (nonzero magnitudes 2.2e-308 to 1.8e308)");
    GiNaC::symbol placeholder;
    numbers[placeholder] = *value;
    out += bind(placeholder);
    want_operand_ = false;
  }

  void name(const Token& t) {
    if (ExpressionParser::functions().count(t.text))
      fail_at(t.offset, "function '" + t.text + "' needs an argument list, as in " + t.text + "(x)");
    auto key = t.text + std::string(t.primes, '\'');
    auto h = hidden_of_.find(key);
    out += h != hidden_of_.end() ? h->second : (hidden_of_[key] = bind(resolve(t)));
    want_operand_ = false;
  }

  void call(const Token& name, const Token& open) {
    if (!ExpressionParser::functions().count(name.text)) {
      if (parser_.names_.count(name.text) || name.text == "pi") fail_at(name.offset, "'" + name.text + "' is not a function");
      fail_at(name.offset, "unknown function " + quote(name.text));
    }
    if (name.primes > 0) fail_at(name.offset, "a function call cannot have a rate");
    open_group(open, &name);
    out += name.text + "(";
  }

  void sign(const Token& t) {
    // GiNaC lets a sign after an operator swallow the rest of the expression (2*-a+b would be
    // 2*(b-a)), so signs are only accepted where that is harmless.
    if (!after_open()) fail_at(t.offset, "a sign cannot follow an operator: put the signed term in parentheses, as in x*(-y)");
    out += t.text;
  }

  void missing_operand_before_close(const Token& t) const {
    const Group& group = groups_.back();
    if (previous_ && previous_->kind == Token::open) {
      if (group.function) {
        const int n = ExpressionParser::functions().at(group.function->text);
        fail_at(group.function->offset, "function '" + group.function->text + "' needs " + std::to_string(n) +
                                            " argument" + (n == 1 ? "" : "s") + ", got none");
      }
      fail_at(t.offset, "empty parentheses");
    }
    fail_at(t.offset, "expected a number, a name or '(' before ')'");
  }

  // After an operand: an operator, ',', ')' or the end.
  void operator_or_end(const Token& t) {
    Group& group = groups_.back();
    switch (t.kind) {
      case Token::op:
        // GiNaC rejects a^b^c; say how to write it.
        if (t.text == "^" && group.after_power) fail_at(t.offset, "a^b^c is ambiguous: write a^(b^c) or (a^b)^c");
        group.after_power = t.text == "^";
        out += t.text;
        want_operand_ = true;
        return;
      case Token::comma:
        if (!group.function) fail_at(t.offset, "',' outside a function's argument list");
        ++group.arguments;
        group.after_power = false;
        out += ",";
        want_operand_ = true;
        return;
      case Token::close: return close_group(t);
      case Token::end:
        if (groups_.size() > 1) fail_at(groups_.back().open, "unclosed '('");
        return;
      case Token::number:
      case Token::name:
      case Token::open: fail_at(t.offset, "expected an operator (such as '*') before " + describe(t));
    }
  }

  void close_group(const Token& t) {
    if (groups_.size() == 1) fail_at(t.offset, "unmatched ')'");
    const Group& group = groups_.back();
    if (group.function) {
      const int n = ExpressionParser::functions().at(group.function->text);
      if (group.arguments != n)
        fail_at(group.function->offset, "function '" + group.function->text + "' takes " + std::to_string(n) +
                                            " argument" + (n == 1 ? "" : "s") + ", got " +
                                            std::to_string(group.arguments));
    }
    groups_.pop_back();
    out += ")";
  }

  // A name's symbol, if the field may depend on it.
  GiNaC::ex resolve(const Token& t) const {
    if (t.text == "pi" && t.primes == 0) return GiNaC::Pi;
    auto it = parser_.names_.find(t.text);
    if (it == parser_.names_.end()) fail_at(t.offset, "unknown symbol " + quote(t.text) + " in expression");
    const ExpressionParser::Name& n = it->second;
    if (n.kind == ExpressionParser::Kind::parameter) {
      if (t.primes > 0) fail_at(t.offset, "'" + t.text + "' is a parameter and has no rate; only coordinates do");
      if (allowed_ < Allowed::parameters) fail_at(t.offset, what_ + " must not depend on parameter '" + t.text + "'");
      return n.symbol;
    }
    if (t.primes > 1) fail_at(t.offset, "accelerations such as " + describe(t) + " are not allowed in expressions");
    if (t.primes == 1 && allowed_ < Allowed::rates)
      fail_at(t.offset, what_ + " must not depend on the rate " + describe(t) + " (rates are allowed only in speeds)");
    if (allowed_ < Allowed::coordinates) fail_at(t.offset, what_ + " must not depend on coordinate '" + t.text + "'");
    const auto& scope = parser_.scope_;
    if (scope && n.subsystem != *scope)
      fail_at(t.offset, "coordinate '" + t.text + "' belongs to subsystem '" + n.subsystem + "'; " + what_ +
                            " may only use coordinates of subsystem '" + *scope + "'");
    return t.primes == 1 ? n.rate : n.symbol;
  }

  const ExpressionParser& parser_;
  const Mark& start_;
  Allowed allowed_;
  const std::string& what_;
  std::map<std::string, std::string> hidden_of_;  // user name (with primes) -> hidden identifier
  std::vector<Group> groups_{{0, nullptr}};
  const Token* previous_ = nullptr;  // null at the start
  bool want_operand_ = true;
};

namespace {

// GiNaC's reading of well-formed translated text, the numbers put back. What can still be
// thrown is an evaluation error (1/0, 0^0, log(0), tan(pi/2)) or a bound on exact numbers;
// GiNaC's messages read "power::eval(): division by zero".
GiNaC::ex read_translation(const ExpressionTranslator& x, const Mark& start) {
  auto first_line = [](const char* s) {
    std::string m(s);
    m = m.substr(0, m.find('\n'));
    auto colon = m.find("): ");
    return colon == std::string::npos ? m : m.substr(colon + 3);
  };
  try {
    GiNaC::parser reader(x.table, true);
    PutNumbersBack put_back(x.numbers);
    return put_back(reader(x.out));
  } catch (const PowerTooLarge&) {
    fail(start, 0, "expression has a power too large to compute exactly");
  } catch (const ProductTooLarge&) {
    fail(start, 0,
         "expression has a product of numbers too large to compute exactly (more than " +
             std::to_string(kMaxExactBits) + " bits)");
  } catch (const std::domain_error& e) {  // includes GiNaC::pole_error
    fail(start, 0, "expression cannot be evaluated: " + first_line(e.what()));
  } catch (const std::exception& e) {  // parse_error, invalid_argument, CLN's exceptions
    fail(start, 0, "invalid expression: " + first_line(e.what()));
  } catch (...) {
    fail(start, 0, "invalid expression");
  }
}

}  // namespace

GiNaC::ex ExpressionParser::parse(const std::string& text, const Mark& start, Allowed allowed,
                                  const std::string& what) const {
  ExpressionTranslator translation(*this, start, allowed, what);
  translation.translate(lex(text, start));
  const GiNaC::ex result = read_translation(translation, start);
  check_values(result, {}, start);
  if (expansion_bound(result) > kMaxExpandedTerms)
    fail(start, 0,
         "expression expands to more than " + std::to_string(kMaxExpandedTerms) +
             " terms, the limit for one expression (a sum of n terms to the power k has C(n+k-1, k))");
  return result;
}

}  // namespace mechgen
