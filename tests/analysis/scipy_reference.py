#!/usr/bin/python3
"""Reference values for tests/analysis/stats_test.cpp and bootstrap_test.cpp (samples copied into
scipy_samples.h), from Debian 12's
python3-scipy (SciPy 1.10.1, NumPy 1.24.2). Run by hand (/usr/bin/python3 this file); the build
and the tests never call Python: the numbers are copied into the tests, each with its call."""
import numpy as np
import scipy
from scipy import stats, special
from scipy.stats._resampling import _bca_interval

print("# scipy", scipy.__version__, "numpy", np.__version__)

# fixed samples: eta'-like values (n = 3, 4, 10, 20), with ties and zero differences on purpose
S = {
    "a3": [2.1, 3.4, 1.9],
    "b4": [4.0, 5.2, 4.4, 6.1],
    "a10": [2.86, 2.79, 3.02, 2.71, 2.95, 2.88, 2.64, 3.10, 2.83, 2.91],
    "b10": [2.92, 2.60, 2.75, 2.58, 2.81, 2.69, 2.77, 2.55, 2.73, 2.66],
    "a20": [1.61, 1.58, 1.65, 1.60, 1.63, 1.57, 1.66, 1.59, 1.62, 1.64,
            1.60, 1.67, 1.56, 1.61, 1.63, 1.58, 1.65, 1.62, 1.59, 1.60],
    "b20": [1.15, 1.13, 1.17, 1.14, 1.16, 1.12, 1.18, 1.15, 1.14, 1.16,
            1.13, 1.15, 1.17, 1.14, 1.16, 1.15, 1.12, 1.18, 1.14, 1.15],
    "t10": [1.0, 2.0, 2.0, 3.0, 3.0, 3.0, 4.0, 5.0, 5.0, 6.0],
    "u10": [2.0, 3.0, 3.0, 4.0, 5.0, 5.0, 5.0, 6.0, 7.0, 7.0],
    "c5": [0.1, 0.4, 0.2, 0.9, 0.5],
    "d12": [0.3, 0.8, 1.1, 0.7, 1.4, 0.95, 1.2, 0.6, 1.05, 1.3, 0.85, 1.5],
}
# paired: the same seeds; z10 has two zero differences against b10, v10 tied |d|
S["z10"] = [2.92, 2.60, 2.80, 2.70, 2.90, 2.69, 2.85, 2.65, 2.80, 2.75]
S["v10"] = [3.0, 2.5, 2.9, 2.4, 3.1, 2.8, 2.6, 2.7, 2.95, 2.45]
S["w10"] = [2.5, 2.0, 2.9, 2.4, 3.1, 2.8, 2.6, 2.7, 2.95, 2.45]
# paired without any tied |difference|: p10 - b10 and p20 - b20 are all distinct
S["p10"] = [2.953, 2.581, 2.804, 2.636, 2.912, 2.641, 2.853, 2.561, 2.788, 2.727]
S["p20"] = [1.1537, 1.1182, 1.1821, 1.1466, 1.1545, 1.1352, 1.1911, 1.1392, 1.1583, 1.1689,
            1.1217, 1.1576, 1.1654, 1.1518, 1.1749, 1.1463, 1.1398, 1.1704, 1.1296, 1.1623]
S["one3"] = [1.0, 1.0, 1.0]
S["k3"] = [1.0, 2.0, 3.0]

def show(call, res):
    print(f"{call}\n  statistic {res.statistic!r} p {res.pvalue!r}")

for a, b in [("a3", "b4"), ("a10", "b10"), ("a20", "b20"), ("t10", "u10"), ("a10", "a20"), ("c5", "d12"),
             ("one3", "k3")]:
    show(f"ttest_ind({a}, {b}, equal_var=False)", stats.ttest_ind(S[a], S[b], equal_var=False))
for a, b, m in [("a3", "b4", "auto"), ("c5", "d12", "auto"), ("a10", "b10", "auto"), ("a10", "b10", "exact"),
                ("a20", "b20", "auto"), ("t10", "u10", "auto"), ("c5", "d12", "asymptotic"),
                ("a10", "a20", "auto"), ("one3", "one3", "auto")]:
    show(f"mannwhitneyu({a}, {b}, use_continuity=True, alternative='two-sided', method='{m}')",
         stats.mannwhitneyu(S[a], S[b], use_continuity=True, alternative="two-sided", method=m))
for x, y, m in [("p10", "b10", "exact"), ("p20", "b20", "exact"), ("a10", "b10", "approx"),
                ("z10", "b10", "approx"), ("v10", "b10", "approx"), ("w10", "v10", "approx"),
                ("c5", "a3c", "exact"), ("a20", "b20", "approx")]:
    if y == "a3c":
        S["a3c"] = [0.3, 0.1, 0.5, 0.2, 0.35]
    show(f"wilcoxon({x}, {y}, zero_method='wilcox', correction=False, alternative='two-sided', method='{m}')",
         stats.wilcoxon(S[x], S[y], zero_method="wilcox", correction=False, alternative="two-sided", method=m))
# n = 60 pairs: auto takes the normal approximation
x60 = [1 + 0.01 * ((7 * i) % 23) for i in range(60)]
y60 = [1 + 0.0105 * ((11 * i) % 19) + 0.001 * i for i in range(60)]
show("wilcoxon(x60, y60, zero_method='wilcox', correction=False, method='auto')",
     stats.wilcoxon(x60, y60, zero_method="wilcox", correction=False, method="auto"))

for p in [0.025, 0.975, 1e-10, 0.3, 0.9999999]:
    print(f"ndtri({p}) = {special.ndtri(p)!r}")
print(f"norm.sf(8.5) = {stats.norm.sf(8.5)!r}")

def ratio(a, b, axis=-1):
    return np.mean(a, axis=axis) / np.mean(b, axis=axis)

# BCa from a given bootstrap distribution (the replicates below), so the formula is compared exactly
rep = np.array([1.02, 1.05, 1.07, 1.04, 1.09, 1.03, 1.06, 1.08, 1.01, 1.10,
                1.055, 1.045, 1.065, 1.035, 1.075, 1.025, 1.085, 1.015, 1.095, 1.06])
a1, a2, ahat = _bca_interval((np.array(S["a10"]), np.array(S["b10"])), ratio, axis=-1, alpha=0.025,
                             theta_hat_b=rep, batch=None)
print(f"_bca_interval((a10, b10), ratio, alpha=0.025, theta_hat_b=rep): alpha_1 {a1!r} alpha_2 {a2!r} a_hat {ahat!r}")
print(f"  np.percentile(rep, [alpha_1*100, alpha_2*100]) = {np.percentile(rep, a1 * 100)!r}, {np.percentile(rep, a2 * 100)!r}")

# the full bootstrap, with many resamples so that its Monte Carlo error is small
for a, b in [("a10", "b10"), ("a20", "b20"), ("c5", "d12")]:
    r = stats.bootstrap((S[a], S[b]), ratio, vectorized=True, paired=False, method="BCa",
                        confidence_level=0.95, n_resamples=200000, random_state=np.random.default_rng(1))
    print(f"bootstrap(({a}, {b}), ratio of means, method='BCa', n_resamples=200000): "
          f"{r.confidence_interval.low!r} {r.confidence_interval.high!r} se {r.standard_error!r}")
