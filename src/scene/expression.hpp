// User expressions (muparser): displacement fields u(x, y, z) and numeric scene
// values written in terms of named parameters.
#pragma once

#include <map>
#include <memory>
#include <string>

namespace fempd {

using ParameterTable = std::map<std::string, double>;

class Expression {
 public:
  // Compiles text with variables x, y and z and the parameters as constants.
  // Throws Error naming `where` when the text does not parse.
  Expression(const std::string& text, const ParameterTable& params, const std::string& where);
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;

  double operator()(double x, double y = 0.0, double z = 0.0) const;
  const std::string& text() const { return text_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string text_;
  std::string where_;
};

// Evaluates a constant expression of parameters (no x, y, z).
double evaluate_constant(const std::string& text, const ParameterTable& params,
                         const std::string& where);

}  // namespace fempd
