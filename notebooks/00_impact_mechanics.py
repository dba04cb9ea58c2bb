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
# # 00 · Primer: the impact mechanics behind the throw model
#
# **Paper section.** Brach (EVU 2016), *Notation and Impulse-Momentum Equations*: Eqs 1–7,
# and the phases of the *Vehicle-Pedestrian Throw Model* that follow the launch.
#
# **Question.** Where do Eqs 1–7 come from, what do they say about the launch, which of their
# printed (OCR'd) forms are right, and how does one get from them, by hand, to Appendix B's
# throw distance?
#
# **Model.** Two point masses, the vehicle ($m_c$, speed $v_c$) and the pedestrian ($m_p$, at
# rest), meet on a surface inclined at $\gamma$ from the vertical. Unit normal
# $\mathbf n = (\cos\gamma, \sin\gamma)$ from the vehicle into the pedestrian, tangent
# $\mathbf t = (\sin\gamma, -\cos\gamma)$ forward and down the surface. The contact impulse on
# the pedestrian is $P_n \mathbf n + \mu P_n \mathbf t$; the road's braking impulse $P_B$ (Eq 7)
# acts on the vehicle along $x$. After the contact: a ballistic flight from the launch height
# $h$, a ground impact whose friction removes $f_p$ times the vertical landing speed from the
# horizontal one, and a slide at deceleration $f_p g$. The symbolic work is in
# `pedthrow.paper.symbolic` (sympy), the numbers in `pedthrow.model.impact` and
# `pedthrow.model.throw`, the
# pictures in `pedthrow.present.diagrams`.
#
# **How to read it.** Each step is said in words, then written as an equation in the paper's
# symbols, then checked against the code. The code cells only call the package; you can follow
# the argument from the text and the outputs alone (in JupyterLab the set-up and the worked
# solutions' code is folded: click the bar to show it).
#
# **Produces.** The impulse diagrams of the SUV of Table 1 and the OneBox child of Appendix B
# (`figures/ext_primer_impulse_suv`, `figures/ext_primer_impulse_onebox_child`), the energy
# loss against $\mu$ (`figures/ext_primer_ke_loss_vs_mu`), a hand calculation of Appendix B,
# exercises on the limiting cases with worked solutions, and the checks of the printed
# equations (`figures/checks/00_impact_mechanics.csv`). Runs in about fifteen seconds.

# %% tags=["parameters"]
samples: int = 500  # random physical cases on which the derivation is checked against the code
seed: int = 0  # seed of those cases
tolerance: float = 1e-9  # largest relative difference accepted between derivation and code
hand_digits: int = 4  # significant figures kept at each step of the hand calculation
rubbing_ratio: float = 0.05  # exercise B: an impulse ratio tried on a vertical front
clipping_drag: float = 2.5  # exercise E: a ground drag large enough to stop the slide
figures_dir: str = ""  # output folder for figures and the checks table; empty means figures/

# %% jupyter={"source_hidden": true}
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import sympy as sp
from IPython.display import Markdown, display

from pedthrow import data, paths
from pedthrow.analysis.fit import fit_throw
from pedthrow.model import formulas
from pedthrow.model.impact import (
    critical_impulse_ratio,
    impact,
    max_energy_impulse_ratio,
    reduced_mass,
)
from pedthrow.model.throw import throw
from pedthrow.notebook import params
from pedthrow.notebook.figure import saved_figure
from pedthrow.paper import checks, symbolic
from pedthrow.paper.sheet import inputs_from_sheet
from pedthrow.paper.symbolic import M_BAR, S
from pedthrow.present import diagrams, plotting

out_dir = plotting.figures_dir(figures_dir)


def equation(lhs, rhs, words=""):
    """Display one equation (and the words before it)."""
    text = f"{words}\n\n" if words else ""
    display(Markdown(text + f"$$ {sp.latex(lhs)} = {sp.latex(rhs)} $$"))


def md_table(frame):
    """A DataFrame as a Markdown table (for text inside a worked solution)."""
    head = "| " + " | ".join(frame.columns) + " |\n|" + "---|" * len(frame.columns)
    body = "\n".join("| " + " | ".join(str(v) for v in row) + " |" for row in frame.values)
    return head + "\n" + body


def solution(text):
    """A worked solution, folded (click to open)."""
    display(Markdown(f"<details><summary><b>Worked solution</b></summary>\n\n{text}\n\n</details>"))


# The two cases of the paper used throughout: Table 1's SUV (refitted) and Appendix B.
sheet_a = {r["key"]: float(r["printed"]) for r in data.sheet("appendix_a") if r["printed"]}
inputs_a = inputs_from_sheet(data.sheet("appendix_a"))
inputs_b = inputs_from_sheet(data.sheet("appendix_b"))
sheet_b = {r["key"]: float(r["printed"]) for r in data.sheet("appendix_b") if r["printed"]}
table1, model_row = data.read_csv(paths.PUBLISHED / "table1.csv")  # MADYMO, impact model
targets = tuple(
    float(table1[k]) for k in ("launch_speed_m_per_s", "launch_angle_deg", "throw_distance_m")
)
fixed_a = {
    k: inputs_a[k]
    for k in (
        "vehicle_speed",
        "vehicle_mass",
        "pedestrian_mass",
        "impact_angle",
        "launch_height",
        "vehicle_decel",
        "contact_distance",
    )
}
fit = fit_throw(*targets, **fixed_a)
suv = fit.result  # the SUV case at the refitted e, μ, f_p
onebox = throw(**inputs_b)  # Appendix B at its printed inputs

