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
# # 07 · An open multibody model, analysed with Brach's method (extension, not the paper)
#
# **Paper section.** The paper's title is its method: impulse-momentum analysis of *multibody*
# vehicle-pedestrian simulations. Its multibody runs (MADYMO, Hamacher et al. 2012) are closed
# and, but for one case, unreachable, so notebooks 02 and 03 show empty panels. This notebook
# applies the same analysis to an **open** multibody model that anyone can run and change.
#
# **Question.** What do the paper's Figures 4–7 and its claims (e rises and f_pc falls with
# speed, the percentage loss falls, mean f_p, μ ≤ μ_c) look like for a multibody model whose
# every part is visible, and how much of the answer is the model's own choices?
#
# **Model.** `pedthrow.multibody`: a 14-body pedestrian (de Leva 1996 segments; four sizes:
# the paper's 50th male and 6-year-old, and the Hybrid III 5th female and 95th male's stature
# and mass) **struck side-on, in 3-D** (its left side facing the vehicle): a free pelvis and
# one passive hinge per degree of freedom, with ranges of motion from cited sources
# (`data/multibody/joints_3d.csv`: 38 CFR § 4.71/4.71a, the Merck Manual's table, a knee
# ligament-failure angle; each bound names its source or says `assumed`): flexion, lateral
# bending and axial rotation at the lumbar and thoracic spine and the neck, three hinges at
# hip and shoulder, flexion and lateral bending at the knee, flexion and inversion at the
# ankle. The vehicle front is four sprung, damped plates (bumper, leading edge, bonnet at the
# paper's angle, windscreen, the windscreen's contact also compliant) in MuJoCo 4.0.0,
# braking at its deceleration from first contact. The integration step is 0.2 ms, shortened
# at high speed so that the front travels at most a tenth of the thinnest limb's radius per
# step; its convergence is shown below. The earlier **planar** model (struck from behind, in
# the sagittal plane) is kept only as a labelled comparison. Separation is the end of the primary
# contact phase (the alternative, the last contact before landing, is shown beside it). Each
# run's momentum is accounted for, and the measures cadaver (PMHS) tests report are taken:
# head impact time, the wrap-around distance (WAD) of the head strike, head impact speed,
# head/T1/pelvis trajectories relative to the vehicle. Those and the throw distances are
# compared with published evidence **before** any claim (nothing is calibrated on it). Then
# `pedthrow.analysis.fit.fit_throw` finds e, μ = f_pc and f_p for each run from the launch
# state the simulation knows (cg height and position at separation); flagged runs are kept
# out of the claims.
#
# **What this is not.** Everything below is **the open model's**, not MADYMO's and not the
# paper's; it is an unvalidated ragdoll with guessed front parts (see *Honest limits* at the
# end and the README). Nothing here enters the checks against the paper: this notebook writes
# no `figures/checks/` table; its claims table is `figures/ext_open_claims.csv`.
#
# **Data.** `data/reference/pmhs_head_impact.csv` (published head strikes, SECONDARY),
# `data/reference/wood_simms_walsh_2005_table1.csv` (real-world throw, Wood et al. 2005),
# `data/generated/open_multibody.csv` (3-D run table, shared schema),
# `open_multibody_details.csv` (bookkeeping, alternative separation),
# `open_multibody_sensitivity.csv`, `open_frames_SUV_male50_40.csv`,
# `open_multibody_convergence.csv` (timestep convergence), `open_multibody_calibration.csv`
# (the stiffness scan) and `open_multibody_planar*.csv` (the planar comparison), all written
# by `make simulate`; this notebook does not simulate.
#
# **Produces.** `figures/ext_open_frames`, `ext_open_trajectories`,
# `ext_open_timestep_convergence`, `ext_open_grid`, `ext_open_head_strike`,
# `ext_open_throw_wood`, `ext_open_calibration`, `ext_open_planar_vs_3d`,
# `ext_open_fig4_energy_loss`,
# `ext_open_fig5_coefficients`, `ext_open_fig6_percent_loss`, `ext_open_fig7_percent_loss`,
# `ext_open_momentum`, `ext_open_sensitivity` (PNG, PDF, CSV), `ext_open_claims.csv` and
# `ext_open_excluded.csv` (the flagged runs kept out of the claims, with their reasons).
# Runs in about half a minute (the fits; it does not simulate).

# %% tags=["parameters"]
runs_csv: str = "data/generated/open_multibody.csv"  # run table written by make simulate
details_csv: str = "data/generated/open_multibody_details.csv"  # bookkeeping per run
sensitivity_csv: str = "data/generated/open_multibody_sensitivity.csv"  # SUV/male50/40 variants
frames_csv: str = "data/generated/open_frames_SUV_male50_40.csv"  # body positions of one run
convergence_csv: str = "data/generated/open_multibody_convergence.csv"  # timestep convergence
calibration_csv: str = "data/generated/open_multibody_calibration.csv"  # stiffness scan
planar_csv: str = "data/generated/open_multibody_planar.csv"  # planar comparison model's runs
planar_details_csv: str = "data/generated/open_multibody_planar_details.csv"  # its bookkeeping
pmhs_csv: str = "data/reference/pmhs_head_impact.csv"  # published head strikes (secondary)
wood_csv: str = "data/reference/wood_simms_walsh_2005_table1.csv"  # real-world throw bands
frame_times_s: list = [0.0, 0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0]  # frames drawn, s after release
madymo_triple: list = [9.4, 17.5, 12.4]  # SUV/male50/40 MADYMO launch m/s, deg, throw m (Table 1)
figures_dir: str = ""  # output folder for figures; empty means the project's figures/

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from pedthrow.model.formulas import toor_araszewski_distance
from pedthrow.multibody import analysis, validation
from pedthrow.multibody.calibration import adopted_scale
from pedthrow.multibody.fronts import front as open_front
from pedthrow.multibody.fronts import profile
from pedthrow.notebook.figure import saved_figure
from pedthrow.paths import ROOT
from pedthrow.present import plotting

