#include "core/expression.h"

#include <cctype>
#include <cmath>

#include "core/text.h"

namespace pdamp {
namespace {

struct FunctionSpec {
  const char* name;
  int min_arity;
  int max_arity;  // -1: any number >= min_arity
  double (*apply)(const double* args, int arity);
};

double choose(const double* a, int n) {
  // choose(k, v1, ..., vn): v_k, k counted from 1 (a table lookup selected by a parameter).
  const double k = std::round(a[0]);
  if (k < 1 || k > n - 1 || std::abs(a[0] - k) > 1e-9) return std::nan("");
  return a[static_cast<int>(k)];
}

const FunctionSpec kFunctions[] = {
    {"SQRT", 1, 1, [](const double* a, int) { return std::sqrt(a[0]); }},
    {"SIN", 1, 1, [](const double* a, int) { return std::sin(a[0]); }},
    {"COS", 1, 1, [](const double* a, int) { return std::cos(a[0]); }},
    {"TAN", 1, 1, [](const double* a, int) { return std::tan(a[0]); }},
    {"ASIN", 1, 1, [](const double* a, int) { return std::asin(a[0]); }},
    {"ACOS", 1, 1, [](const double* a, int) { return std::acos(a[0]); }},
    {"ATAN", 1, 1, [](const double* a, int) { return std::atan(a[0]); }},
    {"ATAN2", 2, 2, [](const double* a, int) { return std::atan2(a[0], a[1]); }},
    {"EXP", 1, 1, [](const double* a, int) { return std::exp(a[0]); }},
    {"LOG", 1, 1, [](const double* a, int) { return std::log(a[0]); }},
    {"LOG10", 1, 1, [](const double* a, int) { return std::log10(a[0]); }},
    {"ABS", 1, 1, [](const double* a, int) { return std::abs(a[0]); }},
    {"MIN", 2, -1,
     [](const double* a, int n) {
       double m = a[0];
       for (int i = 1; i < n; ++i) m = std::fmin(m, a[i]);
       return m;
     }},
    {"MAX", 2, -1,
     [](const double* a, int n) {
       double m = a[0];
       for (int i = 1; i < n; ++i) m = std::fmax(m, a[i]);
       return m;
     }},
    {"CHOOSE", 2, -1, choose},
};
constexpr int kFunctionCount = sizeof(kFunctions) / sizeof(kFunctions[0]);

}  // namespace

// Recursive descent over the text; emits postfix ops as it goes.
class ExpressionParser {
 public:
  ExpressionParser(std::string_view text, const Expression::Resolver& resolve) : text_(text), resolve_(resolve) {}

  Expression parse() {
    Expression e;
    e.text_ = std::string(text_);
    out_ = &e.program_;
    skip_space();
    if (pos_ >= text_.size()) fail("the expression is empty");
    sum();
    skip_space();
    if (pos_ < text_.size()) fail(std::string("unexpected '") + text_[pos_] + "'");
    check_stack_depth(e);
    fold(e);
    return e;
  }

 private:
  std::string_view text_;
  const Expression::Resolver& resolve_;
  size_t pos_ = 0;
  int depth_ = 0;  // open parentheses; bounded so that the recursion cannot exhaust the stack
  static constexpr int kMaxNesting = 256;
  std::vector<Expression::Op>* out_ = nullptr;