# %% [markdown]
# ## 1. The picture first
#
# The pedestrian stands still; the vehicle's front arrives at $v_c$. During the contact the
# front pushes on the pedestrian along the normal $\mathbf n$ of the contact surface (the
# impulse $P_n$) and, because the surface slides up under the pedestrian, drags them along the
# tangent $\mathbf t$ (the impulse $P_t = \mu P_n$). A pedestrian who starts at rest moves off
# along the total impulse, so the whole launch geometry is in one triangle:
#
# > **The launch direction is $\theta = \gamma - \arctan\mu$ above the horizontal, whatever $e$
# > and $v_c$.** The normal is at $\gamma$ above the horizontal, and the resultant
# > $P_n\mathbf n + \mu P_n\mathbf t$ leans $\arctan\mu$ below the normal. The restitution $e$
# > and the speed only scale the triangle.
#
# Below, the SUV of Table 1 at the refitted $e$, $\mu$ (its bonnet is far from vertical), and
# the OneBox's grille with the six-year-old child of Appendix B (a vertical front, $\mu = 0$).
# Every length and label is the package's number.

# %%
with plotting.style():
    fig, frame = diagrams.impact_diagram(
        suv.impact,
        inputs_a["vehicle_speed"],
        title=f"SUV, 50th-percentile male, {sheet_a['speed_kmh']:g} km/h "
        f"(Table 1 refitted: e = {fit.restitution:.2f}, μ = {fit.impulse_ratio:.3f})",
    )
    png = plotting.save_figure(fig, "ext_primer_impulse_suv", frame, out_dir)
    display(saved_figure(fig, png))
    fig, frame = diagrams.impact_diagram(
        onebox.impact,
        inputs_b["vehicle_speed"],
        title=f"OneBox grille, 6-year-old child, {sheet_b['speed_kmh']:g} km/h "
        f"(Appendix B: e = {sheet_b['restitution']:g}, μ = {sheet_b['impulse_ratio']:g})",
    )
    png = plotting.save_figure(fig, "ext_primer_impulse_onebox_child", frame, out_dir)
    display(saved_figure(fig, png))

# %%
display(
    Markdown(
        f"For the SUV, friction does most of the work: $P_t$ is μ = {fit.impulse_ratio:.2f} "
        "times $P_n$, and it is what turns a launch that would be steep (along $\\mathbf n$, "
        f"{np.degrees(inputs_a['impact_angle']):.1f}° up) into one at "
        f"{float(suv.launch_angle_deg):.1f}°. The braking impulse during contact, "
        f"$P_B$ = {float(suv.braking_impulse):.0f} N s on the vehicle, is larger than either. "
        "For the child at the grille the impulse is horizontal, and the child leaves faster "
        f"than the vehicle arrived ({float(onebox.launch_speed):.2f} against "
        f"{inputs_b['vehicle_speed']:.2f} m/s): nearly $(1+e)$ times its speed."
    )
)

# %% [markdown]
# ## 2. The balance equations, in words
#
# Four statements of impulse and momentum, one per body and direction, and one of restitution.
# That is all the physics there is; everything else is algebra.
#
# 1. The pedestrian, at rest, gains normal momentum $m_p V_{pn}$ equal to the normal impulse.
# 2. It gains tangential momentum equal to the tangential impulse $\mu P_n$ (the impulse ratio
#    $\mu$ is the paper's $f_{pc}$; it is a ratio of impulses, not a friction coefficient).
# 3. The vehicle's normal momentum changes by the reaction $-P_n$ plus the normal share of the
#    braking impulse ($P_B\hat{\mathbf x} = P_B\cos\gamma\,\mathbf n + P_B\sin\gamma\,\mathbf t$).
# 4. Its tangential momentum changes by $-\mu P_n$ plus the tangential share of $P_B$.
# 5. **Newton's restitution**: the normal separation speed is $e$ times the normal closing
#    speed $v_c\cos\gamma$.

# %%
numbered = [
    "1. pedestrian, normal",
    "2. pedestrian, tangential",
    "3. vehicle, normal",
    "4. vehicle, tangential",
    "5. restitution (Newton)",
]
for eq, words in zip(symbolic.balance_equations().values(), numbered, strict=True):
    equation(eq.lhs, eq.rhs, f"*{words}*")

# %% [markdown]
# **Why Newton's, Poisson's and the energetic coefficient are the same number here.** Three
# definitions of $e$ are in use: Newton's (ratio of normal velocities, above), Poisson's (ratio
# of the normal impulse of the restitution phase to that of the compression phase) and the
# energetic one (square root of the normal work released in restitution over the work absorbed
# in compression). For two point masses the normal relative velocity depends on the normal
# impulse alone, linearly, $v_n(P) = v_c\cos\gamma - P/\bar m$: the tangential impulse cannot
# feed back into the normal direction because there is no rotation and no lever arm. Then
# compression ends at $P_c = \bar m v_c\cos\gamma$; a restitution impulse $e P_c$ gives a
# separation speed $e v_c\cos\gamma$; and the work in each phase is $\tfrac12\bar m v_n^2$, so
# its square root scales with $e$ too. All three coincide. (For rigid bodies hit off their
# centres of mass with friction they do not, and Newton's can even create energy.) The
# package's numbers for Appendix B (the OneBox and the child, no braking):

# %%
e_b = inputs_b["restitution"]
child = impact(
    inputs_b["vehicle_speed"],
    inputs_b["vehicle_mass"],
    inputs_b["pedestrian_mass"],
    inputs_b["impact_angle"],
    e_b,
    inputs_b["impulse_ratio"],
)
m_bar_b = float(reduced_mass(inputs_b["vehicle_mass"], inputs_b["pedestrian_mass"]))
v_cn = inputs_b["vehicle_speed"] * np.cos(inputs_b["impact_angle"])
p_c = m_bar_b * v_cn  # compression impulse: brings the normal relative velocity to zero
separation = float(child.pedestrian_vn - child.vehicle_vn)
three = {
    "Newton: separation / closing speed": separation / v_cn,
    "Poisson: restitution / compression impulse": (float(child.normal_impulse) - p_c) / p_c,
    "energetic: √(work released / work absorbed)": np.sqrt(
        (0.5 * m_bar_b * separation**2) / (0.5 * m_bar_b * v_cn**2)
    ),
}
assert np.allclose(list(three.values()), e_b, rtol=1e-12, atol=0)
pd.DataFrame({"definition": list(three), "e": [f"{v:.6f}" for v in three.values()]})