out_dir = plotting.figures_dir(figures_dir)
runs = pd.read_csv(ROOT / runs_csv, comment="#")
details = pd.read_csv(ROOT / details_csv, comment="#")
sens = pd.read_csv(ROOT / sensitivity_csv, comment="#")
frames = pd.read_csv(ROOT / frames_csv, comment="#")
convergence = pd.read_csv(ROOT / convergence_csv, comment="#")
calibration = pd.read_csv(ROOT / calibration_csv, comment="#")
planar = pd.read_csv(ROOT / planar_csv, comment="#")
planar_details = pd.read_csv(ROOT / planar_details_csv, comment="#")
runs["front"] = details["front"]
FRONTS = list(dict.fromkeys(details["front"]))
PEDS = list(dict.fromkeys(details["pedestrian"]))
MARKERS, LINES = "os^D", ("-", ":", "--", "-.")  # one per pedestrian
POINTS = ("head_cg", "T1", "pelvis")  # trajectory rows of the frames table
assert (details.model == "3d").all() and (planar_details.model == "planar").all()
steps = runs.timestep_s.value_counts().sort_index(ascending=False)
display(
    Markdown(
        f"**{len(runs)} open-model runs, 3-D, struck on the left** ({len(FRONTS)} fronts × "
        f"{len(PEDS)} pedestrians × {runs.speed_kmh.nunique()} speeds), "
        f"{runs.source_version.iloc[0]}; integration steps: "
        + ", ".join(f"{t:g} s ({n} runs)" for t, n in steps.items())
        + " (shorter at high speed for the child, or after a diverging run was re-run at half "
        "its step). The planar comparison grid has the same cases."
    )
)

# %% [markdown]
# ## One run: SUV, 50th male, 40 km/h
#
# The stick figure is drawn from the body positions MuJoCo computed (no OpenGL): each capsule
# as a thick line, the head as a circle, the four front plates in grey. Time runs from the
# vehicle's release, 5 mm from the nearest body part.

# %%
one = details[details.run_id == "open-SUV-male50-40kmh"].iloc[0]
with plotting.style():
    fig, axes = plt.subplots(1, len(frame_times_s), figsize=(12, 2.9), sharey=True)
    for ax, t in zip(axes, frame_times_s, strict=True):
        f = frames[np.isclose(frames.t, t) & ~frames.geom.isin(POINTS)]
        x_mid = f[~f.geom.str.startswith("front")][["x0", "x1"]].to_numpy().mean()
        for g in f.itertuples():
            if g.geom.startswith("front"):
                ax.plot([g.x0, g.x1], [g.z0, g.z1], color="0.45", lw=3, solid_capstyle="butt")
            elif g.geom == "head":
                ax.add_patch(plt.Circle((g.x0, g.z0), g.r, color="C0"))
            else:
                ax.plot([g.x0, g.x1], [g.z0, g.z1], color="C0", lw=4, solid_capstyle="round")
        ax.axhline(0, color="k", lw=0.8)
        ax.set_xlim(x_mid - 1.0, x_mid + 1.0)
        ax.set_ylim(-0.05, 2.0)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.2f} s", fontsize=9)
        ax.set_xticks([])
        ax.grid(False)
    axes[0].set_ylabel("height (m)")
    fig.suptitle(
        "Open multibody model (MuJoCo), SUV / 50th male / 40 km/h: frames from body positions",
        fontsize=10,
        y=0.93,
    )
    fig.subplots_adjust(wspace=0.08)
    png = plotting.save_figure(fig, "ext_open_frames", frames, out_dir)
    display(saved_figure(fig, png))
display(
    Markdown(
        f"Primary separation at {one.separation_time:.3f} s: launch "
        f"{one.launch_speed:.2f} m/s at {one.launch_angle_deg:.1f}°, throw "
        f"{one.throw_distance:.2f} m. The last contact before landing is at "
        f"{one.alt_separation_time:.3f} s ({one.alt_launch_speed:.2f} m/s at "
        f"{one.alt_launch_angle_deg:.1f}°): "
        + (
            "the two definitions coincide in this run."
            if one.alt_separation_time == one.separation_time
            else "the vehicle touches the body again after a gap in contact (flags: "
            f"`{one['flags']}`), so the two definitions differ."
        )
    )
)

# %% [markdown]
# **Sanity check, not a validation.** The one published MADYMO case is SUV / 50th male /
# 40 km/h (Table 1). The open front's parts are guessed and tunable, so agreement there would
# prove nothing; the check only asks that the open model lands in a wide band around it (±30 %
# in launch speed and throw distance, ±15° in launch angle), as `tests/multibody/test_multibody.py`
# does.

# %%
v_t, th_t, s_t = madymo_triple
sanity = pd.DataFrame(
    {
        "quantity": ["launch speed (m/s)", "launch angle (deg)", "throw distance (m)"],
        "MADYMO (Table 1)": [v_t, th_t, s_t],
        "open model": [one.launch_speed, one.launch_angle_deg, one.throw_distance],
        "band": ["±30 %", "±15°", "±30 %"],
    }
)
sanity["within band"] = [
    abs(one.launch_speed / v_t - 1) <= 0.30,
    abs(one.launch_angle_deg - th_t) <= 15,
    abs(one.throw_distance / s_t - 1) <= 0.30,
]
assert sanity["within band"].all(), "the open model left the sanity band (see the test)"
sanity.round(2)

# %% [markdown]
# ## Trajectories relative to the vehicle (what cadaver tests report)
#
# PMHS tests report the head, T1 and pelvis paths in the vehicle's frame. Here they are for
# the same run (the frames table keeps them every 2 ms for the first 0.5 s): x is measured
# forward from the bonnet leading edge, z up from the ground (the 3-D body seen from the
# side); the front's undeformed profile in grey; a cross marks the head strike (the first
# head-front contact), where there is one.

# %%
prof = profile(open_front("SUV"))
pts = frames[frames.geom.isin(POINTS) & (frames.t <= 0.5)]
with plotting.style():
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ax.plot(prof[:, 0], prof[:, 1], color="0.45", lw=3, label="SUV front (undeformed)")
    for k, name in enumerate(POINTS):
        p = pts[pts.geom == name]
        ax.plot(p.x0_vehicle, p.z0, color=f"C{k}", label=name.replace("_cg", " cg"))
    if np.isfinite(one.head_impact_time):  # the head may not strike the front before landing
        hit_t = one.separation_time - one.contact_time + one.head_impact_time
        head_pts = pts[pts.geom == "head_cg"]
        hit = head_pts.iloc[(head_pts.t - hit_t).abs().argmin()]
        ax.plot(hit.x0_vehicle, hit.z0, "kx", ms=9, mew=2, label="head strike")
    ax.set_xlabel("x in the vehicle frame (m, forward of the bonnet leading edge)")
    ax.set_ylabel("height (m)")
    ax.set_aspect("equal")
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title("Open model, SUV / 50th male / 40 km/h: first 0.5 s", fontsize=9)
    png = plotting.save_figure(fig, "ext_open_trajectories", pts, out_dir)
    display(saved_figure(fig, png))
