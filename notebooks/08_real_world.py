# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: pedthrow (Python 3.11)
#     language: python
#     name: pedthrow
# ---

# %% [markdown]
# # 08 · Impact speed against real accidents: calibrated priors, Type I relations, the open model
#
# **Paper section.** Beyond the paper: Brach (EVU 2016) compares the Type II model with
# multibody runs only; this notebook compares it, the Type I formulas and the open multibody
# model with real accidents (issue 18).
#
# **Question.** Given a throw distance, does the impact speed the tools give agree with real
# accidents? With generic wrap priors the Type II model's median read about 50 % high
# against Wood, Simms & Walsh (2005), and its 5–95 % band was too wide to use (issue 18).
#
# **Evidence.** Wood D.P., Simms C.K., Walsh D.G. (2005), "Vehicle-pedestrian collisions:
# validated models for pedestrian impact and projection", *Proc IMechE Part D* 219(2):183–195,
# Table 1: impact speed against throw distance, mean and 0.1 / 99.9 percentile curves, fitted to
# models validated on 185 real wrap and 21 real forward-projection accidents, and a
# pedestrian–ground retardation of 0.561 ± 0.101 (transcribed from a secondary source:
# `data/published/wood_2005.csv`). A second-hand band: a 20 m throw means 40–60 km/h for a fully
# braked pontoon-shaped car (unfallanalyse.hamburg glossary, its table's source not named).
# Toor & Araszewski (2003) Eq 8 as quoted by Brach (2016).
#
# **Model.** The Type II model (`pedthrow.analysis.reconstruct.reconstruct`, the path of
# `pedthrow speed`) with the calibrated priors (`pedthrow.analysis.calibrate`: e and μ = k μ_c
# fitted to Wood's curves over 5–25 m; f_p = Wood's retardation, not fitted) and with the
# generic priors of issue 18; the Type I relations (Wood wrap and forward with their bands,
# Toor–Araszewski, Searle); the open multibody model's committed grid
# (`data/generated/open_multibody.csv`, the open model's own runs, not validated).
#
# **Produces.** `data/priors/calibrated_priors.csv` and `calibration_fit.csv` (rewritten by the
# calibration, byte-stable, when `make all` runs it; a run into another folder, such as `make run`
# or nbval, writes its own priors into that folder's `priors/` and leaves these alone),
# `figures/ext_real_world_wrap`, `ext_real_world_forward`,
# `ext_real_world_residuals` (PNG, PDF, CSV) and `figures/ext_real_world_table.csv`. Runs in
# about half a minute (the calibration dominates).

# %% tags=["parameters"]
vehicle_wrap: str = "average"  # wrap vehicle preset (the calibration case)
vehicle_forward: str = "OneBox"  # forward-projection vehicle preset (the calibration case)
pedestrian: str = "male50"  # pedestrian preset
generic_restitution: list = [0.0, 0.6]  # issue 18's generic wrap priors: e range
generic_impulse_ratio: list = [0.0, 2.0]  # μ range
generic_ground_drag: list = [0.45, 0.75]  # f_p range
throws_m: list = [2.5, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0]  # S evaluated, m
done_when_m: list = [10.0, 20.0, 30.0]  # throws of issue 18's target (median within 15 %)
samples: int = 5000  # Monte Carlo samples per throw distance (reconstruct)
calibration_samples: int = 20000  # samples of the calibration objective
seed: int = 0  # seed of every random draw
recalibrate: bool = True  # rerun the calibration (make all: into data/priors/, others: own)
second_hand_band: list = [20.0, 40.0, 60.0]  # throw m, low and high km/h (UAHH, second-hand)
figures_dir: str = ""  # output folder for figures; empty means the project's figures/

