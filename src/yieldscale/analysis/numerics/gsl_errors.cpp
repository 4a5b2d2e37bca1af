#include "yieldscale/analysis/numerics/gsl_errors.hpp"

#include <gsl/gsl_errno.h>

#include <mutex>

namespace ys::analysis {
namespace {
std::mutex gsl_mutex;
int gsl_scopes = 0;
gsl_error_handler_t* gsl_previous = nullptr;
}  // namespace

GslErrorsReturned::GslErrorsReturned() {
  const std::lock_guard<std::mutex> lock(gsl_mutex);
  if (gsl_scopes++ == 0) gsl_previous = gsl_set_error_handler_off();
}

GslErrorsReturned::~GslErrorsReturned() {
  const std::lock_guard<std::mutex> lock(gsl_mutex);
  if (--gsl_scopes == 0) gsl_set_error_handler(gsl_previous);
}

}  // namespace ys::analysis