display(
    Markdown(
        f"Head strike {1e3 * one.head_impact_time:.0f} ms after first contact, on the "
        f"{one.head_impact_part}, at WAD {one.head_wad:.2f} m, "
        f"{one.head_impact_speed:.1f} m/s relative to the vehicle."
        if np.isfinite(one.head_impact_time)
        else "In this run the head does not strike the SUV's front before the body lands "
        "(the 3-D adult is pushed off the high, blunt front with little wrap), so there is no "
        "head impact time or WAD to report."
    )
)

# %% [markdown]
# ## Timestep convergence
#
# A fast front must not pass through a limb between two steps, and the measures must not
# depend on the step. The run uses 0.2 ms, shortened so that the vehicle moves at most a tenth
# of the thinnest limb capsule's radius per step (`pedthrow.multibody.run.step_for_speed`);
# a run whose accelerations diverge is re-run at half its step. `make simulate` runs the
# sedan / 50th male / 40 km/h case (the one nearest the cadaver tests) at four steps
# (`pedthrow.multibody.convergence.timestep_convergence`); below, each headline measure and
# its difference from the finest step. This is the open model's numerical check, not a
# validation.

# %%
conv_cols = [
    ("launch_speed_m_per_s", "launch speed (m/s)", 1),
    ("launch_angle_deg", "launch angle (deg)", 1),
    ("head_impact_time_s", "head impact time (ms)", 1e3),
    ("head_wad_m", "head WAD (mm)", 1e3),
    ("throw_distance_m", "throw distance (m)", 1),
]
with plotting.style():
    fig, axes = plt.subplots(1, len(conv_cols), figsize=(13, 2.8))
    for ax, (col, label, unit) in zip(axes, conv_cols, strict=True):
        ax.plot(1e3 * convergence.timestep_s, unit * convergence[col], "o-", color="C0")
        ax.set_xscale("log")
        ax.set_xticks(
            1e3 * convergence.timestep_s, [f"{1e3 * t:g}" for t in convergence.timestep_s]
        )
        ax.minorticks_off()
        ax.set_xlabel("timestep (ms)")
        ax.set_title(label, fontsize=9)
    fig.suptitle(
        f"Open model (3-D), {convergence.case.iloc[0]}: measures against the timestep",
        fontsize=10,
        y=1.04,
    )
    png = plotting.save_figure(fig, "ext_open_timestep_convergence", convergence, out_dir)
    display(saved_figure(fig, png))
default_step = convergence[np.isclose(convergence.timestep_s, 2e-4)].iloc[0]
display(
    Markdown(
        "At the default 0.2 ms step the measures differ from the finest step's "
        f"({1e3 * convergence.timestep_s.iloc[-1]:g} ms) by "
        f"{default_step.launch_speed_m_per_s_minus_finest:+.3f} m/s (launch speed), "
        f"{default_step.launch_angle_deg_minus_finest:+.2f}° (launch angle), "
        f"{1e3 * default_step.head_impact_time_s_minus_finest:+.1f} ms (head impact time), "
        f"{1e3 * default_step.head_wad_m_minus_finest:+.1f} mm (head WAD) and "
        f"{default_step.throw_distance_m_minus_finest:+.2f} m (throw distance)."
    )
)
convergence.drop(columns="case").round(4)

# %% [markdown]
# ## The grid
#
# Launch speed, launch angle (primary separation) and throw distance of every run, with the
# Toor–Araszewski forward-projection formula (Eq 8) for reference. Open symbols: the launch
# angle under the alternative separation (last contact before landing).

# %%
speeds = np.linspace(runs.speed_kmh.min(), runs.speed_kmh.max(), 50)
with plotting.style():
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    for i, fr in enumerate(FRONTS):
        for j, ped in enumerate(PEDS):
            r = runs[(runs.front == fr) & (runs.pedestrian == ped)].sort_values("speed_kmh")
            d = details.loc[r.index]
            style = dict(color=f"C{i}", marker=MARKERS[j], ls=LINES[j], label=f"{fr} / {ped}")
            axes[0].plot(r.speed_kmh, r.launch_speed_m_per_s, **style)
            axes[1].plot(r.speed_kmh, r.launch_angle_deg, **style)
            axes[1].plot(
                r.speed_kmh,
                d.alt_launch_angle_deg,
                color=f"C{i}",
                marker=MARKERS[j],
                ls="none",
                mfc="none",
                alpha=0.6,
            )
            axes[2].plot(r.speed_kmh, r.throw_distance_m, **style)
    axes[2].plot(speeds, toor_araszewski_distance(speeds / 3.6), "k--", label="Toor–Araszewski")
    labels = ["launch speed (m/s)", "launch angle (deg)", "throw distance (m)"]
    for ax, lab in zip(axes, labels, strict=True):
        ax.set_xlabel("vehicle speed (km/h)")
        ax.set_ylabel(lab)
    axes[2].legend(fontsize=7, ncol=1)
    fig.suptitle("Open multibody model (MuJoCo): not MADYMO, not validated", fontsize=10)
    png = plotting.save_figure(
        fig, "ext_open_grid", runs.merge(details[["run_id", "alt_launch_angle_deg"]]), out_dir
    )
    display(saved_figure(fig, png))

# %% [markdown]
# ## Validation against published evidence, before any claim
#
# **What was compared with what.** Nothing of the open model was calibrated on any of the
# evidence below: every front value is the `assumed` one of `data/multibody/fronts.csv` and
# every joint range the cited one of `joints_3d.csv`, so every comparison here is **out of
# sample**. (A calibration of the front's stiffness on the cadaver head strikes was attempted
# and is shown after this section: no factor brought the head strike into the published
# range, so none was adopted.) Two kinds of evidence are used, each with its caveats:
#
# * **Head strikes of cadaver tests** (`data/reference/pmhs_head_impact.csv`). The only
#   numbers the research found are **secondary** (third-party summaries, not verified against
#   the papers): Forman et al. (2015, IRCOBI IRC-15-49), 3 male PMHS struck **side-on** in
#   mid-gait by a generic sedan buck at 40 km/h, head contact 135–141 ms after leg contact,
#   head WAD 2175–2200 mm; and an NHTSA pilot (2004, third-hand) at about 125 ms, speed and
#   vehicle unstated (a dotted line, not a corridor). The 3-D open model is struck side-on
#   as the cadavers were, but it **stands** (they were in mid-gait) and its fronts are not the
#   buck; the comparable runs are the sedan-like fronts (`low-sedan`, `average`) with the
#   adult males (filled symbols).
# * **Real-world throw distances**: Wood, Simms & Walsh (2005, Table 1): impact speed against
#   throw distance for 185 real wrap and 21 forward-projection accidents, with the 0.1 and
#   99.9 percentile edges (transcribed from a secondary source). Each run is placed at its
#   throw distance and compared with the band of its projection type.

