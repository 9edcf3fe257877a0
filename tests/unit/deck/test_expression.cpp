// The *PARAMETER_EXPRESSION grammar: precedence, functions, variables, and its errors.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/expression.h"

using pdamp::Expression;
using pdamp::ExpressionError;

namespace {

double eval(const std::string& text) {
  return Expression::compile(text,
                             [](const std::string& name) -> std::optional<Expression::Binding> {
                               if (name == "A") return Expression::Binding{false, 3.0, 0};
                               if (name == "B_2") return Expression::Binding{false, -0.5, 0};
                               return std::nullopt;
                             })
      .evaluate();
}

}  // namespace

TEST_CASE("expression: arithmetic and precedence", "[expression]") {
  CHECK(eval("1 + 2 * 3") == 7.0);
  CHECK(eval("(1 + 2) * 3") == 9.0);
  CHECK(eval("2 ** 3 ** 2") == 512.0);  // right-associative
  CHECK(eval("-2 ** 2") == -4.0);       // unary minus below the power, as in Fortran
  CHECK(eval("2 ^ 10") == 1024.0);
  CHECK(eval("10 / 4 / 5") == Approx(0.5));
  CHECK(eval("1 - 2 - 3") == -4.0);
  CHECK(eval("1.5e3 + 2D-1") == Approx(1500.2));
  CHECK(eval(".5") == 0.5);
  CHECK(eval("-(-a)") == 3.0);
}

TEST_CASE("expression: functions, pi and names", "[expression]") {
  CHECK(eval("pi") == Approx(M_PI).epsilon(1e-15));
  CHECK(eval("sqrt(16) + abs(B_2)") == 4.5);
  CHECK(eval("sin(pi/2) + cos(0) + tan(0)") == Approx(2.0));
  CHECK(eval("exp(log(7))") == Approx(7.0));
  CHECK(eval("min(4, A, 5)") == 3.0);
  CHECK(eval("max(4, A, 5, -1)") == 5.0);
  CHECK(eval("atan2(1, 1)") == Approx(M_PI / 4));
  CHECK(eval("log10(1000)") == Approx(3.0));
  CHECK(eval("&A * 2") == 6.0);                      // the &name spelling is accepted too
  CHECK(eval("SQRT(a)") == Approx(std::sqrt(3.0)));  // case-insensitive
  CHECK(eval("choose(1, 10, 20, 30)") == 10.0);
  CHECK(eval("choose(A, 10, 20, 30)") == 30.0);
}

TEST_CASE("expression: constants fold, variables stay", "[expression]") {
  const Expression c = Expression::compile("2*pi*100", [](const std::string&) { return std::nullopt; });
  CHECK(c.is_constant());
  const Expression f =
      Expression::compile("5.0e-4*sin(2*pi*100*TIME)", [](const std::string& n) -> std::optional<Expression::Binding> {
        if (n == "TIME") return Expression::Binding{true, 0.0, 0};
        return std::nullopt;
      });
  CHECK_FALSE(f.is_constant());
  const double t = 0.0025;  // a quarter period of 100 Hz
  CHECK(f.evaluate(&t) == Approx(5.0e-4));
}

TEST_CASE("expression: malformed input names the column", "[expression]") {
  auto column_of = [](const std::string& text) {
    try {
      eval(text);
    } catch (const ExpressionError& e) {
      return e.column();
    }
    return -1;
  };
  CHECK(column_of("2*(3+") == 6);  // ends where a value is expected
  CHECK(column_of("1 + ) ") == 5);
  CHECK(column_of("foo(1)") == 1);      // unknown function
  CHECK(column_of("sqrt(1, 2)") == 1);  // wrong arity
  CHECK(column_of("nope + 1") == 1);    // unknown name
  CHECK(column_of("1 2") == 3);         // trailing garbage
  CHECK(column_of("") == 1);
  CHECK(column_of("sqrt(-1)") == 1);  // not finite
  CHECK(column_of("1/0") == 1);
  CHECK(column_of("choose(4, 1, 2, 3)") == 1);  // out of range
  // Parentheses alone cost no evaluation stack; right-nested sums do, and are refused past the limit.
  CHECK(column_of(std::string(65, '(') + "1+1" + std::string(65, ')')) == -1);
  std::string deep;
  for (int i = 0; i < 70; ++i) deep += "1+(";
  deep += "1" + std::string(70, ')');
  CHECK(column_of(deep) == 1);
  CHECK(column_of(std::string(100000, '(')) > 0);  // refused, not a stack overflow
}
