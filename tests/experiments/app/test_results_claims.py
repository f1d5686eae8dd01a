#!/usr/bin/env python3
"""Known answers of scripts/results-claims.py's statistics and verdict rules (issue 17)."""
import importlib.util
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location(
    "claims", os.path.join(here, "..", "..", "..", "scripts", "results-claims.py"))
claims = importlib.util.module_from_spec(spec)
spec.loader.exec_module(claims)
failures = []


def check(name, got, want, tol=1e-9):
    ok = (abs(got - want) <= tol) if isinstance(want, float) else got == want
    if not ok:
        failures.append(f"{name}: got {got!r}, want {want!r}")


# The order-statistic interval of n = 10 is [x_(2), x_(9)] (coverage 97.9 %), as `ritstar report`.
values = [1.0 + 0.1 * i for i in range(9)] + [math.inf]
check("median", claims.median(values), 1.45)
check("interval", claims.median_interval(values), (1.1, 1.8))
lo, hi = claims.median_interval([1, 2, 3, 4, 5])
check("n = 5 has none", math.isnan(lo) and math.isnan(hi), True)
# Mann-Whitney by hand: a = (1, 2, 3) below b = (4, 5, 6): U = 0; mean 4.5, variance 3*3/12*7 = 5.25,
# z = (4.5 - 0.5)/sqrt(5.25), p = erfc(z/sqrt 2) = 0.080856.
u, p = claims.mann_whitney([1, 2, 3], [4, 5, 6])
check("U", u, 0.0)
check("p", p, math.erfc(4 / math.sqrt(5.25) / math.sqrt(2)))
check("p value", round(p, 5), 0.08086)
u, p = claims.mann_whitney([1, 1, 1], [1, 1, 1])
check("all tied", p, 1.0)
check("holm", claims.holm([0.01, 0.04, 0.03]), [0.03, 0.06, 0.06])
# The verdict rules.
check("value inside", claims.value_verdict(2.0, 1.9, 2.1), "holds")
check("value outside", claims.value_verdict(2.2, 1.9, 2.1), "does not hold")
check("bound below", claims.bound_verdict(0.001, 0.002, 0.003), "holds")
check("bound straddled", claims.bound_verdict(0.002, 0.004, 0.003), "inconclusive")
check("bound violated", claims.bound_verdict(0.004, 0.005, 0.003), "does not hold")
check("range met", claims.range_verdict(0.70, 0.79, 0.78, 0.85), "holds")
check("range missed", claims.range_verdict(0.30, 0.40, 0.78, 0.85), "does not hold")
check("combine", claims.combine(["holds", "inconclusive"]), "inconclusive")
check("combine all", claims.combine(["holds", "holds"]), "holds")
check("combine one against", claims.combine(["holds", "does not hold"]), "does not hold")
# The bootstrap is seeded: the same interval twice; none from fewer than 6 trials.
stat = lambda idx: sum(values[i] for i in idx if math.isfinite(values[i])) / len(idx)
check("bootstrap seeded", claims.bootstrap(stat, 10), claims.bootstrap(stat, 10))
check("bootstrap n < 6", math.isnan(claims.bootstrap(stat, 5)[0]), True)

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("results-claims: all checks passed")