# %%
import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from pedthrow.analysis import calibrate as cal
from pedthrow.analysis.reconstruct import reconstruct, uniform
from pedthrow.data import pedestrian as pedestrian_preset
from pedthrow.data import vehicle as vehicle_preset
from pedthrow.model.formulas import searle_speed_limits, toor_araszewski_speed, wood_speed
from pedthrow.notebook import params
from pedthrow.notebook.figure import saved_figure
from pedthrow.paths import DATA
from pedthrow.present import plotting

# presets by their canonical names ("suv" is "SUV"), as the titles and the table name them
vehicle_wrap, vehicle_forward = (
    params.canonical("vehicle", v) for v in (vehicle_wrap, vehicle_forward)
)
pedestrian = params.canonical("pedestrian", pedestrian)
out_dir = plotting.figures_dir(figures_dir)
KMH = 3.6
S = np.asarray(throws_m, dtype=float)

# %% [markdown]
# ## 1 · The calibration
#
# The objective: at S = 5, 7.5, …, 25 m, the relative speed differences between the model's
# median and Wood's mean (weight 1) and between the model's 0.1 / 99.9 percentiles and Wood's
# 0.1 / 99.9 curves (weight 0.5 each), minimised by `scipy.optimize.least_squares`. S = 27.5 to
# 40 m are held out: the **same source**, so a check of the extrapolation, **not independent
# evidence**.

# %%
# make all rewrites the committed priors; a run into another folder writes its own there
priors_file, fit_file = cal.prior_files(out_dir) if recalibrate else (cal.PRIORS_FILE, cal.FIT_FILE)
if recalibrate:
    results = [cal.calibrate(n, samples=calibration_samples, seed=seed) for n in cal.PRIOR_NAMES]
    cal.write_priors(results, priors_file, fit_file)
fit_table = pd.read_csv(fit_file, comment="#")
priors = cal.read_priors(priors_file)
rows = []
for name, _prior in priors.items():
    for part in ("fit", "holdout"):
        t = fit_table[(fit_table.prior == name) & (fit_table.part == part)]
        rows.append(
            {
                "prior": name,
                "S used": part,
                "S, m": f"{t.throw_m.min():g}–{t.throw_m.max():g}",
                **{
                    f"max |median − Wood {c}| %"
                    if c == "mean"
                    else f"max |p{c} − Wood {c}| %": round(100 * t[f"rel_{c}"].abs().max(), 1)
                    for c in ("0.1", "mean", "99.9")
                },
            }
        )
display(pd.DataFrame(rows))
display(
    pd.DataFrame(
        [
            {"prior": n, "parameter": k, "distribution": d.describe(), "how": p.how[k]}
            for n, p in priors.items()
            for k, d in p.dists.items()
        ]
    )
)


# %% [markdown]
# ## 2 · Type II against Wood's curves, calibrated and generic priors
#
# Each S is solved by `reconstruct` (the `speed` command's path) with the prior; the generic
# priors are issue 18's (uniform e, μ and f_p over the ranges of the parameters cell: e 0–0.6,
# μ 0–2, f_p 0.45–0.75 by default; the ranges used are printed below).


# %%
def case_kw(name):
    v, p = vehicle_preset(name), pedestrian_preset(pedestrian)
    return {
        "vehicle_mass": v.get("mass_kg"),
        "pedestrian_mass": p.get("mass_kg"),
        "impact_angle": math.radians(v.get("impact_angle_deg")),
        "launch_height": p.get("cg_height_m"),
        "vehicle_decel": 1.0,
        "contact_decel": 0.0,
        "bonnet_edge_height": v.get("ble_height_m"),
    }


def type_two(vehicle_name, dists, throws=S):
    out = []
    kw = dict(case_kw(vehicle_name))
    frac = dists.get("impulse_ratio_fraction")
    rest = {k: d for k, d in dists.items() if k != "impulse_ratio_fraction"}
    rest.setdefault("impulse_ratio", 0.0)
    for s in throws:
        with np.errstate(all="ignore"):
            r = reconstruct(
                float(s), **kw, **rest, impulse_ratio_fraction=frac, samples=samples, seed=seed
            )
        out.append([r.percentiles[5], r.percentiles[50], r.percentiles[95], r.projection.kind])
    return pd.DataFrame(out, columns=["p05", "p50", "p95", "projection"], index=throws)