# %%
pmhs = validation.read_reference(ROOT / pmhs_csv)
wood = validation.read_reference(ROOT / wood_csv)
head_cmp = validation.head_strike_comparison(details, pmhs)
forman = pmhs[pmhs.source_id.str.startswith("Forman")].iloc[0]
nhtsa = pmhs[pmhs.source_id.str.startswith("NHTSA")].iloc[0]
hc = head_cmp[head_cmp.source_id == forman.source_id]
with plotting.style():
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.add_patch(
        plt.Rectangle(
            (1e3 * forman.head_wad_min_m, 1e3 * forman.head_impact_time_min_s),
            1e3 * (forman.head_wad_max_m - forman.head_wad_min_m),
            1e3 * (forman.head_impact_time_max_s - forman.head_impact_time_min_s),
            color="k",
            alpha=0.25,
            label="Forman et al. 2015, 3 PMHS, sedan buck, 40 km/h, side-on (SECONDARY)",
        )
    )
    ax.axhline(
        1e3 * nhtsa.head_impact_time_min_s,
        color="k",
        ls=":",
        lw=1,
        label="NHTSA 2004 pilot, ~125 ms (third-hand; speed unknown)",
    )
    for i, fr in enumerate(FRONTS):
        for j, ped in enumerate(PEDS):
            r = hc[(hc.front == fr) & (hc.pedestrian == ped)]
            if r.empty:
                continue
            ax.plot(
                1e3 * r.head_wad,
                1e3 * r.head_impact_time,
                MARKERS[j],
                color=f"C{i}",
                mfc=f"C{i}" if r.comparable.iloc[0] else "white",
                ms=8,
                label=f"{fr} / {ped}",
            )
    off = hc[hc.comparable & ~hc.inside]
    ax.plot(1e3 * off.head_wad, 1e3 * off.head_impact_time, "kx", ms=11, label="outside")
    ax.set_xlabel("head wrap-around distance WAD (mm)")
    ax.set_ylabel("head impact time after first contact (ms)")
    ax.set_title(
        "Open model (3-D) at 40 km/h (filled: sedan-like front, adult male; × = comparable "
        "run outside the range)",
        fontsize=9,
    )
    ax.legend(fontsize=6.5, ncol=2, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    png = plotting.save_figure(fig, "ext_open_head_strike", head_cmp, out_dir)
    display(saved_figure(fig, png))
comparable = hc[hc.comparable]
display(
    Markdown(
        f"**Head strike, Forman et al. 2015 (secondary):** of the {len(comparable)} comparable "
        f"open-model runs at 40 km/h, {int(comparable.time_inside.sum())} fall inside the "
        f"head impact time range and {int(comparable.wad_inside.sum())} inside the WAD range; "
        f"their head impact times are {1e3 * comparable.head_impact_time.min():.0f}–"
        f"{1e3 * comparable.head_impact_time.max():.0f} ms (published 135–141 ms) and WADs "
        f"{1e3 * comparable.head_wad.min():.0f}–{1e3 * comparable.head_wad.max():.0f} mm "
        "(published 2175–2200 mm). Over every front and pedestrian at 40 km/h, "
        f"{int(hc.inside.sum())} of {len(hc)} runs are inside both."
    )
)
hc[
    [
        "front",
        "pedestrian",
        "comparable",
        "head_impact_time",
        "time_outside_by_s",
        "head_wad",
        "wad_outside_by_m",
        "inside",
    ]
].round(3)

# %%
throw_cmp = validation.throw_comparison(runs, wood)
s_grid = np.linspace(0.5, max(30.0, throw_cmp.throw_distance_m.max() * 1.05), 200)
with plotting.style():
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), sharey=True)
    for ax, kind, title in (
        (axes[0], "wrap", "wrap (Wood et al. 2005: 185 real accidents)"),
        (axes[1], "forward_projection", "forward projection (21 real accidents)"),
    ):
        band = validation.wood_speed_band(s_grid, kind, wood)
        ax.fill_between(
            s_grid, 3.6 * band["low"], 3.6 * band["high"], color="0.85", label="0.1–99.9 percentile"
        )
        ax.plot(s_grid, 3.6 * band["mean"], "k--", lw=1, label="mean")
        sub = throw_cmp[throw_cmp.projection == kind]
        for i, fr in enumerate(FRONTS):
            for j, ped in enumerate(PEDS):
                r = sub[(sub.front == fr) & (sub.pedestrian == ped)]
                if r.empty:
                    continue
                ax.plot(
                    r.throw_distance_m,
                    r.speed_kmh,
                    MARKERS[j],
                    color=f"C{i}",
                    label=f"{fr} / {ped}",
                )
                out = r[~r.inside]
                ax.plot(out.throw_distance_m, out.speed_kmh, "kx", ms=10)
        ax.set_xlabel("throw distance (m)")
        ax.set_title(title, fontsize=9)
    axes[0].set_ylabel("impact speed (km/h)")
    axes[1].legend(
        *axes[0].get_legend_handles_labels(),
        fontsize=6.5,
        ncol=2,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
    )
    fig.suptitle(
        "Open model's throws against Wood, Simms & Walsh (2005) Table 1 (× = outside)", fontsize=10
    )
    png = plotting.save_figure(fig, "ext_open_throw_wood", throw_cmp, out_dir)
    display(saved_figure(fig, png))
