#include "scene/expression.hpp"

#include <muParser.h>

#include <cmath>

#include "core/error.hpp"

namespace fempd {

namespace {

// muparser reads "2,5" as two results and keeps the last (5): a decimal comma
// would silently become another number. One value per expression, or an error.
void require_one_value(mu::Parser& parser, const std::string& text, const std::string& where) {
  if (parser.GetNumResults() > 1)
    throw Error(where + ": '" + brief(text) + "' holds " + std::to_string(parser.GetNumResults()) +
                " comma-separated values where one number is expected (write decimals with a point: "
                "2.5, not 2,5)");
}

}  // namespace

struct Expression::Impl {
  mu::Parser parser;
  mutable double x = 0.0, y = 0.0, z = 0.0;
};

Expression::Expression(const std::string& text, const ParameterTable& params,
                       const std::string& where)
    : impl_(std::make_unique<Impl>()), text_(text), where_(where) {
  try {
    for (const auto& [name, value] : params) impl_->parser.DefineConst(name, value);
    impl_->parser.DefineVar("x", &impl_->x);
    impl_->parser.DefineVar("y", &impl_->y);
    impl_->parser.DefineVar("z", &impl_->z);
    impl_->parser.SetExpr(text);
    impl_->parser.Eval();  // forces parsing now, so errors surface at load time
  } catch (const mu::Parser::exception_type& e) {
    throw Error(where + ": cannot parse expression '" + brief(text) + "': " + brief(e.GetMsg()));
  }
  require_one_value(impl_->parser, text, where);
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

double Expression::operator()(double x, double y, double z) const {
  impl_->x = x;
  impl_->y = y;
  impl_->z = z;
  double v = 0.0;
  try {
    v = impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw Error(where_ + ": evaluating '" + brief(text_) + "': " + brief(e.GetMsg()));
  }
  if (!std::isfinite(v))
    throw Error(where_ + ": expression '" + brief(text_) + "' is not finite at x = " +
                std::to_string(x) + ", y = " + std::to_string(y) + ", z = " + std::to_string(z));
  return v;
}

double evaluate_constant(const std::string& text, const ParameterTable& params,
                         const std::string& where) {
  mu::Parser parser;
  double v = 0.0;
  try {
    for (const auto& [name, value] : params) parser.DefineConst(name, value);
    parser.SetExpr(text);
    v = parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw Error(where + ": expected a number or an expression of parameters, got '" + brief(text) +
                "' (" + brief(e.GetMsg()) + ")");
  }
  require_one_value(parser, text, where);
  if (!std::isfinite(v)) throw Error(where + ": '" + brief(text) + "' is not a finite number");
  return v;
}

}  // namespace fempd
