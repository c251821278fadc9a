#include "drft/common/gsl_errors.hpp"

#include <mutex>

#include <gsl/gsl_errno.h>

namespace drft {

void use_gsl_error_codes() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

}  // namespace drft
