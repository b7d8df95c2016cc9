"""Sensitivity measures of a spinesim parameter study (docs/studies.md §The report).

Pure functions on the rows of results.csv and the cases of study.json, no plotting:
  one_at_a_time(...)   per parameter the output at its low and high ends (or other values) and
                       the swing, with the base case's output; the tornado chart draws these
  morris(...)          elementary effects EE = dy / du per trajectory step (u: the parameter's
                       position in its range, 0..1), and per parameter mu, mu* = mean |EE|, sigma
  first_order(...)     Var(E[y | x_i]) / Var(y), the first-order (main-effect) index, estimated
                       from the sample by grouping x_i into equal-count bins (a discrete x_i: by value)
  bands(...)           the 5, 50 and 95 % quantiles of an output
"""

import math


def number(text):
    """The float in a results.csv cell, or None (empty, a word such as heel_liftoff)."""
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def numeric_outputs(study, rows):
    """The outputs with a number in at least one "ok" row."""
    names = [o["name"] for o in study["outputs"]]
    return [n for n in names if any(r["status"] == "ok" and number(r[n]) is not None for r in rows)]


def mean(xs):
    return sum(xs) / len(xs)


def variance(xs):
    if len(xs) < 2:
        return 0.0
    m = mean(xs)
    return sum((x - m) ** 2 for x in xs) / (len(xs) - 1)


def quantile(xs, q):
    """Linear interpolation between order statistics (numpy's default, type 7)."""
    s = sorted(xs)
    if not s:
        return None
    h = (len(s) - 1) * q
    lo = math.floor(h)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (h - lo) * (s[hi] - s[lo])


def bands(values):
    return {"p05": quantile(values, 0.05), "p50": quantile(values, 0.50), "p95": quantile(values, 0.95),
            "n": len(values)}


def one_at_a_time(study, rows, output):
    """{'base': y0, 'params': [{'name', 'points': [(value, y)], 'swing': max-min incl. base}]}."""
    base_rows = [r for r in rows if r["changed"] == "" and r["status"] == "ok"]
    y0 = number(base_rows[0][output]) if base_rows else None
    result = {"base": y0, "params": []}
    for p in study["parameters"]:
        pts = [(r[p["name"]], number(r[output])) for r in rows
               if r["changed"] == p["name"] and r["status"] == "ok" and number(r[output]) is not None]
        ys = [y for _, y in pts] + ([y0] if y0 is not None else [])
        swing = (max(ys) - min(ys)) if ys else None
        result["params"].append({"name": p["name"], "base_value": p["base"], "points": pts, "swing": swing})
    return result


def elasticity(p, points, y0):
    """(dy / y0) / (dx / x0) between the low and high end of a continuous parameter, or None."""
    if p.get("discrete") or y0 in (None, 0) or len(points) != 2:
        return None
    x0 = number(p["base"])
    (xa, ya), (xb, yb) = [(number(x), y) for x, y in points]
    if x0 in (None, 0) or xa is None or xb is None or xa == xb:
        return None
    return ((yb - ya) / y0) / ((xb - xa) / x0)


def morris(study, rows, output):
    """Per parameter {'ee': [...], 'mu', 'mu_star', 'sigma'} from consecutive points of each trajectory."""
    names = [p["name"] for p in study["parameters"]]
    u_of = {c["case"]: c["u"] for c in study["cases"]}
    ee = {n: [] for n in names}
    by_case = {r["case"]: r for r in rows}
    cases = study["cases"]
    for prev, cur in zip(cases, cases[1:]):
        if cur["block"] != prev["block"] or cur["changed"] is None:
            continue
        a, b = by_case.get(prev["case"]), by_case.get(cur["case"])
        if not a or not b or a["status"] != "ok" or b["status"] != "ok":
            continue
        ya, yb = number(a[output]), number(b[output])
        if ya is None or yb is None:
            continue
        i = names.index(cur["changed"])
        du = u_of[cur["case"]][i] - u_of[prev["case"]][i]
        if du != 0:
            ee[cur["changed"]].append((yb - ya) / du)
    out = {}
    for n in names:
        e = ee[n]
        out[n] = {"ee": e, "mu": mean(e) if e else None, "mu_star": mean([abs(x) for x in e]) if e else None,
                  "sigma": math.sqrt(variance(e)) if len(e) > 1 else None}
    return out


def first_order(xs, ys, discrete, bins=None):
    """Var(E[y|x]) / Var(y) from paired samples; x grouped by value (discrete) or in equal-count bins.

    With few samples per bin the estimate is biased upwards by about (bins - 1) / (n - 1) for an
    output that does not depend on x; the report states the number of bins.
    """
    pairs = [(x, y) for x, y in zip(xs, ys) if y is not None and x is not None]
    n = len(pairs)
    if n < 3:
        return None
    vy = variance([y for _, y in pairs])
    if vy == 0:
        return None
    if discrete:
        groups = {}
        for x, y in pairs:
            groups.setdefault(x, []).append(y)
        parts = list(groups.values())
    else:
        pairs.sort(key=lambda t: t[0])
        k = bins or max(2, int(round(math.sqrt(n))))
        parts = [[y for _, y in pairs[round(j * n / k):round((j + 1) * n / k)]] for j in range(k)]
        parts = [p for p in parts if p]
    m = mean([y for _, y in pairs])
    between = sum(len(p) * (mean(p) - m) ** 2 for p in parts) / (n - 1)
    return between / vy
