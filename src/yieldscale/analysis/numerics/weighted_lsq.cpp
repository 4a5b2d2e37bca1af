#include "yieldscale/analysis/numerics/weighted_lsq.hpp"
#include "yieldscale/analysis/numerics/gsl_errors.hpp"

#include <gsl/gsl_multifit.h>

#include <cmath>

namespace ys::analysis {

bool weighted_lsq(const std::vector<double>& X, std::size_t p, const std::vector<double>& y,
                  const std::vector<double>& w, std::vector<double>& c, double& chi2) {
  const GslErrorsReturned gsl_errors;  // a failed fit is the returned status
  const std::size_t n = y.size();
  gsl_matrix* gX = gsl_matrix_alloc(n, p);
  gsl_vector* gy = gsl_vector_alloc(n);
  gsl_vector* gw = gsl_vector_alloc(n);
  gsl_vector* gc = gsl_vector_alloc(p);
  gsl_matrix* cov = gsl_matrix_alloc(p, p);
  gsl_multifit_linear_workspace* ws = gsl_multifit_linear_alloc(n, p);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < p; ++k) gsl_matrix_set(gX, i, k, X[i * p + k]);
    gsl_vector_set(gy, i, y[i]);
    gsl_vector_set(gw, i, w[i]);
  }
  const int status = gsl_multifit_wlinear(gX, gw, gy, gc, cov, &chi2, ws);
  c.resize(p);
  for (std::size_t k = 0; k < p; ++k) c[k] = gsl_vector_get(gc, k);
  gsl_multifit_linear_free(ws);
  gsl_matrix_free(cov);
  gsl_vector_free(gc);
  gsl_vector_free(gw);
  gsl_vector_free(gy);
  gsl_matrix_free(gX);
  return status == 0 && std::isfinite(chi2);
}

}  // namespace ys::analysis