generic = {
    "restitution": uniform(*generic_restitution),
    "impulse_ratio": uniform(*generic_impulse_ratio),
    "ground_drag": uniform(*generic_ground_drag),
}
display(
    Markdown(
        f"Throws S = {S.min():g}–{S.max():g} m ({len(S)}); wrap vehicle {vehicle_wrap}, forward "
        f"vehicle {vehicle_forward}, pedestrian {pedestrian}; generic priors e "
        f"{generic_restitution[0]:g}–{generic_restitution[1]:g}, μ "
        f"{generic_impulse_ratio[0]:g}–{generic_impulse_ratio[1]:g}, f_p "
        f"{generic_ground_drag[0]:g}–{generic_ground_drag[1]:g}; {samples} samples per S."
    )
)
tt = {
    "Type II, calibrated-wrap": type_two(vehicle_wrap, priors["calibrated-wrap"].dists),
    "Type II, generic priors": type_two(vehicle_wrap, generic),
    "Type II, calibrated-forward": type_two(vehicle_forward, priors["calibrated-forward"].dists),
    "Type II, calibrated-wrap on the SUV": type_two("SUV", priors["calibrated-wrap"].dists),
    "Type II, wrap prior on the forward vehicle": type_two(
        vehicle_forward,
        {k: d for k, d in priors["calibrated-wrap"].dists.items() if k != "impulse_ratio_fraction"},
    ),
}
assert (tt["Type II, calibrated-wrap"].projection == "wrap").all()
assert (tt["Type II, calibrated-forward"].projection == "forward").all()
wood = {
    m: {p: wood_speed(S, m, p) * KMH for p in ("0.1", "mean", "99.9")}
    for m in ("wrap", "forward_projection")
}

# %% [markdown]
# ## 3 · Type I relations and the open multibody model
#
# Searle bounds the pedestrian's **projection** speed; in a wrap V_p < v_c, so Searle's minimum
# is a conservative lower bound on the impact speed, while in a forward projection it is not.
# Searle is shown at the box ends of f_p (Wood's retardation mean ± 3 sd, 0.258–0.864) and
# h = the pedestrian's cg height (printed below). Toor–Araszewski (Eq 8) is a
# forward-projection relation. The open multibody model's runs are its own (MuJoCo, not
# validated against real accidents).

# %%
h = pedestrian_preset(pedestrian).get("cg_height_m")
fp_lo, fp_hi = priors["calibrated-wrap"].dists["ground_drag"].box("ground_drag")
searle_min = searle_speed_limits(S, fp_lo, 9.81, h)[0] * KMH
searle_max = searle_speed_limits(S, fp_hi, 9.81, 0.0)[1] * KMH
display(Markdown(f"Searle: f_p {fp_lo:.3f}–{fp_hi:.3f}, h = {h:g} m ({pedestrian}'s cg height)."))
toor = toor_araszewski_speed(S) * KMH
runs = pd.read_csv(DATA / "generated" / "open_multibody.csv", comment="#")
runs = runs[runs.pedestrian == pedestrian]
runs = runs.assign(
    projection=np.where(runs.vehicle == "OneBox", "forward", "wrap"),
    wood_low=[
        float(wood_speed(s, "wrap" if v != "OneBox" else "forward_projection", "0.1")) * KMH
        if s > 1.9
        else np.nan
        for s, v in zip(runs.throw_distance_m, runs.vehicle, strict=True)
    ],
    wood_mean=[
        float(wood_speed(s, "wrap" if v != "OneBox" else "forward_projection", "mean")) * KMH
        for s, v in zip(runs.throw_distance_m, runs.vehicle, strict=True)
    ],
    wood_high=[
        float(wood_speed(s, "wrap" if v != "OneBox" else "forward_projection", "99.9")) * KMH
        for s, v in zip(runs.throw_distance_m, runs.vehicle, strict=True)
    ],
)