# %% [markdown]
# ## 3. Their solution: Eqs 1–4, in the paper's form
#
# Solve the five equations for the four velocities and $P_n$ (sympy does it in
# `symbolic.solve_impact`), then write the result the way the paper does, with the reduced mass
# $\bar m = m_c m_p/(m_c + m_p)$ (Eq 6). In words, step by step:

# %%
for name, (lhs, rhs, words) in symbolic.textbook_forms().items():
    equation(lhs, rhs, f"**{name}**: {words}.")
textbook = symbolic.check_textbook_forms()
display(
    Markdown(
        "Each of these, with $\\bar m$ written out, minus the solved balance equations, "
        "simplifies to zero: "
        + ", ".join(f"{k} **{'yes' if v else 'NO'}**" for k, v in textbook.items())
        + "."
    )
)
assert all(textbook.values()), textbook

# %% [markdown]
# ### The launch: direction and speed
#
# With $V_{px} = V_{pn}\cos\gamma + V_{pt}\sin\gamma$ and $V_{py} = V_{pn}\sin\gamma -
# V_{pt}\cos\gamma$, and $V_{pt} = \mu V_{pn}$, the ratio $V_{py}/V_{px}$ loses $V_{pn}$ and with
# it $e$, $v_c$, the masses and the braking:

# %%
launch = symbolic.launch_direction()
equation(sp.tan(symbolic.THETA), launch["tan theta (derived)"], "derived:")
same_direction = sp.simplify(launch["tan theta (derived)"] - launch["tan(gamma - atan mu)"]) == 0
same_speed = launch["V_p^2 - (1 + mu^2) V_pn^2"] == 0
display(
    Markdown(
        f"This equals $\\tan(\\gamma - \\arctan\\mu)$: **{same_direction}**. "
        "So $\\theta = \\gamma - \\arctan\\mu$, and the launch speed is "
        f"$V_p = \\sqrt{{1+\\mu^2}}\\,V_{{pn}}$: **{same_speed}**."
    )
)
assert same_direction and same_speed

# %% [markdown]
# ## 4. The text and the code cannot drift apart
#
# Every derived expression, turned into numbers with `sympy.lambdify`, against
# `pedthrow.model.impact.impact` and `pedthrow.model.throw.throw` on random physical cases
# (seeded): speeds
# 3–25 m/s, vehicles 800–3000 kg, pedestrians 15–120 kg, $\gamma$ 0–80°, $0 \le e \le 1$,
# $0 \le \mu \le \mu_c$, braking up to 20 % of the vehicle's momentum. A sign changed in the
# package makes the assertion below fail (`tests/paper/test_primer.py` shows it).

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
# ## 5. The paper's printed forms, equation by equation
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
        diff = sp.factor(sp.simplify(derived - printed))
        display(Markdown(f"derived − printed: $ {sp.latex(diff)} $"))
assert [k for k, same in verdict.items() if not same] == ["Eq 1: V_pn"]

# %% [markdown]
# Only Eq 1 differs, by the placement of one bracket: as printed, the braking term is
# multiplied by $\bar m/m_p = m_c/(m_c+m_p)$. Eq 2 (which is $\mu$ times Eq 1) has it right.
# Which did the paper's spreadsheet use? A fair test refits Table 1's MADYMO triple under each
# form (`symbolic.fit_under_eq1_form`: the package's model and fit, with only $V_{pn}$
# swapped) and compares the launch speeds with Appendix A's printed row.

# %%
refits = {
    form: symbolic.fit_under_eq1_form(form, *targets, **fixed_a) for form in ("derived", "printed")
}
# The derived-form variant is the package's own fit: the swap is the only difference.
assert np.isclose(refits["derived"]["launch_speed"], fit.launch_speed, rtol=1e-9, atol=0)
assert np.isclose(refits["derived"]["impulse_ratio"], fit.impulse_ratio, rtol=1e-8, atol=0)
printed_v = data.round_printed(sheet_a["launch_speed"], 2)
refit_table = pd.DataFrame(
    [
        {
            "Eq 1 form": form,
            "e": f"{r['restitution']:.3f}",
            "μ": f"{r['impulse_ratio']:.4f}",
            "f_p": f"{r['ground_drag']:.4f}",
            "V_p0, m/s": f"{r['launch_speed']:.3f}",
            "V_p0 at the sheet's precision": data.round_printed(r["launch_speed"], 2),
            "θ, deg": f"{r['launch_angle_deg']:.2f}",
            "s_p, m": f"{r['throw_distance']:.2f}",
            "matches Appendix A": data.round_printed(r["launch_speed"], 2) == printed_v,
        }
        for form, r in refits.items()
    ]
)
refit_table

# %%
display(
    Markdown(
        f"Appendix A prints $V_{{p0}}$ = {printed_v} m/s. Refitted under the derived form, the "
        f"launch speed is {refits['derived']['launch_speed']:.3f} m/s; under the printed form "
        f"{refits['printed']['launch_speed']:.3f} m/s. The two agree to the first decimal and "
        "part at the second, the last digit the sheet prints: **Appendix A discriminates by one "
        "printed digit**, in favour of the derived form. (With $e$ on its bound, $\\mu$ and "
        "$f_p$ absorb the rest; the angle and the throw distance do not tell the forms apart.)"
    )
)
assert refit_table["matches Appendix A"].tolist() == [True, False]