  [[noreturn]] void fail(const std::string& message) const {
    throw ExpressionError(static_cast<int>(pos_) + 1, message);
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(std::string_view token) {
    skip_space();
    if (text_.substr(pos_, token.size()) == token) {
      pos_ += token.size();
      return true;
    }
    return false;
  }
  void emit(Expression::Code code) { out_->push_back({code}); }

  void sum() {
    product();
    for (;;) {
      if (accept("+")) {
        product();
        emit(Expression::Code::Add);
      } else if (accept("-")) {
        product();
        emit(Expression::Code::Subtract);
      } else {
        return;
      }
    }
  }
  void product() {
    unary();
    for (;;) {
      skip_space();
      if (text_.substr(pos_, 2) == "**") return;  // handled in power()
      if (accept("*")) {
        unary();
        emit(Expression::Code::Multiply);
      } else if (accept("/")) {
        unary();
        emit(Expression::Code::Divide);
      } else {
        return;
      }
    }
  }
  // Unary minus binds looser than the power, as in Fortran: -2**2 = -4.
  void unary() {
    if (accept("-")) {
      unary();
      emit(Expression::Code::Negate);
    } else if (accept("+")) {
      unary();
    } else {
      power();
    }
  }
  void power() {
    primary();
    if (accept("**") || accept("^")) {
      unary();  // right-associative: 2**3**2 = 2**9
      emit(Expression::Code::Power);
    }
  }
  void primary() {
    skip_space();
    if (pos_ >= text_.size()) fail("the expression ends where a value was expected");
    const char c = text_[pos_];
    if (accept("(")) {
      if (++depth_ > kMaxNesting) fail("the expression nests too deeply");
      sum();
      if (!accept(")")) fail("missing ')'");
      --depth_;
      return;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '&') return name();
    fail(std::string("unexpected '") + c + "'");
  }
  void number() {
    const size_t start = pos_;
    while (pos_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.')) ++pos_;
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E' || text_[pos_] == 'd' || text_[pos_] == 'D')) {
      size_t p = pos_ + 1;
      if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
      if (p < text_.size() && std::isdigit(static_cast<unsigned char>(text_[p]))) {
        pos_ = p;
        while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      }
    }
    const std::string literal(text_.substr(start, pos_ - start));
    const auto value = parse_real(literal);
    if (!value) {
      pos_ = start;
      fail("'" + literal + "' is not a number");
    }
    out_->push_back({Expression::Code::Constant, *value});
  }
  void name() {
    const size_t start = pos_;
    if (text_[pos_] == '&') ++pos_;  // a parameter may be written &NAME here too
    const size_t name_start = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
    const std::string upper = to_upper(text_.substr(name_start, pos_ - name_start));
    if (upper.empty()) fail("'&' must be followed by a parameter name");
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == '(') return call(upper, start);
    if (upper == "PI") {
      out_->push_back({Expression::Code::Constant, M_PI});
      return;
    }
    std::optional<Expression::Binding> binding = resolve_(upper);
    if (!binding) {
      pos_ = start;
      fail("'" + upper + "' is not a defined parameter or variable");
    }
    if (binding->is_variable)
      out_->push_back({Expression::Code::Variable, 0.0, binding->slot});
    else
      out_->push_back({Expression::Code::Constant, binding->value});
  }
  void call(const std::string& upper, size_t start) {
    int index = -1;
    for (int i = 0; i < kFunctionCount; ++i)
      if (upper == kFunctions[i].name) index = i;
    if (index < 0) {
      pos_ = start;
      fail("unknown function '" + upper + "'");
    }
    accept("(");
    int arity = 0;
    if (!accept(")")) {
      do {
        sum();
        ++arity;
      } while (accept(","));
      if (!accept(")")) fail("missing ')' after the arguments of " + upper);
    }
    const FunctionSpec& f = kFunctions[index];
    if (arity < f.min_arity || (f.max_arity >= 0 && arity > f.max_arity)) {
      pos_ = start;
      fail(upper + " takes " +
           (f.max_arity < 0 ? "at least " + std::to_string(f.min_arity) : std::to_string(f.min_arity)) +
           " argument(s), not " + std::to_string(arity));
    }
    out_->push_back({Expression::Code::Function, 0.0, index, arity});
  }
  void check_stack_depth(const Expression& e) {
    int depth = 0;
    for (const Expression::Op& op : e.program_) {
      if (op.code == Expression::Code::Constant || op.code == Expression::Code::Variable)
        ++depth;
      else if (op.code == Expression::Code::Function)
        depth -= op.arity - 1;
      else if (op.code != Expression::Code::Negate)
        --depth;
      if (depth > Expression::kMaxStack) {
        pos_ = 0;
        fail("the expression nests too deeply");
      }
    }
  }
  // A program without variables is evaluated now; its value must be a real number.
  void fold(Expression& e) {
    for (const Expression::Op& op : e.program_)
      if (op.code == Expression::Code::Variable) return;
    const double value = e.evaluate();
    if (!std::isfinite(value)) {
      pos_ = 0;
      fail("the value is not a finite number (a function argument out of range, or a division by zero)");
    }
    e.program_.assign(1, {Expression::Code::Constant, value});
  }
};

Expression Expression::compile(std::string_view text, const Resolver& resolve) {
  return ExpressionParser(text, resolve).parse();
}

double Expression::evaluate(const double* variables) const {
  double stack[kMaxStack];
  int top = 0;
  for (const Op& op : program_) {
    switch (op.code) {
      case Code::Constant:
        stack[top++] = op.value;
        break;
      case Code::Variable:
        stack[top++] = variables[op.index];
        break;
      case Code::Negate:
        stack[top - 1] = -stack[top - 1];
        break;
      case Code::Add:
        --top;
        stack[top - 1] += stack[top];
        break;
      case Code::Subtract:
        --top;
        stack[top - 1] -= stack[top];
        break;
      case Code::Multiply:
        --top;
        stack[top - 1] *= stack[top];
        break;
      case Code::Divide:
        --top;
        stack[top - 1] /= stack[top];
        break;
      case Code::Power:
        --top;
        stack[top - 1] = std::pow(stack[top - 1], stack[top]);
        break;
      case Code::Function:
        top -= op.arity;
        stack[top] = kFunctions[op.index].apply(stack + top, op.arity);
        ++top;
        break;
    }
  }
  return stack[0];
}

std::vector<std::string> expression_function_names() {
  std::vector<std::string> names;
  for (const FunctionSpec& f : kFunctions) names.push_back(f.name);
  return names;
}

}  // namespace pdamp