# %%
wr, fr = runs[runs.projection == "wrap"], runs[runs.projection == "forward"]
w, f = wood["wrap"], wood["forward_projection"]
s2, lo2, hi2 = second_hand_band
with plotting.style():
    fig, ax = plt.subplots(figsize=(8, 5.2))
    plotting.throw_speed_panel(
        ax,
        S,
        {
            "low": w["0.1"],
            "mean": w["mean"],
            "high": w["99.9"],
            "band_label": "Wood et al. 2005 wrap, 0.1–99.9 %",
            "mean_label": "Wood et al. 2005 wrap, mean (185 real cases)",
        },
        [
            (key, tt[key], colour, True)
            for key, colour in (
                ("Type II, calibrated-wrap", "C0"),
                ("Type II, generic priors", "C3"),
            )
        ],
        [(searle_min, ":", "C2", f"Searle minimum (projection speed, f_p {fp_lo:.3f})")],
        [
            (wr[wr.vehicle == v], mk, f"open multibody model (its own runs): {v}")
            for v, mk in zip(sorted(wr.vehicle.unique()), "os^v", strict=False)
        ],
        xlim=(0, 50),
        ylim=(0, 200),
        title=f"Wrap: {vehicle_wrap} vehicle, {pedestrian}\n"
        "(evidence: Wood, Simms & Walsh 2005 Table 1)",
    )
    ax.errorbar(
        [s2],
        [(lo2 + hi2) / 2],
        yerr=[[(hi2 - lo2) / 2]],
        fmt="none",
        ecolor="C1",
        capsize=6,
        lw=2,
        label="second-hand: 20 m ⇒ 40–60 km/h (unfallanalyse.hamburg)",
    )
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    data_wrap = pd.DataFrame(
        {
            "throw_m": S,
            "wood_wrap_p0_1_kmh": w["0.1"],
            "wood_wrap_mean_kmh": w["mean"],
            "wood_wrap_p99_9_kmh": w["99.9"],
            **{
                f"calibrated_{c}_kmh": tt["Type II, calibrated-wrap"][c].to_numpy()
                for c in ("p05", "p50", "p95")
            },
            **{
                f"generic_{c}_kmh": tt["Type II, generic priors"][c].to_numpy()
                for c in ("p05", "p50", "p95")
            },
            "searle_min_kmh": searle_min,
            "source": "Wood, Simms & Walsh (2005) Table 1; pedthrow Type II",
        }
    )
    png = plotting.save_figure(fig, "ext_real_world_wrap", data_wrap, out_dir)
    display(saved_figure(fig, png))

# %%
with plotting.style():
    fig, ax = plt.subplots(figsize=(8, 5.2))
    plotting.throw_speed_panel(
        ax,
        S,
        {
            "low": f["0.1"],
            "mean": f["mean"],
            "high": f["99.9"],
            "band_label": "Wood et al. 2005 forward, 0.1–99.9 %",
            "mean_label": "Wood et al. 2005 forward, mean (21 real cases)",
        },
        [
            (key, tt[key], colour, False)
            for key, colour in (
                ("Type II, calibrated-forward", "C0"),
                ("Type II, wrap prior on the forward vehicle", "C5"),
            )
        ],
        [
            (toor, "--", "C1", "Toor & Araszewski (2003) Eq 8 (as in Brach 2016)"),
            (searle_min, ":", "C2", "Searle minimum (projection speed; not a bound here)"),
        ],
        [(fr, "o", "open multibody model (its own runs): OneBox")],
        xlim=(0, 50),
        ylim=(0, 160),
        title=f"Forward projection: {vehicle_forward}, {pedestrian}\n"
        "(evidence: Wood et al. 2005; Toor & Araszewski 2003)",
    )
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    data_fwd = pd.DataFrame(
        {
            "throw_m": S,
            "wood_forward_p0_1_kmh": f["0.1"],
            "wood_forward_mean_kmh": f["mean"],
            "wood_forward_p99_9_kmh": f["99.9"],
            **{
                f"calibrated_{c}_kmh": tt["Type II, calibrated-forward"][c].to_numpy()
                for c in ("p05", "p50", "p95")
            },
            **{
                f"wrap_prior_{c}_kmh": tt["Type II, wrap prior on the forward vehicle"][
                    c
                ].to_numpy()
                for c in ("p05", "p50", "p95")
            },
            "toor_araszewski_kmh": toor,
            "source": "Wood, Simms & Walsh (2005) Table 1; Toor & Araszewski (2003) via Brach "
            "(2016) Eq 8; pedthrow Type II",
        }
    )
    png = plotting.save_figure(fig, "ext_real_world_forward", data_fwd, out_dir)
    display(saved_figure(fig, png))