# %% [markdown]
# ## 6. The energy lost in the contact (Eq 5), and where it peaks
#
# Kinetic energy before minus after, without braking, factors into the paper's Eq 5 with
# $r = v_{ct}/v_{cn} = \tan\gamma$:

# %%
loss = symbolic.ke_loss_derived()
eq5 = forms["Eq 5: KE_loss"][1]
equation(sp.Symbol("KE_{loss}"), eq5.subs(S.m_bar, M_BAR), "Eq 5:")
display(Markdown(f"It equals the drop in kinetic energy: **{sp.simplify(loss - eq5) == 0}**."))

# %% [markdown]
# As a function of $\mu$, Eq 5 is a downward parabola. Setting its derivative to zero gives the
# $\mu$ of the largest loss, and that is the **critical impulse ratio** $\mu_c$, the $\mu$ at
# which the relative tangential sliding ends exactly at separation. Below $\mu_c$ more friction
# means more loss; above it the contact drives the pedestrian faster than the surface, the
# sliding reverses, and the loss falls again, to zero at $\mu_{max}$, beyond which the contact
# would create energy (the package refuses such a $\mu$).

# %%
vs_mu = symbolic.ke_loss_vs_mu()
equation(sp.Symbol(r"\mu_{peak}"), vs_mu["peak"], "the peak of Eq 5 over μ:")
equation(sp.Symbol(r"\mu_c"), vs_mu["critical ratio, no braking"], "the critical ratio:")
equation(sp.Symbol(r"\mu_{max}"), vs_mu["mu_max"], "the zero of Eq 5 above the peak:")
peak_is_critical = sp.simplify(vs_mu["peak"] - vs_mu["critical ratio, no braking"]) == 0
zero_is_mu_max = any(
    sp.simplify(z - vs_mu["mu_max"]) == 0
    or abs(
        float((z - vs_mu["mu_max"]).subs({S.gamma: 1.1, S.e: 0.3})),
    )
    < 1e-12
    for z in vs_mu["zeros"]
)
display(
    Markdown(
        f"The peak is at $\\mu_c$: **{peak_is_critical}**; the second derivative is negative "
        f"($ {sp.latex(vs_mu['second derivative'])} $); the package's $\\mu_{{max}}$ is a zero: "
        f"**{zero_is_mu_max}**."
    )
)
assert peak_is_critical and zero_is_mu_max

# %%
gamma_a = inputs_a["impact_angle"]
with plotting.style():
    fig, ax = plt.subplots(figsize=(7.0, 4.2))
    frame = diagrams.plot_ke_loss_vs_mu(
        ax,
        inputs_a["vehicle_speed"],
        inputs_a["vehicle_mass"],
        inputs_a["pedestrian_mass"],
        gamma_a,
        [0.0, 0.5, 1.0],
        mark=(fit.restitution, fit.impulse_ratio, "Table 1 refit"),
    )
    png = plotting.save_figure(fig, "ext_primer_ke_loss_vs_mu", frame, out_dir)
    display(saved_figure(fig, png))
mu_c_a = float(critical_impulse_ratio(inputs_a["vehicle_speed"], 1.0, gamma_a, fit.restitution))
mu_max_a = float(max_energy_impulse_ratio(gamma_a, fit.restitution))
display(
    Markdown(
        f"For the SUV's bonnet (γ = {np.degrees(gamma_a):.1f}°) at e = {fit.restitution:g}: "
        f"μ_c = {mu_c_a:.3f}, μ_max = {mu_max_a:.3f}. The refit's μ = {fit.impulse_ratio:.3f} is "
        "below μ_c: the pedestrian is still sliding up the bonnet when it leaves it, as the "
        "paper finds for every MADYMO fit. The curves are in per cent of $\\frac12 \\bar m v_c^2$, "
        "the kinetic energy of the relative motion: the most any contact can take (exercise C)."
    )
)

# %% [markdown]
# With braking, the critical ratio moves a little (the braking impulse changes the vehicle's
# tangential velocity too):

# %%
equation(sp.Symbol(r"\mu_c"), symbolic.critical_ratio(), "with braking:")
equation(S.P_B, -S.f_c * S.m_c * S.g * S.t_0, "Eq 7, the braking impulse:")

# %% [markdown]
# ## 7. After the launch: flight, ground impact, slide, and the throw in closed form
#
# From the launch velocity $(V_{px}, V_{py})$ at height $h$: the flight ends when
# $h + V_{py}t - g t^2/2 = 0$ (the positive root); the vertical landing speed follows from
# energy; the ground's frictional impulse removes $f_p$ times it from the horizontal speed
# (never more than all of it); friction's work stops the slide.

# %%
for name, expr in symbolic.throw_phases().items():
    equation(sp.Symbol(name.rsplit(" ", 1)[-1]), expr, f"*{name.rsplit(' ', 1)[0]}*")

# %% [markdown]
# Add them up, with $V_{px} = V_p\cos\theta$, $V_{py} = V_p\sin\theta$, and the square roots
# cancel: as long as the slide is not clipped ($V_{px} \ge f_p v_y$),

# %%
closed = symbolic.throw_closed_form()
equation(sp.Symbol("s_p"), closed["stated"])
display(
    Markdown(
        "The phases summed, minus this, simplifies to: "
        f"$ {sp.latex(closed['difference'])} $. The closed form is right as stated."
    )
)
assert closed["difference"] == 0

# %% [markdown]
# ## 8. Appendix B by hand
#
# Each step as a student would write it: the formula, the numbers put in, the result kept to
# `hand_digits` significant figures and used rounded in the next steps. Beside it, the
# package's unrounded value, and the error the rounding can explain (this step's rounding plus
# the errors of its rounded inputs, propagated to first order). A step whose hand value is
# further from the package than that is wrong.