by_kind = throw_cmp.groupby("projection").inside.agg(["sum", "count"])
display(
    Markdown(
        "**Throw against real accidents:** "
        + "; ".join(
            f"{k.replace('_', ' ')}: {int(v['sum'])} of {int(v['count'])} runs inside the band"
            for k, v in by_kind.iterrows()
        )
        + ". Outside: "
        + (", ".join(throw_cmp[~throw_cmp.inside].run_id.str.removeprefix("open-")) or "none")
        + "."
    )
)

# %%
late = comparable.time_outside_by_s > 0
display(
    Markdown(
        "**Where the model fails.** "
        + (
            f"{int(late.sum())} of the {len(comparable)} comparable runs strike the head "
            "**later** than the cadavers (by "
            f"{1e3 * comparable.time_outside_by_s[late].min():.0f}–"
            f"{1e3 * comparable.time_outside_by_s[late].max():.0f} ms), "
            if late.any()
            else ""
        )
        + f"{int((comparable.wad_outside_by_m < 0).sum())} lower on the front and "
        f"{int((comparable.wad_outside_by_m > 0).sum())} higher than the published WAD range "
        "(`tests/multibody/test_open_analysis.py` pins the verdicts). This comparison cannot "
        "say whether that is the standing posture (the cadavers were in mid-gait), the "
        "guessed fronts, the rigid body without flesh or the secondary numbers. The throw "
        "distances are tested against Wood et al.'s band, which is wide: inside it is a weak "
        "test passed, not a validation of the kinematics. No front parameter was tuned to move "
        "either, so these residuals are the model's as built."
    )
)

# %% [markdown]
# ## A calibration attempt, on one body of evidence
#
# **Calibration evidence**: the cadaver head impact time of Forman et al. (2015, secondary),
# 135–141 ms at 40 km/h. **Parameter**: one factor on every front part's stiffness and
# damping of the sedan-like front (`stiffness_scale`), scanned from ×0.25 to ×4 for sedan /
# 50th male / 40 km/h (`pedthrow.multibody.calibration.stiffness_scan`; `make simulate`
# writes the scan). **Validation evidence**, kept apart: the throw distances against Wood et
# al. (2005), above. A factor is adopted only if it brings the head impact time inside the
# published range.

# %%
scale = adopted_scale(calibration, forman.head_impact_time_min_s, forman.head_impact_time_max_s)
calibration["time_outside_by_s"] = validation.outside_by(
    calibration.head_impact_time_s, forman.head_impact_time_min_s, forman.head_impact_time_max_s
)
calibration["wad_outside_by_m"] = validation.outside_by(
    calibration.head_wad_m, forman.head_wad_min_m, forman.head_wad_max_m
)
with plotting.style():
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.4))
    for ax, col, lo, hi, lab in (
        (
            axes[0],
            "head_impact_time_s",
            forman.head_impact_time_min_s,
            forman.head_impact_time_max_s,
            "head impact time (ms)",
        ),
        (axes[1], "head_wad_m", forman.head_wad_min_m, forman.head_wad_max_m, "head WAD (mm)"),
    ):
        ax.axhspan(1e3 * lo, 1e3 * hi, color="k", alpha=0.2, label="Forman et al. 2015 (SECONDARY)")
        ax.plot(calibration.stiffness_scale, 1e3 * calibration[col], "o-", label="open model (3-D)")
        ax.set_xscale("log")
        ax.set_xticks(calibration.stiffness_scale, [f"{v:g}" for v in calibration.stiffness_scale])
        ax.minorticks_off()
        ax.set_xlabel("front stiffness and damping × (fronts.csv = 1)")
        ax.set_ylabel(lab)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"Calibration attempt, {calibration.case.iloc[0]}: the open model's", fontsize=10)
    png = plotting.save_figure(fig, "ext_open_calibration", calibration, out_dir)
    display(saved_figure(fig, png))
display(
    Markdown(
        f"**Adopted: ×{scale:g}.**"
        if np.isfinite(scale)
        else "**Nothing adopted: no factor brings the head strike into the published "
        f"range.** Over ×{calibration.stiffness_scale.min():g}–"
        f"×{calibration.stiffness_scale.max():g} the head impact time spans "
        f"{1e3 * calibration.head_impact_time_s.min():.0f}–"
        f"{1e3 * calibration.head_impact_time_s.max():.0f} ms (published 135–141 ms): the "
        "front's stiffness does not set when the head arrives; the body's wrap does "
        "(posture, joint ranges and springs, the bonnet's height against the pelvis). The "
        "model stays uncalibrated, every comparison above stays out of sample, and the "
        "residuals of this calibration evidence are those of the table below."
    )
)
calibration.round(4)

# %% [markdown]
# ## The planar model, as a comparison only
#
# The earlier planar model (struck from behind, in the sagittal plane, assumed joint ranges)
# is kept to show what the 3-D side-on body changes. Its runs are the same cases
# (`open_multibody_planar.csv`); nothing below enters the comparisons or the claims.

# %%
pl = planar_details.assign(case=planar_details.run_id.str.removeprefix("open-planar-"))
td = details.assign(case=details.run_id.str.removeprefix("open-")).merge(
    pl, on="case", suffixes=("", "_planar")
)
with plotting.style():
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for i, fr in enumerate(FRONTS):
        for j, ped in enumerate(PEDS):
            g = td[(td.front == fr) & (td.pedestrian == ped)]
            axes[0].plot(
                g.throw_distance_planar,
                g.throw_distance,
                MARKERS[j],
                color=f"C{i}",
                label=f"{fr} / {ped}",
            )
            axes[1].plot(
                1e3 * g.head_impact_time_planar,
                1e3 * g.head_impact_time,
                MARKERS[j],
                color=f"C{i}",
            )
    for ax, lab in ((axes[0], "throw distance (m)"), (axes[1], "head impact time (ms)")):
        lim = [min(ax.get_xlim()[0], ax.get_ylim()[0]), max(ax.get_xlim()[1], ax.get_ylim()[1])]
        ax.plot(lim, lim, "k:", lw=1)
        ax.set_xlabel(f"planar model: {lab}")
        ax.set_ylabel(f"3-D model: {lab}")
    axes[0].legend(fontsize=6.5, ncol=2)
    fig.suptitle("Open model: 3-D struck side-on against planar struck from behind", fontsize=10)
    png = plotting.save_figure(
        fig,
        "ext_open_planar_vs_3d",
        td[
            [
                "case",
                "throw_distance",
                "throw_distance_planar",
                "head_impact_time",
                "head_impact_time_planar",
                "head_wad",
                "head_wad_planar",
            ]
        ],
        out_dir,
    )
    display(saved_figure(fig, png))