# %% [markdown]
# ## 4 · How often each band contains the real-world mean, and how far the median lies from it
#
# Over the throws S of the parameters cell (printed in section 2). For a relation with no band
# (Toor–Araszewski, Searle) only the deviation is shown. The open model's runs have no band of
# their own: for them the column gives the share of runs whose speed lies inside Wood's
# 0.1–99.9 % band at the run's throw, and the deviation is from Wood's mean there.


# %%
def row(label, evidence, band_lo, band_hi, median, mean, independent):
    inside = None if band_lo is None else float(np.mean((band_lo <= mean) & (mean <= band_hi)))
    dev = 100 * (np.asarray(median) / mean - 1)
    return {
        "model": label,
        "against": evidence,
        "band contains the mean (share)": None if inside is None else round(inside, 2),
        "median − mean, % (median over S)": round(float(np.median(dev)), 1),
        "largest |median − mean|, %": round(float(np.max(np.abs(dev))), 1),
        "evidence used to calibrate it?": independent,
    }


wm, fm = wood["wrap"]["mean"], wood["forward_projection"]["mean"]
c, g_, cf, suv, wf = (tt[k] for k in tt)

table = pd.DataFrame(
    [
        row(
            "Type II, calibrated-wrap",
            "Wood wrap mean",
            c.p05,
            c.p95,
            c.p50,
            wm,
            cal.calibrated_on("calibrated-wrap", vehicle_wrap, pedestrian),
        ),
        row("Type II, generic priors", "Wood wrap mean", g_.p05, g_.p95, g_.p50, wm, "no"),
        row(
            "Type II, calibrated-wrap on the SUV",
            "Wood wrap mean",
            suv.p05,
            suv.p95,
            suv.p50,
            wm,
            "no (prior transferred to γ = 76.6° through k = μ/μ_c)",
        ),
        row(
            "Type II, calibrated-forward",
            "Wood forward mean",
            cf.p05,
            cf.p95,
            cf.p50,
            fm,
            cal.calibrated_on("calibrated-forward", vehicle_forward, pedestrian),
        ),
        row(
            "Type II, wrap prior on the forward vehicle",
            "Wood forward mean",
            wf.p05,
            wf.p95,
            wf.p50,
            fm,
            "no (other cases, same paper)",
        ),
        row(
            "Type II, calibrated-forward",
            "Toor–Araszewski Eq 8",
            cf.p05,
            cf.p95,
            cf.p50,
            toor,
            "no (different authors, staged tests)",
        ),
        row("Toor–Araszewski Eq 8", "Wood forward mean", None, None, toor, fm, "no"),
        row(
            "Searle minimum (projection speed)", "Wood wrap mean", None, None, searle_min, wm, "no"
        ),
        row("Wood forward mean", "Wood wrap mean", None, None, fm, wm, "—"),
    ]
)
mb = runs.assign(
    inside=(runs.wood_low <= runs.speed_kmh) & (runs.speed_kmh <= runs.wood_high),
    dev=100 * (runs.speed_kmh / runs.wood_mean - 1),
)
for proj, grp in mb.groupby("projection"):
    table.loc[len(table)] = {
        "model": f"open multibody model ({proj} runs, n = {len(grp)})",
        "against": f"Wood {proj} band at the run's throw",
        "band contains the mean (share)": round(float(grp.inside.mean()), 2),
        "median − mean, % (median over S)": round(float(grp.dev.median()), 1),
        "largest |median − mean|, %": round(float(grp.dev.abs().max()), 1),
        "evidence used to calibrate it?": "no (share of runs whose speed lies in Wood's "
        "0.1–99.9 band)",
    }