# %%
display(
    Markdown(
        f"The case: the OneBox ({inputs_b['vehicle_mass']:g} kg) hits the six-year-old child "
        f"({inputs_b['pedestrian_mass']:g} kg, cg at {inputs_b['launch_height']:g} m) at "
        f"{sheet_b['speed_kmh']:g} km/h with its grille at γ = "
        f"{np.degrees(inputs_b['impact_angle']):g}°: e = {inputs_b['restitution']:g}, "
        f"μ = {inputs_b['impulse_ratio']:g}, $f_p$ = {inputs_b['ground_drag']:g}, contact "
        f"distance {inputs_b['contact_distance']:g} m (so no braking impulse), vehicle "
        f"deceleration {inputs_b['vehicle_decel']:g} g afterwards. Kept to {hand_digits} "
        "significant figures:"
    )
)

# %%
hand = symbolic.hand_calculation(inputs_b, sheet_b["speed_kmh"], digits=hand_digits)
display(
    Markdown(
        "\n\n".join(
            f"**{i + 1}. {r.step}** (package: {r.package + 0.0:.6g} {r.unit})\n\n"
            f"$$ {r.formula} = {r.numbers} = {r.value:.{hand_digits}g}"
            f"\\ \\mathrm{{{r.unit.replace(' ', '~')}}} $$"
            for i, r in enumerate(hand.itertuples())
        )
    )
)

# %%
# The bound is first order; 5 % on it covers the second-order terms of a 4-digit calculation.
hand_ok = hand["difference"].abs() <= 1.05 * hand["error_bound"]
hand_table = hand.assign(
    **{"within the rounding": hand_ok},
)[["step", "value", "unit", "package", "difference", "error_bound", "within the rounding"]]
assert hand_ok.all(), hand[~hand_ok]
hand_table.round(5)

# %%
by_step = hand.set_index("step")
toor = float(formulas.toor_araszewski_speed(by_step.loc["throw distance", "package"]))
display(
    Markdown(
        f"The hand calculation lands on Appendix B's throw distance "
        f"({by_step.loc['throw distance', 'value']:.4g} m; the sheet prints "
        f"{sheet_b['throw_distance']:.2f} m), and Eq 8 turns that distance back into "
        f"{toor:.2f} m/s = {3.6 * toor:.1f} km/h, the speed the child was hit at: $e = 0.069$ "
        "was chosen to make the throw model agree with Toor and Araszewski at 50 km/h. The rest "
        f"gap by hand is {by_step.loc['rest gap', 'value']:.3g} m, the sheet's "
        f"{sheet_b['rest_gap']:.2f} m: both subtract rounded distances; the package's unrounded "
        f"{by_step.loc['rest gap', 'package']:.3f} m rounds to "
        f"{data.round_printed(by_step.loc['rest gap', 'package'], 2)}."
    )
)

# %% [markdown]
# ## Checks against the paper
#
# The printed forms of Eqs 1–5 against the derivation, and the refit that decides Eq 1 (saved
# with the other notebooks' checks for the README's status table).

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
    checks.agreement(
        "derived expressions equal pedthrow.model.impact and pedthrow.model.throw", not worst
    )
)
rows.append(
    checks.check(
        "Appendix A V_p0, Table 1 refitted under the derived Eq 1",
        data.round_printed(sheet_a["launch_speed"], 2),
        refits["derived"]["launch_speed"],
        unit="m/s",
    )
)
rows.append(
    checks.check(
        "Appendix A V_p0, Table 1 refitted under the printed Eq 1",
        data.round_printed(sheet_a["launch_speed"], 2),
        refits["printed"]["launch_speed"],
        unit="m/s",
        expect="differs",
        why="the printed Eq 1 is not what the sheet computed: refitted under it, the launch "
        f"speed is {refits['printed']['launch_speed']:.3f} m/s, not "
        f"{data.round_printed(sheet_a['launch_speed'], 2)}",
        pinned=data.round_printed(refits["printed"]["launch_speed"], 2),
    )
)
rows.append(
    checks.check(
        "Appendix B s_p by hand (4 significant figures)",
        data.round_printed(sheet_b["throw_distance"], 2),
        by_step.loc["throw distance", "value"],
        unit="m",
    )
)
check_table = checks.table(rows)
checks.save_checks(check_table, "00_impact_mechanics", out_dir)
check_table.drop(columns="expected")

# %%
run_case = params.case_of("00_impact_mechanics", globals())
if run_case.paper:
    checks.assert_expected(check_table)
else:
    display(Markdown(run_case.note))

# %% [markdown]
# ## 9. Exercises: the limiting cases
#
# Each exercise asks *why*. Try it on paper first; the worked solution (folded, click to open)
# is computed by the package and by sympy's limits (`symbolic.limiting_cases`).

# %%
limits = symbolic.limiting_cases()

# %% [markdown]
# ### A. An infinitely heavy vehicle, $m_c \to \infty$
#
# What do Eqs 1 and 3 become? Why does the braking term not vanish, and what is the pedestrian's
# normal velocity then? How far from that limit is the SUV with the 50th-percentile male?

