#include "core/gpdm/lbfgs_failure.h"

#include <stdexcept>
#include <string_view>
#include <typeinfo>

namespace chiro::gpdm {

bool IsLineSearchFailure(const std::exception& error) {
  // The exact types LBFGS++ throws (not subclasses such as std::out_of_range from our own code), with the
  // words its line searches use.
  const std::string_view what = error.what();
  if (typeid(error) == typeid(std::runtime_error)) return what.starts_with("the line search");
  if (typeid(error) == typeid(std::logic_error)) return what.starts_with("the moving direction");
  return false;
}

}  // namespace chiro::gpdm