table.to_csv(out_dir / "ext_real_world_table.csv", index=False, lineterminator="\n")
display(table)

# %% [markdown]
# ## 5 · Out of sample, said plainly
#
# * **Held-out S (27.5–40 m)**: same source as the fit, a check of the extrapolation only.
# * **Calibrated-wrap on the SUV**: the prior transferred to another bonnet angle through
#   k = μ/μ_c, against the same wrap curve: a check of the transfer, not independent evidence.
# * **Wrap prior on the forward vehicle**: the wrap prior's e and f_p (μ_c = 0 at a vertical
#   front) against Wood's forward curve, 21 other accidents of the same paper: not fitted, not
#   fully independent.
# * **Toor–Araszewski Eq 8**: a different authors' relation from staged forward-projection tests
#   (as quoted by Brach 2016; the original data were not available): independent of Wood.
# * **20 m ⇒ 40–60 km/h**: second-hand (a practitioner's web page reading an unnamed table; fully
#   braked pontoon-shaped car), independence unknown.

# %%
s2, lo2, hi2 = second_hand_band
with np.errstate(all="ignore"):
    r20 = reconstruct(
        float(s2),
        **case_kw(vehicle_wrap),
        restitution=priors["calibrated-wrap"].dists["restitution"],
        impulse_ratio=0.0,
        impulse_ratio_fraction=priors["calibrated-wrap"].dists["impulse_ratio_fraction"],
        ground_drag=priors["calibrated-wrap"].dists["ground_drag"],
        samples=samples,
        seed=seed,
    )
sp = r20.speed_kmh[r20.valid]
share = float(np.mean((sp >= lo2) & (sp <= hi2)))
hold = fit_table[fit_table.part == "holdout"]
display(
    Markdown(
        f"Calibrated-wrap at {s2:g} m: median **{r20.percentiles[50]:.1f} km/h**, "
        f"5–95 % {r20.percentiles[5]:.1f}–{r20.percentiles[95]:.1f} km/h; **{100 * share:.0f} %** "
        f"of its samples lie in the second-hand {lo2:g}–{hi2:g} km/h band.  \n"
        f"Held-out S: largest |median − Wood mean| "
        + ", ".join(f"{n} {100 * hold[hold.prior == n].rel_mean.abs().max():.1f} %" for n in priors)
        + f".  \nCalibrated-forward against Toor–Araszewski over {S[0]:g}–{S[-1]:g} m: "
        "median deviation "
        f"{float(np.median(100 * (cf.p50 / toor - 1))):.1f} %."
    )
)

# %%
with plotting.style():
    fig, ax = plt.subplots(figsize=(7.5, 4))
    for name, color in (("calibrated-wrap", "C0"), ("calibrated-forward", "C1")):
        t = fit_table[fit_table.prior == name]
        ax.plot(
            t.throw_m,
            100 * t.rel_mean,
            "-o",
            color=color,
            ms=3,
            label=f"{name}: median vs Wood mean",
        )
        ax.plot(t.throw_m, 100 * t["rel_0.1"], ":", color=color, label=f"{name}: p0.1 vs Wood 0.1")
        ax.plot(
            t.throw_m, 100 * t["rel_99.9"], "--", color=color, label=f"{name}: p99.9 vs Wood 99.9"
        )
    fitted_s = fit_table.throw_m[fit_table.part == "fit"]
    held_s = fit_table.throw_m[fit_table.part == "holdout"]
    ax.axvspan(  # from midway between the last fitted and first held-out S to the last held out
        (fitted_s.max() + held_s.min()) / 2,
        held_s.max(),
        facecolor="0.92",
        edgecolor="0.6",
        lw=0.6,
        label="held out (same source)",
    )
    ax.axhline(0, color="k", lw=0.8)
    ax.set(
        xlabel="throw distance S, m",
        ylabel="(model − Wood) / Wood, %",
        title="Calibration residuals (evidence: Wood, Simms & Walsh 2005 Table 1)",
    )
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    png = plotting.save_figure(fig, "ext_real_world_residuals", fit_table, out_dir)
    display(saved_figure(fig, png))