# %% jupyter={"source_hidden": true}
m_bar_a = float(reduced_mass(inputs_a["vehicle_mass"], inputs_a["pedestrian_mass"]))
heavy = dict(inputs_a, vehicle_mass=1e9)
r_heavy, r_real = throw(**heavy), suv
solution(
    "With $P_B = -f_c m_c g t_0$, the braking term $P_B/(m_c+m_p) \\to -f_c g t_0$: the "
    "vehicle's own loss of speed during contact, which does not depend on its mass. And "
    "$\\bar m/m_p \\to 1$. So\n\n"
    f"$$ V_{{pn}} \\to {sp.latex(limits['V_pn, m_c -> oo'])}, \\qquad V_{{cn}} - v_c\\cos\\gamma "
    f"\\to {sp.latex(limits['V_cn - v_c cos(gamma), m_c -> oo'])} $$\n\n"
    "The pedestrian bounces off a wall that keeps its speed (less the braking): "
    "$(1+e)$ times the closing speed. The vehicle does not notice the pedestrian. With the "
    f"package, at $m_c = 10^9$ kg and Appendix A's other inputs, $V_{{pn}}$ = "
    f"{float(r_heavy.impact.pedestrian_vn):.4f} m/s against the limit "
    f"{float(limits['V_pn, m_c -> oo'].subs({S.e: inputs_a['restitution'], S.v_c: inputs_a['vehicle_speed'], S.f_c: inputs_a['vehicle_decel'], S.g: inputs_a['gravity'], S.t_0: float(r_heavy.contact_time), S.gamma: inputs_a['impact_angle']})):.4f} m/s; "  # noqa: E501
    f"the real SUV (1700 kg) gives {float(r_real.impact.pedestrian_vn):.4f} m/s at its refit, "
    f"because $\\bar m/m_p$ = {m_bar_a / inputs_a['pedestrian_mass']:.3f}: a pedestrian is "
    "a few per cent of a car, so the heavy-vehicle limit is a good first estimate."
)

# %% [markdown]
# ### B. A vertical front, $\gamma = 0$
#
# Show that without braking the child is launched horizontally at $(1+e)\,m_c v_c/(m_c+m_p)$.
# Then: why does $\mu > 0$ make no physical sense at $\gamma = 0$?

# %% jupyter={"source_hidden": true}
b_args = (
    inputs_b["vehicle_speed"],
    inputs_b["vehicle_mass"],
    inputs_b["pedestrian_mass"],
    0.0,
    inputs_b["restitution"],
)
flat = impact(*b_args, 0.0)
rub = impact(*b_args, rubbing_ratio)
limit_b = float(
    limits["V_p, gamma = 0"].subs(
        {S.m_c: b_args[1], S.m_p: b_args[2], S.v_c: b_args[0], S.e: b_args[4]}
    )
)
solution(
    f"At $\\gamma = 0$, $\\cos\\gamma = 1$ and $\\mathbf n = \\hat{{\\mathbf x}}$: "
    f"$V_{{p}} = {sp.latex(limits['V_p, gamma = 0'])}$. For Appendix B: "
    f"{limit_b:.3f} m/s from the formula, {float(flat.launch_speed):.3f} m/s from the "
    f"package at θ = {float(flat.launch_angle_deg):.1f}°, {sheet_b['launch_speed']:.2f} m/s "
    "printed.\n\n"
    "Why not $\\mu > 0$: before contact the vehicle has no velocity along the surface "
    "($v_{ct} = v_c\\sin\\gamma = 0$), so there is no sliding for friction to oppose: "
    f"$\\mu_c = {sp.latex(limits['mu_c, gamma = 0'])}$. A tangential impulse would have to "
    "*create* sliding, and it would push the child down, into the road: with "
    f"μ = {rubbing_ratio:g} the package launches at θ = {float(rub.launch_angle_deg):.2f}°. "
    "It would also do positive work: Eq 5's bracket at γ = 0 is $(1 - e) - (1 + e)\\mu^2$ (sympy: "
    f"$ {sp.latex(limits['KE bracket, gamma = 0'])} $), smaller for any μ > 0, so the loss "
    f"falls from {float(flat.ke_loss):.1f} J to {float(rub.ke_loss):.1f} J, friction handing "
    "energy to the child. That is why the paper's OneBox fits find μ ≈ 0."
)

# %% [markdown]
# ### C. A perfectly plastic contact with $\mu = \mu_c$, $e = 0$
#
# What are the relative velocities after the contact? Why is this the largest loss any contact
# can have, and how large is it?

# %% jupyter={"source_hidden": true}
mu_c_plastic = float(critical_impulse_ratio(1.0, 1.0, gamma_a, 0.0))
plastic = impact(
    inputs_a["vehicle_speed"],
    inputs_a["vehicle_mass"],
    inputs_a["pedestrian_mass"],
    gamma_a,
    0.0,
    mu_c_plastic,
)
relative_ke = 0.5 * m_bar_a * inputs_a["vehicle_speed"] ** 2
solution(
    "With $e = 0$ the normal velocities end equal; with $\\mu = \\mu_c = \\tan\\gamma$ the "
    "tangential ones do too:\n\n"
    f"$$ V_{{pn}} - V_{{cn}} = {sp.latex(limits['V_pn - V_cn, e = 0, mu = mu_c'])}, \\qquad "
    f"V_{{pt}} - V_{{ct}} = {sp.latex(limits['V_pt - V_ct, e = 0, mu = mu_c'])}, \\qquad "
    f"KE_{{loss}} = {sp.latex(limits['KE_loss, e = 0, mu = mu_c'])} = "
    "\\tfrac12 \\bar m v_c^2 $$\n\n"
    "The two bodies leave together, so all the kinetic energy of their relative motion (the "
    "energy in the centre-of-mass frame, $\\frac12\\bar m v_c^2$) is gone, and no contact can "
    "take more: momentum conservation forbids the centre of mass's share from changing. The "
    f"common velocity is horizontal, $m_c v_c/(m_c+m_p)$ = "
    f"{float(limits['V_px, e = 0, mu = mu_c'].subs({S.m_c: inputs_a['vehicle_mass'], S.m_p: inputs_a['pedestrian_mass'], S.v_c: inputs_a['vehicle_speed']})):.3f} m/s "  # noqa: E501
    f"for the SUV: the package gives θ = {round(float(plastic.launch_angle_deg), 6) + 0.0:.1f}°, "
    f"{float(plastic.launch_speed):.3f} m/s, and a loss of "
    f"{float(plastic.ke_loss) / relative_ke:.6f} × ½ m̄ v_c²."
)

