// The only place that knows the SUNDIALS 6.x / 7.x API differences.
#pragma once

#include <cvode/cvode.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>

namespace drft::cvode_compat {

#if SUNDIALS_VERSION_MAJOR >= 7
inline int create_context(SUNContext* ctx) { return SUNContext_Create(SUN_COMM_NULL, ctx); }
// 7.x reports errors through the context's handler stack; clear it so CVODE stays silent
// (the wrapper reports every failure itself).
inline void silence_errors(void* /*cvode_mem*/, SUNContext ctx) { SUNContext_ClearErrHandlers(ctx); }
#else
inline int create_context(SUNContext* ctx) { return SUNContext_Create(nullptr, ctx); }
inline void silent_handler(int, const char*, const char*, char*, void*) {}
inline void silence_errors(void* cvode_mem, SUNContext /*ctx*/) { CVodeSetErrHandlerFn(cvode_mem, silent_handler, nullptr); }
#endif

}  // namespace drft::cvode_compat
