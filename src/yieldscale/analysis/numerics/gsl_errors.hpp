// GSL's default error handler aborts the process. The analysis reports failures itself (LmResult,
// status flags, NaN), so every function that calls GSL holds a GslErrorsReturned while it does:
// GSL's handler is off (errors come back as status codes) from the first such scope until the
// last one ends, then the handler that was set before is restored. Counted under a mutex, so
// nested scopes and threads (bootstrap) share one switch; nothing is switched off process-wide
// behind a caller's back.
#pragma once

namespace ys::analysis {

class GslErrorsReturned {
 public:
  GslErrorsReturned();
  ~GslErrorsReturned();
  GslErrorsReturned(const GslErrorsReturned&) = delete;
  GslErrorsReturned& operator=(const GslErrorsReturned&) = delete;
};

}  // namespace ys::analysis