ratio = td.throw_distance / td.throw_distance_planar
both_hit = td.head_impact_time.notna() & td.head_impact_time_planar.notna()
display(
    Markdown(
        f"3-D throw / planar throw: median {ratio.median():.2f} ({ratio.min():.2f}–"
        f"{ratio.max():.2f}). The head strikes the front in "
        f"{int(td.head_impact_time.notna().sum())} of {len(td)} 3-D runs and "
        f"{int(td.head_impact_time_planar.notna().sum())} planar "
        f"ones; where both do, the 3-D head arrives "
        f"{1e3 * (td.head_impact_time - td.head_impact_time_planar)[both_hit].median():+.0f} ms "
        "later (median)."
    )
)

# %% [markdown]
# ## Brach's analysis on the open model
#
# For every run, `fit_throw` finds e, μ = f_pc and f_p that make the point-mass model give the
# run's launch speed, angle and throw distance. The fixed inputs are what the simulation
# knows at the separation: the launch height h is the cg's height there and x_L the cg's
# horizontal travel from first contact to it (not the standing cg height and the vehicle's
# travel, which the fits used before and which part of the fitted values only compensated);
# masses and deceleration are the run's. The launch surface γ is the preset's
# `impact_angle_deg` of `data/vehicles.csv` (0° for the OneBox, as in the paper's Appendix
# B), the bonnet angle for the low sedan. A run the point-mass model cannot represent is
# named, with why. Flagged runs are fitted and shown here, but kept out of the claims.

# %%
fits = analysis.fit_runs(runs, details)
alt_fits = analysis.fit_runs(runs, details, separation="last_before_landing")
standing = analysis.fit_runs(runs, details, launch_state="standing")
n_fit = int((fits.status == "fitted").sum())
both = (fits.status == "fitted") & (standing.status == "fitted")
de = (fits.restitution - standing.restitution)[both].abs()
dmu = (fits.impulse_ratio - standing.impulse_ratio)[both].abs()
dfp = (fits.ground_drag - standing.ground_drag)[both].abs()
display(
    Markdown(
        f"**{n_fit} of {len(fits)} open-model runs fitted** (primary separation). With the "
        f"standing cg height and the vehicle's travel instead of the separation state, the "
        f"fitted e moves by up to {de.max():.2f}, μ by up to {dmu.max():.2f} and f_p by up to "
        f"{dfp.max():.2f} (median {de.median():.3f}, {dmu.median():.3f}, {dfp.median():.3f})."
    )
)
fits.drop(columns=["run_id", "separation", "launch_state"]).round(3)

# %% [markdown]
# ### The cases the point-mass model cannot represent, and why
#
# The point-mass model launches along the launch surface turned down by the friction angle:
# θ = γ − atan μ with μ ≥ 0. With the OneBox's γ = 0 it cannot launch upwards, yet the open
# OneBox launches the adult upwards (its angles below): the body rotates about the contact
# and its cg rises. The paper met the same limit with MADYMO's OneBox child (launch angles
# printed in its OneBox section, shown below), which it bracketed by fitting with γ = 0° and
# 10°. Where the best fit needs a contact that creates energy (μ beyond the energy limit), the
# run's launch speed is too high for its angle under this γ.

# %%
up = runs[(runs.front == "OneBox") & (runs.pedestrian == "male50")].launch_angle_deg
text = pd.read_csv(ROOT / "data/published/text_values.csv", comment="#")
madymo = text[text.case == "OneBox + child (MADYMO)"].set_index("quantity").printed
display(
    Markdown(
        f"Open OneBox / 50th male launch angles: {', '.join(f'{a:.1f}°' for a in up)} "
        f"at {', '.join(f'{v:g}' for v in runs.speed_kmh.unique())} km/h; MADYMO's OneBox "
        f"child (the paper): {float(madymo['launch_angle_min']):g}–"
        f"{float(madymo['launch_angle_max']):g}°."
    )
)
fits[fits.status != "fitted"][["front", "pedestrian", "speed_kmh", "status"]]

# %% [markdown]
# ### Figures 4–7 for the open model
#
# The paper's Figures 4–6 are for the average vehicle and Figure 7 for the compact car, each
# with MADYMO's 50th and 95th males. The open model has the paper's 50th male and 6-year-old,
# the Hybrid III 5th female and 95th male's sizes (not MADYMO's 95th male), and four fronts.
# Runs whose fit ended on a bound (e = 0 or 1) are drawn with open symbols: there the three
# targets are not matched exactly.


# %%
def by_speed(ax, frame, column, fronts, *, title=""):
    for fr in fronts:
        i = FRONTS.index(fr)  # one colour per front in every figure
        for j, ped in enumerate(PEDS):
            g = frame[(frame.front == fr) & (frame.pedestrian == ped)].sort_values("speed_kmh")
            g = g[g.status == "fitted"]
            if g.empty:
                continue
            ax.plot(
                g.speed_kmh,
                g[column],
                color=f"C{i}",
                ls=LINES[j],
                marker=MARKERS[j],
                label=f"{fr} / {ped}",
            )
            bound = g.active_bounds.fillna("") != ""
            ax.plot(g.speed_kmh[bound], g[column][bound], MARKERS[j], color=f"C{i}", mfc="white")
    ax.set_xlabel("vehicle speed (km/h)")
    ax.set_title(title, fontsize=9)


with plotting.style():
    fig4, ax = plt.subplots()
    by_speed(ax, fits, "ke_loss", FRONTS, title="Open model: impact energy loss (Fig 4's quantity)")
    ax.set_ylabel("impact energy loss (J)")
    ax.legend(fontsize=7, ncol=2)
    png = plotting.save_figure(fig4, "ext_open_fig4_energy_loss", fits, out_dir)
    display(saved_figure(fig4, png))

# %%
with plotting.style():
    fig5, (ax_e, ax_mu) = plt.subplots(1, 2, figsize=(11, 4))
    by_speed(ax_e, fits, "restitution", FRONTS, title="Open model: e (Fig 5's quantity)")
    by_speed(ax_mu, fits, "impulse_ratio", FRONTS, title="Open model: f_pc = μ (Fig 5's quantity)")
    ax_e.set_ylabel("coefficient of restitution e")
    ax_mu.set_ylabel("impulse ratio f_pc")
    fig5.legend(
        *ax_mu.get_legend_handles_labels(),
        loc="lower center",
        ncol=4,
        fontsize=8,
        bbox_to_anchor=(0.5, -0.1),
    )
    png = plotting.save_figure(fig5, "ext_open_fig5_coefficients", fits, out_dir)
    display(saved_figure(fig5, png))

