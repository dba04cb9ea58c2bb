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
# # 00 · Primer: the impact mechanics behind the throw model, derived
#
# **Paper section.** Brach (EVU 2016), *Notation and Impulse-Momentum Equations*: Eqs 1–7,
# and the phases of the *Vehicle-Pedestrian Throw Model* that follow the launch.
#
# **Question.** Where do Eqs 1–7 come from, which of their printed (OCR'd) forms are right,
# and does the code in `pedthrow` compute exactly what the equations say?
#
# **Model.** Two point masses, the vehicle ($m_c$, speed $v_c$) and the pedestrian ($m_p$, at
# rest), meet on a surface inclined at $\gamma$ from the vertical. Unit normal
# $\mathbf n = (\cos\gamma, \sin\gamma)$ from the vehicle into the pedestrian, tangent
# $\mathbf t = (\sin\gamma, -\cos\gamma)$ forward and down the surface. The contact impulse on the
# pedestrian is $P_n \mathbf n + \mu P_n \mathbf t$; the road's braking impulse $P_B$ (Eq 7)
# acts on the vehicle along $x$. The symbolic work is in `pedthrow.symbolic` (sympy), the
# numerical model in `pedthrow.impact` and `pedthrow.throw`.
#
# **Produces.** The derivation, equation by equation, with the paper's printed forms
# compared; assertions that the derived expressions equal the package on random physical
# samples. No figures. Runs in about ten seconds.

# %% tags=["parameters"]
samples: int = 500  # random physical cases on which the derivation is checked against the code
seed: int = 0  # seed of those cases
tolerance: float = 1e-9  # largest relative difference accepted between derivation and code
figures_dir: str = ""  # output folder for the checks table; empty means the project's figures/

# %%
import inspect

import numpy as np
import sympy as sp
from IPython.display import Markdown, display

from pedthrow import checks, data, params, paths, plotting, symbolic
from pedthrow.fit import fit_throw
from pedthrow.impact import impact, reduced_mass
from pedthrow.symbolic import S


def show(label, expr):
    """Display one labelled equation."""
    display(Markdown(f"{label}: $\\displaystyle {sp.latex(expr)}$"))


# %% [markdown]
# ## 1. The balance equations
#
# Impulse-momentum for each body along $\mathbf n$ and $\mathbf t$ (the braking impulse
# $P_B\hat{\mathbf x} = P_B\cos\gamma\,\mathbf n + P_B\sin\gamma\,\mathbf t$), and Newton's
# restitution along the normal: the normal separation speed is $e$ times the closing speed
# $v_{cn} = v_c\cos\gamma$. This is all the physics there is:

# %%
print(inspect.getsource(symbolic.balance_equations))
for name, eq in symbolic.balance_equations().items():
    show(name, eq)

# %% [markdown]
# ## 2. Their solution: Eqs 1–4 (with Eq 6, $\bar m = m_c m_p/(m_c+m_p)$)

# %%
solution = symbolic.solve_impact()
for sym in (S.P_n, S.V_pn, S.V_pt, S.V_cn, S.V_ct):
    show(f"${sp.latex(sym)}$", sp.Eq(sym, sp.factor(solution[sym])))

# %% [markdown]
# ## 3. The paper's printed forms, equation by equation
#
# The text of the paper was OCR'd from a PDF; its equations are compared here with the
# derivation, symbolically (`simplify(derived − printed) == 0`).

# %%
forms = symbolic.paper_forms()
verdict = {}
for name, (derived, printed, note) in forms.items():
    same = sp.simplify(derived - printed) == 0
    verdict[name] = same
    display(
        Markdown(
            f"**{name}**: "
            + ("agrees with the derivation" if same else "**differs from the derivation**")
            + (f" ({note})" if note else "")
        )
    )
    if not same:
        show("printed", printed)
        show("derived", derived)
        show("derived − printed", sp.factor(sp.simplify(derived - printed)))

# %% [markdown]
# Only Eq 1 differs, by the placement of one bracket: as printed, the braking term is
# multiplied by $\bar m/m_p = m_c/(m_c+m_p)$. Eq 2 (which is $\mu$ times Eq 1) has it right.
# Appendix A tells which is meant: with the fitted $\mu$, the derived form gives the sheet's
# printed launch speed and the printed form does not (notebook 01 refits; here the sizes).

