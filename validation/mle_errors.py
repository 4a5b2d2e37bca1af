"""The standard error of the censored exponential MLE mean, as the analysis computes it
(analysis/ensemble_stats exponential_mle_robust), for the validation scripts.

The MLE mean is sum_i g_i / n_ms (censored trials enter at their cap). Its robust (sandwich)
error is sqrt(sum_i (g_i - d_i mean)^2 / n_ms^2 * N/(N-1)), d_i = 1 for an MS trial: without
censoring the sample sd over sqrt(N), the paper's e_i. The exponential (Fisher) error
mean/sqrt(n_ms) is right only for exponential strains.
"""
import math


def sem_mle_robust(g, cens, mle):
    """g: the strains (censored ones at the cap), cens: True where censored, mle: the MLE mean."""
    n_ms = sum(1 for c in cens if not c)
    if n_ms == 0 or len(g) < 2:
        return float("nan")
    ss = sum((x - (0.0 if c else mle)) ** 2 for x, c in zip(g, cens))
    return math.sqrt(ss / n_ms ** 2 * len(g) / (len(g) - 1))


def sem_mle_fisher(mle, n_ms):
    return mle / math.sqrt(n_ms) if n_ms else float("nan")
