// GSL reports errors through a process-wide handler whose default aborts the process (fatal inside
// a Python interpreter). Every code path of the library that calls GSL first calls
// use_gsl_error_codes(), which turns that handler off once (std::call_once), so GSL returns status
// codes, which the callers check and turn into NumericsError.
#pragma once

namespace drft {

void use_gsl_error_codes();

}  // namespace drft