# %%
with plotting.style():
    fig6, ax = plt.subplots()
    by_speed(
        ax,
        fits,
        "ke_loss_percent",
        ["average"],
        title="Open model, average front: percentage KE loss (Fig 6's quantity)",
    )
    ax.set_ylabel("percentage kinetic energy loss (%)")
    ax.legend(fontsize=8)
    png = plotting.save_figure(
        fig6, "ext_open_fig6_percent_loss", fits[fits.front == "average"], out_dir
    )
    display(saved_figure(fig6, png))

# %%
with plotting.style():
    fig7, ax = plt.subplots()
    by_speed(
        ax,
        fits,
        "ke_loss_percent",
        FRONTS,
        title="Open model, every front: percentage KE loss (Fig 7's quantity)",
    )
    ax.set_ylabel("percentage kinetic energy loss (%)")
    ax.legend(fontsize=7, ncol=2)
    png = plotting.save_figure(fig7, "ext_open_fig7_percent_loss", fits, out_dir)
    display(saved_figure(fig7, png))

# %% [markdown]
# ### The paper's claims, evaluated on the open model
#
# The paper found for its MADYMO fits: e rises and f_pc falls with speed, the percentage loss
# falls, μ ≤ μ_c in every fit, every match exact, f_p = 0.42 on average. Here each claim is
# tested per front on the open model's fits (a trend holds in a series when every step up in
# speed moves it the stated way), on **unflagged runs only**, under both separation
# definitions. The model is the open one, compared above with published evidence and not
# calibrated on it; where it failed that comparison, the claims below inherit the failure.
# This table is the open model's, saved as `figures/ext_open_claims.csv`, and is not part of
# the reproduction status. The flagged runs, and why each is out, are listed after it
# (`figures/ext_open_excluded.csv`).

# %%
claims = pd.concat([analysis.claims(fits), analysis.claims(alt_fits)], ignore_index=True)
claims.to_csv(out_dir / "ext_open_claims.csv", index=False, lineterminator="\n")
claims

# %%
excluded = analysis.excluded_runs(fits)
excluded.to_csv(out_dir / "ext_open_excluded.csv", index=False, lineterminator="\n")
n_clean = int(((fits.status == "fitted") & (fits["flags"].fillna("") == "")).sum())
display(
    Markdown(
        f"**{len(excluded)} of {len(fits)} runs are flagged and kept out of the claims**; "
        f"{n_clean} unflagged, fitted runs remain (primary separation). Flag counts: "
        + ", ".join(
            f"`{f}` {n}"
            for f, n in excluded["flags"].str.split(";").explode().value_counts().items()
        )
        + "."
    )
)
clean_ids = fits.run_id[(fits.status == "fitted") & (fits["flags"].fillna("") == "")]
clean_det = details.set_index("run_id").loc[clean_ids]
same = int((clean_det.alt_separation_time == clean_det.separation_time).sum())
display(
    Markdown(
        f"On {same} of the {len(clean_det)} unflagged, fitted runs the two separation "
        "definitions coincide (no contact after the primary phase), so there the claims "
        "cannot tell the definitions apart; they differ on the flagged runs, compared further "
        "below."
    )
)
excluded.drop(columns=["run_id"])

# %% [markdown]
# ## Momentum accountability of every run
#
# At separation: the vehicle's loss of horizontal momentum less the braking impulse's magnitude
# should equal the pedestrian's momentum less the ground's impulse on it. The two sides are
# summed from different records (vehicle and pedestrian momenta, brake force, ground contact
# forces), so the residual measures the simulation. It is shown relative to the impulse the
# vehicle transmitted; it halves when the timestep halves (`tests/multibody/test_multibody.py`),
# i.e.
# it is the integrator's first-order error, not lost bookkeeping.

# %%
details["relative_residual"] = details.momentum_residual / details.vehicle_contact_impulse
with plotting.style():
    fig, ax = plt.subplots(figsize=(9, 3.6))
    ax.bar(np.arange(len(details)), 100 * details.relative_residual, color="C0")
    ax.set_xticks(np.arange(len(details)))
    ax.set_xticklabels(details.run_id.str.removeprefix("open-"), rotation=90, fontsize=6)
    ax.set_ylabel("momentum residual (% of transmitted impulse)")
    ax.set_title("Open model: momentum bookkeeping residual at separation, every run", fontsize=9)
    png = plotting.save_figure(fig, "ext_open_momentum", details, out_dir)
    display(saved_figure(fig, png))
worst = details.relative_residual.abs().max()
assert worst < 0.01, f"a run's momentum residual is {worst:.2%} of its transmitted impulse"
display(Markdown(f"Largest residual: **{worst:.3%}** of the transmitted impulse."))
ground_share = (details.ground_impulse / details.vehicle_contact_impulse).abs()
by_ped = ground_share.groupby(details.pedestrian, sort=False).max()
worst_run = details.run_id[ground_share.idxmax()].removeprefix("open-")
paper_peds = by_ped[["male50", "child6"]].max()
display(
    Markdown(
        "**A finding: the ground barely acts during contact, for most bodies.** The ground's "
        "horizontal impulse on the feet from the release to the separation, as a share of the "
        "impulse the vehicle transmits, is at most "
        + ", ".join(f"{v:.1%} ({p})" for p, v in by_ped.items())
        + f" (median {ground_share.median():.1%} over every run). For the paper's pedestrians "
        f"(at most {paper_peds:.1%}) this supports Brach's point-mass model treating the "
        "pedestrian as free during contact (no ground force in the impact); it does not hold "
        f"as well for the 95th male (largest: {worst_run}, {ground_share.max():.1%}), whose feet "
        "stay loaded while a low front pushes below his cg."
    )
)
details[
    [
        "run_id",
        "vehicle_momentum_loss",
        "braking_impulse",
        "pedestrian_momentum",
        "ground_impulse",
        "momentum_residual",
    ]
].round(3)

