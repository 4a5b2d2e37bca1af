#include "yieldscale/analysis/numerics/lm_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "yieldscale/analysis/numerics/gsl_errors.hpp"

namespace ys::analysis {

namespace {

struct Problem {
  const ResidualFn* fn;
  std::vector<double> p;
  std::vector<double> r;
  const JacobianFn* jac = nullptr;
  std::vector<double> J;
};

int gsl_jacobian(const gsl_vector* x, void* data, gsl_matrix* J) {
  auto* pr = static_cast<Problem*>(data);
  const std::size_t np = pr->p.size();
  for (std::size_t k = 0; k < np; ++k) pr->p[k] = gsl_vector_get(x, k);
  (*pr->jac)(pr->p, pr->J);
  for (std::size_t i = 0; i < pr->r.size(); ++i) {
    for (std::size_t k = 0; k < np; ++k) {
      const double v = pr->J[i * np + k];
      if (!std::isfinite(v)) return GSL_EDOM;
      gsl_matrix_set(J, i, k, v);
    }
  }
  return GSL_SUCCESS;
}

int gsl_residuals(const gsl_vector* x, void* data, gsl_vector* f) {
  auto* pr = static_cast<Problem*>(data);
  for (std::size_t k = 0; k < pr->p.size(); ++k) pr->p[k] = gsl_vector_get(x, k);
  (*pr->fn)(pr->p, pr->r);
  for (std::size_t i = 0; i < pr->r.size(); ++i) {
    if (!std::isfinite(pr->r[i])) return GSL_EDOM;
    gsl_vector_set(f, i, pr->r[i]);
  }
  return GSL_SUCCESS;
}

}  // namespace

LmResult lm_fit(std::size_t n, const std::vector<double>& p0, const ResidualFn& residuals,
                int max_iterations, const JacobianFn& jacobian) {
  const std::size_t np = p0.size();
  if (n <= np) throw std::invalid_argument("lm_fit: need more residuals than parameters");
  const GslErrorsReturned gsl_errors;  // failures come back through LmResult

  Problem pr{&residuals, p0, std::vector<double>(n), nullptr, {}};
  if (jacobian) {
    pr.jac = &jacobian;
    pr.J.resize(n * np);
  }
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = gsl_residuals;
  fdf.df = jacobian ? gsl_jacobian : nullptr;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = np;
  fdf.params = &pr;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.trs = gsl_multifit_nlinear_trs_lm;
  params.fdtype = GSL_MULTIFIT_NLINEAR_CTRDIFF;
  gsl_multifit_nlinear_workspace* w =
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, np);
  gsl_vector* x = gsl_vector_alloc(np);
  gsl_matrix* cov = gsl_matrix_alloc(np, np);
  for (std::size_t k = 0; k < np; ++k) gsl_vector_set(x, k, p0[k]);

  LmResult res;
  res.p = p0;
  res.err.assign(np, std::nan(""));
  int info = 0;
  int status = gsl_multifit_nlinear_init(x, &fdf, w);
  if (status == GSL_SUCCESS) {
    status = gsl_multifit_nlinear_driver(static_cast<std::size_t>(max_iterations), 1e-10, 1e-10,
                                         0.0, nullptr, nullptr, &info, w);
  }
  if (status == GSL_SUCCESS) {
    const gsl_vector* pos = gsl_multifit_nlinear_position(w);
    const gsl_vector* f = gsl_multifit_nlinear_residual(w);
    gsl_blas_ddot(f, f, &res.chi2);
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cov);
    const double dof = static_cast<double>(n - np);
    const double scale = std::max(1.0, res.chi2 / dof);
    bool finite = std::isfinite(res.chi2);
    for (std::size_t k = 0; k < np; ++k) {
      res.p[k] = gsl_vector_get(pos, k);
      res.err[k] = std::sqrt(gsl_matrix_get(cov, k, k) * scale);
      finite = finite && std::isfinite(res.p[k]) && std::isfinite(res.err[k]);
    }
    res.corr.assign(np * np, std::nan(""));
    for (std::size_t a = 0; a < np; ++a) {
      for (std::size_t b = 0; b < np; ++b) {
        const double d = std::sqrt(gsl_matrix_get(cov, a, a) * gsl_matrix_get(cov, b, b));
        res.corr[a * np + b] = d > 0.0 ? gsl_matrix_get(cov, a, b) / d : std::nan("");
      }
    }
    res.converged = finite;
  }
  gsl_matrix_free(cov);
  gsl_vector_free(x);
  gsl_multifit_nlinear_free(w);
  return res;
}

}  // namespace ys::analysis