# %% [markdown]
# ## 6 · Checks (issue 18's target) and what the point-mass model cannot say
#
# The checks assert: with the calibrated wrap prior the median lies within 15 % of Wood's mean
# at the throws of `done_when_m` (10, 20 and 30 m by default; the table shows those used), and
# the 5–95 % band is narrower than with the generic priors (asserted with the notebook's
# default parameters, shown otherwise). The calibrated medians here come from 20 000 samples
# per throw (`check_with_reconstruct`), more than `samples`, so at a throw of section 5 they
# may differ from its median in the last digit.

# %%
chk = cal.check_with_reconstruct(
    priors["calibrated-wrap"].dists, vehicle_wrap, pedestrian, done_when_m, samples=20000, seed=seed
)
wood_dw = wood_speed(np.asarray(done_when_m), "wrap", "mean") * KMH
# the generic band at the target's throws (each S is its own seeded run: at an S of throws_m
# it is the band of section 2)
gen_dw = type_two(vehicle_wrap, generic, np.asarray(done_when_m, dtype=float))
within = np.abs(chk[:, 1] / wood_dw - 1) < 0.15
narrower = chk[:, 2] - chk[:, 0] < (gen_dw.p95 - gen_dw.p05).to_numpy()
checks = pd.DataFrame(
    {
        "throw_m": done_when_m,
        "wood_mean_kmh": wood_dw.round(1),
        "median_kmh": chk[:, 1].round(1),
        "rel_dev_pct": (100 * (chk[:, 1] / wood_dw - 1)).round(1),
        "band_kmh": [f"{a:.1f}–{b:.1f}" for a, b in chk[:, [0, 2]]],
        "generic_band_kmh": [f"{a:.1f}–{b:.1f}" for a, b in gen_dw[["p05", "p95"]].to_numpy()],
        "median_within_15_pct": within,
        "band_narrower": narrower,
    }
)
display(checks)
if params.case_of("08_real_world", globals()).changed:  # other parameters: shown, not asserted
    display(
        Markdown(
            "**Not asserted**: the run's parameters are not the notebook's defaults, so issue "
            f"18's target is shown, not asserted: the median within 15 % of Wood's mean at "
            f"{int(within.sum())} of {len(within)} throws, the band narrower at "
            f"{int(narrower.sum())} of {len(narrower)}."
        )
    )
else:
    assert within.all(), "median not within 15 % of Wood's mean"
    assert narrower.all(), "band not narrower"

# %% [markdown]
# **What the point-mass model cannot say.** It has no body: the calibrated e and k are
# effective numbers that reproduce a population's throw–speed relation, not properties of this
# pedestrian or this bonnet; they say nothing about head or leg injuries, secondary impacts,
# rotation, or carry before launch. It cannot tell a wrap from a fender vault, roof vault or
# somersault (not covered); it cannot say how a particular vehicle shape moves the relation,
# because Wood et al. (2005) do not split by vehicle class and the calibration cases are the
# `average` and `OneBox` presets with a 50th-percentile male. The percentiles are the calibrated
# population's spread pushed through the model, not a confidence interval for one accident, and
# they inherit the secondary transcription of Table 1 (not yet checked against the paper).