# %% [markdown]
# ## How the fitted (e, μ, f_p) move with the model's own choices
#
# SUV / 50th male / 40 km/h rerun with the front's stiffness and damping scaled, and with
# other ground frictions; and every run refitted under the alternative separation definition.
# If these move the fitted parameters as much as speed does, the trends of the claims table
# are the model's choices as much as its physics.

# %%
sens_fit = analysis.fit_runs(sens)  # the sensitivity table carries its launch state
sens_view = pd.concat(
    [
        sens[
            [
                "stiffness_scale",
                "ground_friction",
                "launch_speed_m_per_s",
                "launch_angle_deg",
                "throw_distance_m",
            ]
        ],
        sens_fit[["status", "restitution", "impulse_ratio", "ground_drag"]],
    ],
    axis=1,
)
with plotting.style():
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    k = sens_view[sens_view.ground_friction == 0.6].sort_values("stiffness_scale")
    for col, lab in (("restitution", "e"), ("impulse_ratio", "μ"), ("ground_drag", "f_p")):
        axes[0].plot(k.stiffness_scale, k[col], marker="o", label=lab)
    axes[0].set_xscale("log")
    axes[0].set_xticks(k.stiffness_scale, [f"{v:g}" for v in k.stiffness_scale])
    axes[0].minorticks_off()
    axes[0].set_xlabel("front stiffness and damping × (fronts.csv = 1)")
    axes[0].legend()
    f = sens_view[sens_view.stiffness_scale == 1].sort_values("ground_friction")
    for col, lab in (("restitution", "e"), ("impulse_ratio", "μ"), ("ground_drag", "f_p")):
        axes[1].plot(f.ground_friction, f[col], marker="o", label=lab)
    axes[1].set_xlabel("pedestrian-ground friction (settings.csv: 0.6)")
    for ax in axes:
        ax.set_ylabel("fitted value")
    fig.suptitle(
        "Open model, SUV / 50th male / 40 km/h: fitted e, μ, f_p vs model choices", fontsize=10
    )
    png = plotting.save_figure(fig, "ext_open_sensitivity", sens_view, out_dir)
    display(saved_figure(fig, png))
sens_view.round(3)

# %%
compare = pd.concat(
    [
        fits[["front", "pedestrian", "speed_kmh", "status", "restitution", "impulse_ratio"]],
        alt_fits[["status", "restitution", "impulse_ratio"]].add_suffix(" (alt)"),
    ],
    axis=1,
)
n_alt = int((alt_fits.status == "fitted").sum())
why_alt = alt_fits.status[alt_fits.status != "fitted"].str.extract(r"\(([^()]*)\)$")[0]
moved = (compare["restitution (alt)"] - compare["restitution"]).abs()
display(
    Markdown(
        f"Under the alternative separation (last contact before landing), **{n_alt} of "
        f"{len(alt_fits)}** runs can be fitted, against {n_fit} under the primary one. "
        "Why the others cannot: "
        + "; ".join(f"{n} × {why}" for why, n in why_alt.value_counts(sort=False).items())
        + f". Where both fit, e moves by up to {moved.max():.2f} between the definitions."
    )
)
compare.round(3)

# %% [markdown]
# ## Honest limits
#
# * **What it was validated against, and how it did.** Only out-of-sample comparisons, above:
#   head impact times and WADs at 40 km/h against secondary values of one cadaver series
#   (Forman et al. 2015, side-on, a sedan buck, subjects in mid-gait) and throw distances
#   against Wood et al. (2005)'s real-world bands. **Nothing was calibrated**: the one
#   calibration attempt (the front's stiffness and damping on Forman's head impact time) found
#   no factor that brings the head strike into the published range, so none was adopted;
#   there is no in-sample residual but that scan's.
# * **Struck side-on, but standing and symmetric.** The 3-D body is struck on its left side
#   and wraps by lateral bending at knee, hip and spine within the cited ranges; it stands
#   with both feet flat (the cadavers were in mid-gait), has no muscle tone, and its spinal
#   ranges are the regulation's *clinical* normal ranges split equally over two joints, the
#   knee's lateral stop is a ligament-failure angle. The planar model (struck from behind) is
#   only a comparison.
# * **Numerics.** The step is 0.2 ms, shorter at high speed (a tenth of the thinnest limb's
#   radius per step) and halved for a run that diverges; the convergence table above is for one
#   case, not every case.
# * **An unvalidated ragdoll.** Rigid capsules with de Leva's masses, no flesh, no fracture,
#   no muscle tone or posture control; the child is the adult table scaled, which children's
#   proportions are not; the 5th female and 95th male are the Hybrid III dummies' stature and
#   mass on de Leva's tables (geometric scaling, which Kerrigan et al. 2007 found
#   insufficient to predict mid-sized pedestrian response); the joint springs and damping are
#   assumed (the ranges are cited).
# * **Guessed fronts.** Only the mass, the bonnet leading-edge height, the bonnet angle and
#   (where printed) the deceleration come from the paper; bumper, windscreen, stiffness,
#   damping and crush are marked `assumed` in `data/multibody/fronts.csv`, and so is the
#   windscreen's compliance (`settings.csv`). The peak contact
#   forces (their range is printed below) are set by the crush stops of stiff plates on a
#   body without soft tissue, not by flesh, and are not injury-relevant.
# * **Carry and fall-off regimes.** The vehicle brakes from first contact; at low speed it
#   can stop while the pedestrian is still on it (`carry`), or the pedestrian slides off a
#   braking front below the horizontal (`launch_below_horizontal`). Neither is the
#   point-mass model's launch; braking from first contact drives this low-speed behaviour,
#   and the flagged runs are out of the claims.
# * **Separation is a definition.** Two reasonable ones give very different launch angles for
#   wrap-type fronts, and hence different e and μ; both are shown.
# * **Never use it** for accident reconstruction, injury assessment, vehicle design, court
#   evidence or as a stand-in for MADYMO or for tests; it is a teaching and research scaffold
#   to show how the impulse-momentum analysis behaves on a multibody model whose every
#   assumption is visible.

# %%
display(
    Markdown(
        f"Peak vehicle-pedestrian contact force over the grid: "
        f"{details.peak_contact_force.min() / 1e3:.0f}–{details.peak_contact_force.max() / 1e3:.0f}"
        f" kN; deepest penetration {1e3 * details.max_penetration.max():.0f} mm into a rigid "
        f"part; the compliant windscreen gave by up to "
        f"{1e3 * details.windscreen_penetration.max():.0f} mm (by design, not flagged)."
    )
)