# %%
sheet_a = {r["key"]: float(r["printed"]) for r in data.sheet("appendix_a") if r["printed"]}
case = {
    S.v_c: sheet_a["speed_kmh"] / 3.6,
    S.m_c: sheet_a["vehicle_mass"],
    S.m_p: sheet_a["pedestrian_mass"],
    S.gamma: np.radians(sheet_a["impact_angle_deg"]),
    S.e: sheet_a["restitution"],
    S.P_B: sheet_a["braking_impulse"],
}
derived_eq1, printed_eq1, _ = forms["Eq 1: V_pn"]
table1 = data.read_csv(paths.PUBLISHED / "table1.csv")[0]  # the MADYMO row
fit = fit_throw(
    float(table1["launch_speed_m_per_s"]),
    float(table1["launch_angle_deg"]),
    float(table1["throw_distance_m"]),
    vehicle_speed=float(case[S.v_c]),
    vehicle_mass=sheet_a["vehicle_mass"],
    pedestrian_mass=sheet_a["pedestrian_mass"],
    impact_angle=float(case[S.gamma]),
    launch_height=sheet_a["launch_height"],
    vehicle_decel=sheet_a["vehicle_decel"],
    contact_distance=sheet_a["contact_distance"],
)
case[S.mu] = fit.impulse_ratio
speed = sp.sqrt(1 + S.mu**2)  # |V_pn n + μ V_pn t| / V_pn
display(
    Markdown(
        f"Appendix A's case: V_pn = {float(derived_eq1.subs(case)):.4f} m/s derived, "
        f"{float(printed_eq1.subs(case)):.4f} m/s from the printed form. With the fitted "
        f"μ = {fit.impulse_ratio:.4f}, the launch speeds are "
        f"{float((speed * derived_eq1).subs(case)):.3f} and "
        f"{float((speed * printed_eq1).subs(case)):.3f} m/s; Appendix A prints "
        f"{sheet_a['launch_speed']:.2f} m/s."
    )
)
assert [k for k, same in verdict.items() if not same] == ["Eq 1: V_pn"]

# %% [markdown]
# ## 4. The energy lost in the contact (Eq 5) and the critical impulse ratio
#
# Kinetic energy before minus after, with $P_B = 0$, factors into the paper's Eq 5 with
# $r = v_{ct}/v_{cn} = \tan\gamma$:

# %%
show("KE before − after", sp.factor(symbolic.ke_loss_derived()))
show("Eq 5 as printed", forms["Eq 5: KE_loss"][1])
display(
    Markdown(
        "The two are equal: **"
        + str(sp.simplify(symbolic.ke_loss_derived() - forms["Eq 5: KE_loss"][1]) == 0)
        + "**. "
        "Eq 5 is proportional to $v_c^2$, like the vehicle's initial kinetic energy, so constant "
        "$e$ and $\\mu$ give a speed-independent percentage loss, as the paper says."
    )
)

# %% [markdown]
# The critical impulse ratio $\mu_c$ is the $\mu$ at which the relative tangential velocity is
# zero at separation: sliding ends exactly then. Above it the sliding reverses.

# %%
mu_c = symbolic.critical_ratio()
show("$\\mu_c$", mu_c)
show("$\\mu_c$ without braking", sp.simplify(mu_c.subs(S.P_B, 0)))
show("Eq 7, the braking impulse", sp.Eq(S.P_B, -S.f_c * S.m_c * S.g * S.t_0))

# %% [markdown]
# ## 5. After the launch: flight, ground impact, slide
#
# From the launch velocity $(V_{px}, V_{py})$ at height $h$: the flight ends when
# $h + V_{py}t - g t^2/2 = 0$ (the positive root); the vertical landing speed follows from energy;
# the ground's frictional impulse removes $f_p$ times it from the horizontal speed (never more
# than all of it); friction's work stops the slide.

# %%
for name, expr in symbolic.throw_phases().items():
    show(name, expr)

