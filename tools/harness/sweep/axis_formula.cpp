#include "harness/sweep/axis_formula.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace armsight::harness {

namespace {

/// Recursive descent over the grammar
///   sum     = product { ("+" | "-") product }
///   product = unary { ("*" | "/") unary }
///   unary   = ("-" | "+") unary | power        (-x^2 is -(x^2), as in mathematics)
///   power   = primary [ "^" unary ]            (right-associative: 2^3^2 = 2^9)
///   primary = number | name | name "(" sum { "," sum } ")" | "(" sum ")"
class Parser {
 public:
  Parser(const std::string& text, double x) : s_(text), x_(x) {}

  double Parse() {
    const double v = Sum();
    Skip();
    if (i_ < s_.size()) Fail(std::string("unexpected '") + s_[i_] + "'");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::invalid_argument("formula '" + s_ + "': " + what + " at column " +
                                std::to_string(i_ + 1));
  }
  void Skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool Eat(char c) {
    Skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  double Sum() {
    double v = Product();
    while (true) {
      if (Eat('+')) {
        v += Product();
      } else if (Eat('-')) {
        v -= Product();
      } else {
        return v;
      }
    }
  }
  double Product() {
    double v = Unary();
    while (true) {
      if (Eat('*')) {
        v *= Unary();
      } else if (Eat('/')) {
        v /= Unary();
      } else {
        return v;
      }
    }
  }
  double Unary() {
    if (Eat('-')) return -Unary();
    if (Eat('+')) return Unary();
    return Power();
  }
  double Power() {
    const double base = Primary();
    if (Eat('^')) return std::pow(base, Unary());
    return base;
  }
  double Primary() {
    Skip();
    if (i_ >= s_.size()) Fail("expected a number, x or '('");
    if (Eat('(')) {
      const double v = Sum();
      if (!Eat(')')) Fail("expected ')'");
      return v;
    }
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) Fail("expected a number");
      i_ += static_cast<size_t>(end - begin);
      return v;
    }
    if (!std::isalpha(static_cast<unsigned char>(c))) Fail(std::string("unexpected '") + c + "'");
    const size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
      ++i_;
    const std::string name = s_.substr(start, i_ - start);
    if (name == "x") return x_;
    if (name == "pi") return M_PI;
    if (name == "e") return M_E;
    if (!Eat('(')) {
      i_ = start;
      Fail("unknown name '" + name +
           "' (use x, pi, e, or a function: sqrt, exp, log, log10, sin, cos, tan, abs, min, max)");
    }
    std::vector<double> args = {Sum()};
    while (Eat(',')) args.push_back(Sum());
    if (!Eat(')')) Fail("expected ')' after the arguments of " + name);
    const size_t want = (name == "min" || name == "max") ? 2 : 1;
    static const char* const kOne[] = {"sqrt", "exp", "log", "log10", "sin", "cos", "tan", "abs"};
    bool known = name == "min" || name == "max";
    for (const char* f : kOne) known = known || name == f;
    if (!known) {
      i_ = start;
      Fail("unknown function '" + name + "' (sqrt, exp, log, log10, sin, cos, tan, abs, min, max)");
    }
    if (args.size() != want)
      Fail(name + " takes " + std::to_string(want) + " argument(s), got " +
           std::to_string(args.size()));
    const double a = args[0];
    if (name == "min") return std::min(a, args[1]);
    if (name == "max") return std::max(a, args[1]);
    if (name == "sqrt") return std::sqrt(a);
    if (name == "exp") return std::exp(a);
    if (name == "log") return std::log(a);
    if (name == "log10") return std::log10(a);
    if (name == "sin") return std::sin(a);
    if (name == "cos") return std::cos(a);
    if (name == "tan") return std::tan(a);
    return std::abs(a);
  }

  const std::string& s_;
  double x_;
  size_t i_ = 0;
};

}  // namespace

double EvalFormula(const std::string& formula, double x) {
  const double v = Parser(formula, x).Parse();
  if (!std::isfinite(v)) {
    throw std::invalid_argument("formula '" + formula +
                                "' is not a finite number at x = " + FormulaNumber(x));
  }
  return v;
}

std::string FormulaNumber(double v) {
  char buf[64];
  int precision = 1;
  for (; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  // %g writes 10 as 1e+01 at one digit: more digits (still the same number) until a number of
  // ordinary size is written without an exponent.
  const double a = std::abs(v);
  while (precision < 17 && a >= 1e-4 && a < 1e16 && std::strchr(buf, 'e') != nullptr) {
    std::snprintf(buf, sizeof buf, "%.*g", ++precision, v);
  }
  return buf;
}

namespace {
/// `v` rounded to 12 significant digits: 0.1 x 3 is 0.3, as the user would write it.
double Tidy(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::strtod(buf, nullptr);
}
}  // namespace

std::vector<double> RangeValues(double from, double to, int steps, double step, bool log_spacing) {
  std::vector<double> out;
  if (!(std::isfinite(from) && std::isfinite(to)))
    throw std::invalid_argument("from and to must be finite numbers");
  if (steps > 0) {
    if (log_spacing && !(from > 0 && to > 0)) {
      throw std::invalid_argument("spacing: log needs from and to > 0, got from " +
                                  FormulaNumber(from) + ", to " + FormulaNumber(to));
    }
    for (int k = 0; k < steps; ++k) {
      const double f = steps == 1 ? 0.0 : static_cast<double>(k) / (steps - 1);
      out.push_back(Tidy(log_spacing
                             ? std::exp(std::log(from) + f * (std::log(to) - std::log(from)))
                             : from + f * (to - from)));
    }
    if (steps > 1) out.back() = to;  // exactly the end the user wrote
    return out;
  }
  if (log_spacing) throw std::invalid_argument("spacing: log takes steps, not step");
  if (!(step > 0)) throw std::invalid_argument("step must be > 0, got " + FormulaNumber(step));
  if (to < from)
    throw std::invalid_argument("to (" + FormulaNumber(to) + ") is below from (" +
                                FormulaNumber(from) + ")");
  const double n = std::floor((to - from) / step + 1e-9);
  if (n > 1e6) throw std::invalid_argument("more than a million values");
  for (long k = 0; k <= static_cast<long>(n); ++k)
    out.push_back(Tidy(from + static_cast<double>(k) * step));
  return out;
}

}  // namespace armsight::harness
