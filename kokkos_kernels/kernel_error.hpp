// The kernels' error for inputs they cannot work with (moment weights that do not
// exist for a horizon, a stencil larger than a kernel's fixed bound). Its message
// says what failed in the kernel's own terms and names no scene key: the layer that
// knows where the input came from (src/model/model.cpp) catches it and rethrows
// fempd::Error naming the key. A caller's misuse of a kernel is std::logic_error.
#pragma once

#include <stdexcept>

namespace fempd {

class KernelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fempd
