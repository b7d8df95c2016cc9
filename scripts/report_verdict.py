"""The verdict: which of the paper's numbers the runs meet, with the tolerances of the validation
tests (test/validation/flexion_test.cpp, impact_test.cpp; explained in docs/validation.md and
docs/validation_impact.md). Each row: quantity, run, paper value, ours, tolerance, met or not.
"""

from dataclasses import dataclass

import metrics
import paper_values as pv
import rundata as rd


@dataclass
class Verdict:
    quantity: str
    run: str
    paper: str
    ours: str
    tolerance: str
    met: bool
    page: str   # the validation page that explains the tolerance


def _f(x, digits=2, unit=""):
    return "n/a" if x is None else f"{x:.{digits}f}{unit}"


def _within(x, lo, hi):
    return x is not None and lo <= x <= hi


def flexion_verdicts(runs):
    out = []
    mets = {r.label: metrics.flexion_metrics(r) for r in runs}
    page = "validation.md"
    for r in runs:
        m = mets[r.label]
        ended = r.summary.get("end_reason")
        out.append(Verdict("ends by heel lift-off", r.label, "yes (t_sim,end)", str(ended), "heel_liftoff",
                           ended == "heel_liftoff", page))
        ref = pv.TABLE4_TIMES_S.get(r.key, {})
        out.append(Verdict("duration t_end − t_SET [s]", r.label, _f(ref.get("duration")), _f(m["duration_s"]),
                           "0.3–1.2 s", _within(m["duration_s"], 0.3, 1.2), page))
    nl = [r for r in runs if r.key == "nl"]
    if nl:
        r, m = nl[0], mets[nl[0].label]
        for key, name in (("lordosis", "ΔL lordosis range [deg]"), ("flexion", "ΔS flexion range [deg]")):
            paper = pv.TABLE3_RANGE_DEG["nl"][key]
            ours = m[f"{key}_range_deg"]
            shown = _f(ours) + (f" ({ours / paper:.2f} × paper)" if ours is not None else "")
            out.append(Verdict(name + " (Table 3)", r.label, _f(paper), shown, "0.3–1.5 × paper",
                               _within(ours, 0.3 * paper, 1.5 * paper), page))
        up, end = m["fz_L4L5_set_N"], m["fz_L4L5_end_N"]
        out.append(Verdict("L4/5 F_z upright [N]", r.label, f"{pv.PAPER_L4L5_UPRIGHT_N:.0f} (Wilke 774–900)",
                           _f(up, 0), "700–1130 N", _within(up, 700, 1130), page))
        out.append(Verdict("L4/5 F_z at t_end [N]", r.label, f"{pv.PAPER_L4L5_FLEXED_N:.0f}", _f(end, 0),
                           "> upright, < 1944 N (Wilke)", up is not None and end is not None and up < end < 1944,
                           page))
        rz = [m[f"rz_range_{lvl}_mm"] for lvl in rd.LEVELS]
        out.append(Verdict("Δr_z per level [mm] (Fig. 12)", r.label,
                           f"{min(pv.PAPER_RZ_RANGE_MM.values()):.2f}–{max(pv.PAPER_RZ_RANGE_MM.values()):.2f}",
                           "n/a" if None in rz else f"{min(rz):.2f}–{max(rz):.2f}", "0.1–1.5 mm each",
                           None not in rz and all(0.1 <= x <= 1.5 for x in rz), page))
        mus = m["musgroup_max_percent"]
        out.append(Verdict("largest F_M/F_max [%]", r.label, f"< {pv.MUSCLE_FNORM_MAX_PERCENT}", _f(mus, 1),
                           "< 40 %", mus is not None and mus < 40, page))
    by_key = {r.key: mets[r.label] for r in runs}
    if all(k in by_key for k in pv.VARIANT_ORDER):
        for key, name in (("lordosis", "ΔL"), ("flexion", "ΔS")):
            v = {k: by_key[k][f"{key}_range_deg"] for k in pv.VARIANT_ORDER}
            ok = None not in v.values() and v["l_M"] < min(v["nl"], v["l_H"]) and v["l_GM"] > max(v["nl"], v["l_H"])
            ours = " < ".join(sorted(v, key=lambda k: v[k] if v[k] is not None else 0))
            out.append(Verdict(f"Table 3 ordering of {name}", "all four", "l_M < nl, l_H < l_GM", ours, "exact",
                               ok, page))
    return out


def impact_verdicts(runs):
    out = []
    for r in runs:
        m = metrics.impact_metrics(r)
        g = m["grf_peak_mps2"]
        out.append(Verdict("peak GRF per decelerated mass [m/s²]", r.label, f"{pv.IMPACT_PEAK_GRF_MPS2:g}",
                           _f(g, 1), "± 25 %", g is not None and abs(g / pv.IMPACT_PEAK_GRF_MPS2 - 1) <= 0.25,
                           "validation_impact.md"))
    return out


def verdicts(kind, runs):
    return flexion_verdicts(runs) if kind == "flexion" else impact_verdicts(runs)