# %% [markdown]
# ### D. A flat bonnet, $\gamma \to 90°$
#
# What happens to $P_n$, to $\mu_c$, and to the tangential impulse $\mu_c P_n$? Why does the
# model break down there, and what does the package do at 90°?

# %% jupyter={"source_hidden": true}
angles = np.radians([60.0, 75.0, 85.0, 89.0, 89.9])
mu_c_d = critical_impulse_ratio(inputs_a["vehicle_speed"], 1.0, angles, fit.restitution)
steep = impact(
    inputs_a["vehicle_speed"],
    inputs_a["vehicle_mass"],
    inputs_a["pedestrian_mass"],
    angles,
    fit.restitution,
    mu_c_d,
)
table_d = pd.DataFrame(
    {
        "γ, deg": np.degrees(angles).round(1),
        "P_n, N s": steep.normal_impulse.round(2),
        "μ_c": mu_c_d.round(2),
        "μ_c P_n, N s": steep.tangential_impulse.round(2),
        "θ, deg": steep.launch_angle_deg.round(2),
        "V_p, m/s": steep.launch_speed.round(3),
    }
)
try:
    impact(
        *(inputs_a[k] for k in ("vehicle_speed", "vehicle_mass", "pedestrian_mass")),
        np.pi / 2,
        fit.restitution,
        0.0,
    )
    refusal = "accepted (unexpected)"
except ValueError as exc:  # its value in radians, to the precision that names it
    refusal = (
        f"{exc.parameter} = {exc.value:.4f} rad ({np.degrees(exc.value):g}°) is outside the "
        f"allowed range {exc.allowed}" + (f" ({exc.reason})" if exc.reason else "")
        if getattr(exc, "parameter", None) == "impact_angle"
        else str(exc)
    )
solution(
    f"$$ P_n \\to {sp.latex(limits['P_n, gamma -> 90'])}, \\qquad \\mu_c \\to "
    f"{sp.latex(limits['mu_c, gamma -> 90'])}, \\qquad \\mu_c P_n \\to "
    f"{sp.latex(limits['mu_c P_n, gamma -> 90'])} $$\n\n"
    "The closing speed $v_c\\cos\\gamma$ vanishes, so the normal impulse does; all the momentum "
    "must then come through friction, which needs an impulse ratio that grows without bound. "
    "At $\\mu = \\mu_c$ the pedestrian just picks up the vehicle's speed along the surface, "
    "$\\bar m v_c / m_p$, and is never thrown up. The package, at $\\mu = \\mu_c$ and "
    f"e = {fit.restitution:g}:\n\n{md_table(table_d)}\n\n"
    "A real pedestrian on a flat bonnet wraps and rotates onto it: a point mass with one "
    "contact cannot say that. At exactly 90° the package refuses: "
    f"`{refusal}`."
)

# %% [markdown]
# ### E. The throw in closed form, and Searle's formula
#
# Derive $s_p = x_L + f_p h + V_p^2(\cos\theta + f_p\sin\theta)^2/(2 f_p g)$ from the phases of
# section 7 by hand (section 7 states the result), then solve it for $V_p$. Which formula is that?
# When is the closed form wrong?

# %% jupyter={"source_hidden": true}
s_p_sym = sp.Symbol("s_p", positive=True)
closed_num = sp.lambdify(
    (symbolic.V_P, symbolic.THETA, S.f_p, S.h, S.g, symbolic.X_L), closed["stated"]
)
searle_num = sp.lambdify((s_p_sym, symbolic.THETA, S.f_p, S.h, S.g, symbolic.X_L), closed["Searle"])
cases_e = {"Appendix A": (inputs_a, sheet_a), "Appendix B": (inputs_b, sheet_b)}
rows_e = []
for label, (inp, _) in cases_e.items():
    run = throw(**inp)
    args = (
        float(run.launch_angle),
        inp["ground_drag"],
        inp["launch_height"],
        inp["gravity"],
        inp["contact_distance"],
    )
    rows_e.append(
        {
            "case": label,
            "s_p, package": f"{float(run.throw_distance):.6f}",
            "s_p, closed form": f"{closed_num(float(run.launch_speed), *args):.6f}",
            "V_p, package": f"{float(run.launch_speed):.6f}",
            "V_p, Searle from s_p": f"{searle_num(float(run.throw_distance), *args):.6f}",
        }
    )
clipped = throw(**dict(inputs_a, ground_drag=clipping_drag))
v_min, v_max = formulas.searle_speed_limits(float(onebox.throw_distance), inputs_b["ground_drag"])
solution(
    "Range plus slide, with $v_y = \\sqrt{V_{py}^2 + 2gh}$: "
    "$V_{px}(V_{py}+v_y)/g + (V_{px} - f_p v_y)^2/(2 f_p g)$. Over the common denominator "
    "$2 f_p g$ the terms $\\pm 2 f_p V_{px} v_y$ cancel, leaving "
    "$V_{px}^2 + 2 f_p V_{px}V_{py} + f_p^2 v_y^2 = (V_{px} + f_p V_{py})^2 + 2 f_p^2 g h$. "
    "So the stated formula is right (sympy: the difference simplifies to 0). Solved for the "
    "launch speed it is **Searle's formula**:\n\n"
    f"$$ V_p = {sp.latex(closed['Searle'])} $$\n\n"
    "with $x_L = 0$; its minimum over θ is at $\\tan\\theta = f_p$ (sympy: the slope of the "
    f"denominator there is {closed['slope of the denominator at tan(theta) = f_p']}), "
    f"$ {sp.latex(closed['least speed, x_L = h = 0'])} $ for $h = 0$, Searle's $v_{{min}}$; "
    "a launch at θ = 0 from the ground gives $v_{max} = \\sqrt{2 f_p g s}$. The package:\n\n"
    f"{md_table(pd.DataFrame(rows_e))}\n\n"
    "It is wrong when the slide is clipped, $V_{px} < f_p v_y$: the ground impact stops the "
    "pedestrian and the formula's slide term, a square, would count a backward slide as "
    f"forward. Appendix A's case with $f_p$ = {clipping_drag:g}: the package gives "
    f"{float(clipped.throw_distance):.3f} m (no slide), the closed form "
    f"{closed_num(float(clipped.launch_speed), float(clipped.launch_angle), clipping_drag, inputs_a['launch_height'], inputs_a['gravity'], inputs_a['contact_distance']):.3f} m. "  # noqa: E501
    "Note also that Searle's bounds give the *launch* speed: for Appendix B's "
    f"{float(onebox.throw_distance):.2f} m at "
    f"f_p = {inputs_b['ground_drag']:g}, {v_min:.2f} to {v_max:.2f} m/s (h = 0), and the "
    "vehicle's speed follows from the launch speed only through the impact model "
    "(exercise B: divide by $(1+e)m_c/(m_c+m_p)$)."
)

