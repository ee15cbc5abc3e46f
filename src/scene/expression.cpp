#include "scene/expression.hpp"

#include <muParser.h>

#include <cmath>

#include "core/error.hpp"

namespace fempd {

struct Expression::Impl {
  mu::Parser parser;
  mutable double x = 0.0, y = 0.0;
};

Expression::Expression(const std::string& text, const ParameterTable& params,
                       const std::string& where)
    : impl_(std::make_unique<Impl>()), text_(text), where_(where) {
  try {
    for (const auto& [name, value] : params) impl_->parser.DefineConst(name, value);
    impl_->parser.DefineVar("x", &impl_->x);
    impl_->parser.DefineVar("y", &impl_->y);
    impl_->parser.SetExpr(text);
    impl_->parser.Eval();  // forces parsing now, so errors surface at load time
  } catch (const mu::Parser::exception_type& e) {
    throw Error(where + ": cannot parse expression '" + text + "': " + e.GetMsg());
  }
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

double Expression::operator()(double x, double y) const {
  impl_->x = x;
  impl_->y = y;
  double v = 0.0;
  try {
    v = impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw Error(where_ + ": evaluating '" + text_ + "': " + e.GetMsg());
  }
  if (!std::isfinite(v))
    throw Error(where_ + ": expression '" + text_ + "' is not finite at x = " +
                std::to_string(x) + ", y = " + std::to_string(y));
  return v;
}

double evaluate_constant(const std::string& text, const ParameterTable& params,
                         const std::string& where) {
  mu::Parser parser;
  try {
    for (const auto& [name, value] : params) parser.DefineConst(name, value);
    parser.SetExpr(text);
    const double v = parser.Eval();
    if (!std::isfinite(v)) throw Error(where + ": '" + text + "' is not a finite number");
    return v;
  } catch (const mu::Parser::exception_type& e) {
    throw Error(where + ": expected a number or an expression of parameters, got '" + text +
                "' (" + e.GetMsg() + ")");
  }
}

}  // namespace fempd
