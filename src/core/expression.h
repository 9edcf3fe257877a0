#pragma once
// The *PARAMETER_EXPRESSION grammar: + - * / ** (also ^), parentheses, numbers, pi, names, and
// sqrt sin cos tan asin acos atan atan2 exp log log10 abs min max choose.
// Compiled once into a postfix program; names bind either to constants (parameters, folded at
// compile time) or to run-time variables (TIME in *DEFINE_CURVE_FUNCTION).
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pdamp {

/// A malformed expression; `column` is 1-based within the expression text.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(int at_column, const std::string& message)
      : std::runtime_error("column " + std::to_string(at_column) + ": " + message), column_(at_column) {}
  int column() const { return column_; }

 private:
  int column_;
};

class Expression {
 public:
  /// What a name stands for: a constant, or slot `slot` of the variables passed to evaluate().
  struct Binding {
    bool is_variable = false;
    double value = 0.0;
    int slot = 0;
  };
  /// Looks up an upper-case name; nullopt means the name is unknown.
  using Resolver = std::function<std::optional<Binding>(const std::string& upper_name)>;

  /// Throws ExpressionError for bad syntax, unknown names or a constant result that is not finite.
  static Expression compile(std::string_view text, const Resolver& resolve);

  /// `variables` holds the run-time variable slots (may be null when there are none).
  double evaluate(const double* variables = nullptr) const;
  bool is_constant() const { return program_.size() == 1 && program_[0].code == Code::Constant; }
  const std::string& text() const { return text_; }

  static constexpr int kMaxStack = 64;
  enum class Code { Constant, Variable, Negate, Add, Subtract, Multiply, Divide, Power, Function };
  struct Op {
    Code code;
    double value = 0.0;  // Constant
    int index = 0;       // Variable: slot; Function: function table index
    int arity = 0;       // Function: number of arguments
  };

 private:
  std::vector<Op> program_;
  std::string text_;
  friend class ExpressionParser;
};

/// Names of the functions the grammar knows (for the keyword manual and messages).
std::vector<std::string> expression_function_names();

}  // namespace pdamp