# %% [markdown]
# ## 6. The text and the code cannot drift apart
#
# Every derived expression above, turned into numbers with `sympy.lambdify`, against
# `pedthrow.impact.impact` and `pedthrow.throw.throw` on random physical cases (seeded): speeds
# 3–25 m/s, vehicles 800–3000 kg, pedestrians 15–120 kg, $\gamma$ 0–80°, $0 \le e \le 1$,
# $0 \le \mu \le \mu_c$, braking up to 20 % of the vehicle's momentum. A sign changed in the
# package makes the assertion below fail (`tests/test_primer.py` shows it).

# %%
differences = symbolic.compare_with_code(n=samples, seed=seed)
display(
    Markdown(
        "| quantity | largest relative difference |\n|---|---|\n"
        + "\n".join(
            f"| {k} | {'below 1e-12' if v < 1e-12 else f'{v:.1e}'} |"
            for k, v in differences.items()
        )
    )
)

# %%
worst = {k: v for k, v in differences.items() if not v < tolerance}
# The derivation must equal the code at least to the notebook's own tolerance, whatever the
# tolerance asked for (a stricter one only lists what is above it: rounding, not physics).
limit = max(tolerance, params.defaults("00_impact_mechanics")["tolerance"])
broken = {k: v for k, v in differences.items() if not v < limit}
assert not broken, f"derivation and code differ: {broken}"
display(
    Markdown(
        f"At or above the tolerance {tolerance:g}: " + (", ".join(worst) if worst else "none") + "."
    )
)

# %% [markdown]
# ## Checks against the paper
#
# The printed forms of Eqs 1–5 against the derivation (saved with the other notebooks' checks
# for the README's status table).

# %%
rows = [
    checks.agreement(
        f"{name} as printed",
        same,
        expect=name != "Eq 1: V_pn",
        why="bracket misplaced: P_B/(m_p + m_c) belongs outside m̄/m_p (Eq 2 and Appendix A agree)",
    )
    for name, same in verdict.items()
]
rows.append(
    checks.agreement("derived expressions equal pedthrow.impact and pedthrow.throw", not worst)
)
check_table = checks.table(rows)
checks.save_checks(check_table, "00_impact_mechanics", plotting.figures_dir(figures_dir))
check_table.drop(columns="expected")

# %%
run_case = params.case_of("00_impact_mechanics", globals())
if run_case.paper:
    checks.assert_expected(check_table)
else:
    display(Markdown(run_case.note))

# %% [markdown]
# ## 7. Limiting cases worth knowing
#
# A vertical front ($\gamma = 0$) without friction launches the pedestrian horizontally at
# $m_c(1+e)v_c/(m_c+m_p)$: almost $(1+e)v_c$ for a car and a child. With $e = 1$ and
# $\mu = \mu_c$ the contact still loses energy (the tangential part), unless $\gamma = 0$.

# %%
limit = sp.simplify(solution[S.V_pn].subs({S.gamma: 0, S.P_B: 0}))
show("$V_{pn}$ at $\\gamma = 0$, $P_B = 0$", sp.Eq(S.V_pn, limit))
sheet_b = {r["key"]: float(r["printed"]) for r in data.sheet("appendix_b") if r["printed"]}
veh, ped = data.vehicle("OneBox"), data.pedestrian("child6")
v_b, e_b = sheet_b["speed_kmh"] / 3.6, sheet_b["restitution"]
point = {S.m_c: veh.get("mass_kg"), S.m_p: ped.get("mass_kg"), S.v_c: v_b, S.e: e_b}
r = impact(v_b, veh.get("mass_kg"), ped.get("mass_kg"), 0.0, e_b, 0.0)
display(
    Markdown(
        f"Appendix B (OneBox, child, {sheet_b['speed_kmh']:g} km/h, e = {e_b:g}): "
        "the code launches at "
        f"{float(r.launch_speed):.3f} m/s, θ = {float(r.launch_angle_deg):.1f}°; the limit gives "
        f"{float(limit.subs(point)):.3f} m/s; the reduced mass is "
        f"m̄ = {float(reduced_mass(veh.get('mass_kg'), ped.get('mass_kg'))):.2f} kg."
    )
)


# %% [markdown]
# ## Try it
#
# * Change `tolerance` to `1e-17`: which quantities are then reported as different, and why
#   is that rounding, not physics?
# * In a scratch cell, `symbolic.critical_ratio().subs({S.P_B: 0, S.e: 1})`: how does the
#   critical ratio of an elastic impact compare with $\tan\gamma$?