# %% [markdown]
# ### F. Why the fitted $\mu$ falls when the multibody launch angle rises
#
# The paper reports the fitted impulse ratio $f_{pc}$ of each MADYMO run. Why is a trend of
# $\mu$ with speed the same statement as a trend of the multibody launch angle, and how much
# $\mu$ is one degree of launch angle worth on the SUV's bonnet?

# %% jupyter={"source_hidden": true}
thetas = np.radians([15.5, 16.5, 17.5, 18.5, 19.5])
check_f_e = np.array([[0.0], [0.5], [1.0]])  # the launch angle is the same for each e
mu_of_theta = np.tan(gamma_a - thetas)
check_f = impact(
    inputs_a["vehicle_speed"],
    inputs_a["vehicle_mass"],
    inputs_a["pedestrian_mass"],
    gamma_a,
    check_f_e,
    mu_of_theta,
)
assert np.allclose(check_f.launch_angle, thetas, rtol=0, atol=1e-12)
solution(
    "Because $\\theta = \\gamma - \\arctan\\mu$ whatever $e$ (section 3), the fit's μ is fixed "
    "by the target launch angle alone: $\\mu = \\tan(\\gamma - \\theta)$. Any trend of μ is a "
    "trend of the MADYMO launch angle, read through that formula; it says nothing else about "
    f"the contact. On the SUV's bonnet (γ = {np.degrees(gamma_a):.1f}°), launch angles "
    f"{np.degrees(thetas[0]):.1f}° to {np.degrees(thetas[-1]):.1f}° need μ = "
    + ", ".join(f"{m:.3f}" for m in mu_of_theta)
    + f" (about {abs(np.diff(mu_of_theta).mean()):.3f} per degree); the package launches at "
    "exactly those angles for e = " + ", ".join(f"{e:g}" for e in check_f_e.ravel()) + " alike."
)

# %% [markdown]
# ### G. Why a three-target fit is "exact" (and why Table 1's is not)
#
# The fit has three parameters ($e$, $\mu$, $f_p$) and three targets (launch speed, launch
# angle, throw distance). Why does a zero residual say nothing about whether the model is
# right? Why then does Table 1's model launch speed differ from MADYMO's?

# %% jupyter={"source_hidden": true}
mu_g = np.tan(gamma_a - np.radians(targets[1]))
ends = impact(
    inputs_a["vehicle_speed"],
    inputs_a["vehicle_mass"],
    inputs_a["pedestrian_mass"],
    gamma_a,
    np.array([0.0, 1.0]),
    mu_g,
    float(suv.braking_impulse),
)
v0, v1 = (float(v) for v in ends.launch_speed)
e_needed = (targets[0] - v0) / (v1 - v0)  # the launch speed is linear in e
inside = fit_throw(v0 + 0.5 * (v1 - v0), targets[1], targets[2], **fixed_a)
solution(
    "The system is triangular. The angle fixes μ (exercise F): "
    f"μ = tan(γ − θ) = {mu_g:.4f}. With μ fixed, the launch speed is linear in $1 + e$ "
    f"(Eq 1): the package gives {v0:.3f} m/s at e = 0 and {v1:.3f} m/s at e = 1, so "
    f"{targets[0]:g} m/s "
    f"needs e = {e_needed:.3f}, **above the bound 1**. With e and μ fixed, the throw distance "
    "falls monotonically with $f_p$ and fixes it. Whenever the solution is inside the bounds "
    "the match is exact by construction, whatever the model: three equations, three unknowns. "
    "Table 1's is not, because e = 1 is not enough (its model row prints "
    f"{model_row['launch_speed_m_per_s']} m/s against MADYMO's {targets[0]:g}): the fit "
    "stops on the bound and trades the "
    f"speed against the angle ({fit.launch_speed:.2f} m/s at {fit.launch_angle_deg:.2f}°). "
    "A target speed "
    f"inside the reach, {v0 + 0.5 * (v1 - v0):.3f} m/s, is matched with a residual sum of "
    f"squares of {inside.residual_ssq:.1e} (e = {inside.restitution:.4f})."
)

# %% [markdown]
# ## Try it
#
# * Set `hand_digits` to 3: which steps of the hand calculation now miss the sheet's printed
#   value, and does the error bound still explain every difference?
# * In a scratch cell, `symbolic.critical_ratio().subs({S.P_B: 0, S.e: 1})`: why is the
#   critical ratio of an elastic contact half of $\tan\gamma$, and what does that say about the
#   SUV refit's $\mu$, compared with $\tan\gamma$ of its bonnet?
# * Redraw the SUV's impulse diagram at $e = 0.5$ (`diagrams.impact_diagram`): which arrows
#   change, and why does the launch angle not?
