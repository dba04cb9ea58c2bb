"""One open-model run, fully accounted: launch, throw, separation and momentum bookkeeping.

A run: build the MJCF (:mod:`.mjcf`), let the pedestrian stand for a fixed settle with the
vehicle away, place the vehicle at a measured gap from the nearest body part, give it the
impact speed and brake it at its deceleration from that moment on, and step until the
pedestrian's cg is at rest (or a time limit). Every step records the cg, the vehicle's speed,
which contacts are active and the impulses of the contacts and the brake.

Separation (the point-mass model's "launch") is not an event of a multibody run; two
definitions are reported, the first being the one the analysis uses:

``primary`` (default)
    End of the primary contact phase: the last step of vehicle-pedestrian contact before the
    first gap in contact longer than ``primary_gap_s`` (``settings.csv``).
``last_before_landing``
    The last vehicle-pedestrian contact before the first ground contact of a body part other
    than the feet.

Measures full-scale cadaver (PMHS) tests report, per run (issue 20.2):

``head_impact_time``
    Time from the first vehicle-pedestrian contact to the first contact of the head with the
    front (the UNECE GTR 9 DPPS definition of the head impact time, HIT), before the body's
    first landing; NaN if the head does not strike the front.
``head_wad``
    Wrap-around distance of that head strike: the length along the front's undeformed profile
    from the ground below the bumper face to the profile point nearest the contact point
    (:func:`pedthrow.multibody.fronts.wrap_around_distance`).
``head_impact_speed``
    Speed of the head's centre of mass relative to the vehicle at that step (m/s).
Trajectories
    With ``frames_every``, the head's centre of mass, T1 (the neck joint at the cervicale,
    the C7/T1 level) and the pelvis (the mid-hip joint centre) every 2 ms for the first
    0.5 s, and at every frame after, in the world and in the vehicle frame
    (``frames["points"]``; :func:`pedthrow.multibody.grid.frames_table`).

Flags (``RunResult.flags``): ``carry`` (the vehicle's speed fell below
``carry_speed_fraction`` of its impact speed during the primary contact: it (nearly)
stopped under the pedestrian, a carry
the point-mass model does not cover), ``launch_below_horizontal`` (primary launch angle
below 0), ``secondary_contact`` (vehicle contact again after the primary phase, before
landing), ``restrike`` (vehicle contact after landing), ``no_landing`` (no body part other
than the feet reaches the ground), ``no_separation`` (still in contact at ``max_time``: the
"separation" values are those of the last state), ``no_rest``, ``failed_to_stand``,
``penetration`` (deeper than ``penetration_flag_m`` into a part other than the compliant
windscreen), ``unstable`` (MuJoCo found the accelerations diverging even at a quarter of the
step: a diverged run is re-run at half its step, at most twice, unless the step was given).

Momentum bookkeeping (horizontal, at separation, from the vehicle's release at ``t = 0``)::

    m_c v_c0 - p_c(t_s) + J_brake  =  p_p(t_s) - p_p(0) - J_ground

(vehicle's loss of momentum less the braking impulse's magnitude, ``J_brake <= 0``, against the
pedestrian's momentum gain less the ground's impulse on the pedestrian). Each side is summed
from a different record (the vehicle's and the pedestrian's momenta, the brake force, the
ground contact forces), so the residual measures the simulation, not the bookkeeping.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from pedthrow.multibody.anthropometry import pedestrian as build_pedestrian
from pedthrow.multibody.fronts import front as build_front
from pedthrow.multibody.fronts import resolve_front_name, settings, wrap_around_distance
from pedthrow.multibody.mjcf import PED_ROOT, VEHICLE_ROOT, build_mjcf

__all__ = ["SEPARATIONS", "RunResult", "settings_digest", "simulate", "step_for_speed"]

SEPARATIONS = ("primary", "last_before_landing")
GRAVITY = 9.81
TRAJECTORY_POINTS = ("head_cg", "T1", "pelvis")  # head cg, neck joint (C7/T1), mid-hip joint
TRAJECTORY_EVERY_S = 0.002  # trajectory points kept this often for the first ...
TRAJECTORY_DENSE_S = 0.5  # ... seconds after the release (then at every frame)


def _mujoco():
    try:
        import mujoco
    except ImportError as exc:  # pragma: no cover
        raise ImportError(
            "the open multibody model needs the 'mujoco' package (pinned in requirements.lock)"
        ) from exc
    return mujoco


def settings_digest(timestep: float | None = None, extra: dict | None = None) -> str:
    """Short SHA-256 of the values (not the comments) of every file in ``data/multibody``, the
    timestep and any variation: which settings made a row of ``open_multibody.csv``."""
    from pedthrow.multibody.anthropometry import MB_DATA

    h = hashlib.sha256()
    for path in sorted(MB_DATA.glob("*.csv")):  # the values, not the # comment lines
        h.update(path.name.encode())
        lines = path.read_text(encoding="utf-8").splitlines()
        h.update("\n".join(ln for ln in lines if not ln.startswith("#")).encode())
    h.update(repr(timestep).encode())
    if extra:
        h.update(repr(sorted(extra.items())).encode())
    return h.hexdigest()[:12]


@dataclass
class RunResult:
    """Outputs of :func:`simulate` (SI units; angles in degrees where the name says so).

    ``launch_height`` and ``launch_position`` are the pedestrian cg's height at the primary
    separation and its horizontal travel from the first contact to it (m): the launch height
    h and contact distance x_L the point-mass fit uses (``alt_*``: at the alternative
    separation). ``head_impact_time`` (s), ``head_wad`` (m), ``head_impact_speed`` (m/s) and
    ``head_impact_part`` (the front part struck) are defined in the module's docstring.
    ``max_penetration`` (m) is the deepest vehicle-pedestrian contact penetration but for the
    3-D model's compliant windscreen, whose own (``windscreen_penetration``, m) is the glass
    giving by design and is not flagged. ``throw_lateral`` (m): the cg's sideways travel from
    first contact to rest (3-D; 0 in the planar model). ``model`` and ``struck_side``: which
    pedestrian model, and which side faced the vehicle ("" for the planar model).
    """

    vehicle: str
    pedestrian: str
    speed_kmh: float
    timestep: float
    model: str
    struck_side: str
    separation: str
    launch_speed: float
    launch_angle_deg: float
    throw_distance: float
    throw_lateral: float
    vehicle_speed_at_separation: float
    contact_time: float
    contact_distance: float
    peak_contact_force: float
    max_penetration: float
    windscreen_penetration: float
    separation_time: float
    launch_height: float
    launch_position: float
    head_impact_time: float
    head_wad: float
    head_impact_speed: float
    head_impact_part: str
    alt_launch_speed: float
    alt_launch_angle_deg: float
    alt_separation_time: float
    alt_vehicle_speed_at_separation: float
    alt_launch_height: float
    alt_launch_position: float
    vehicle_mass: float
    pedestrian_mass: float
    cg_height: float
    ble_height: float
    bonnet_angle_deg: float
    vehicle_decel_g: float
    vehicle_rest_position: float
    vehicle_momentum_loss: float
    braking_impulse: float
    pedestrian_momentum: float
    ground_impulse: float
    vehicle_contact_impulse: float
    momentum_residual: float
    flags: tuple[str, ...]
    mujoco_version: str
    settings_digest: str
    frames: dict = field(default_factory=dict, repr=False)

    def as_dict(self) -> dict:
        """Plain-JSON summary (the keys of ``pedthrow simulate --json``)."""
        d = asdict(self)
        d.pop("frames")
        d["flags"] = list(self.flags)
        return d


def _ids(m, mujoco):
    body = {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, i): i for i in range(m.nbody)}
    ped_root, veh_root = body[PED_ROOT], body[VEHICLE_ROOT]

    def under(b, root):
        while b not in (0, root):
            b = m.body_parentid[b]
        return b == root

    geom_kind = np.zeros(m.ngeom, dtype=int)  # 0 ground, 1 pedestrian, 2 vehicle
    foot = np.zeros(m.ngeom, dtype=bool)
    for g in range(m.ngeom):
        b = m.geom_bodyid[g]
        if under(b, ped_root):
            geom_kind[g] = 1
            foot[g] = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b).startswith("foot")
        elif under(b, veh_root):
            geom_kind[g] = 2
    return ped_root, veh_root, geom_kind, foot


def _place_vehicle(m, d, mujoco, geom_kind, gap) -> float:
    """Shift of the vehicle (m, along x) that leaves ``gap`` (m) between it and the nearest
    pedestrian part, measured by ``mj_geomDistance`` (exact for these convex geoms).

    The vehicle moves only along x, and the nearest points need not be level, so it is moved
    by the remaining distance until the measured gap is within 1e-7 m of ``gap`` (the distance
    falls by at most the shift, so this never overshoots).
    """
    qadr = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "vehicle_x")]
    q0 = float(d.qpos[qadr])
    fromto = np.zeros(6)
    vehicle_geoms = np.flatnonzero(geom_kind == 2)
    ped_geoms = np.flatnonzero(geom_kind == 1)
    for _ in range(200):
        mujoco.mj_forward(m, d)
        dist = min(
            mujoco.mj_geomDistance(m, d, int(gv), int(gp), 10.0, fromto)
            for gv in vehicle_geoms
            for gp in ped_geoms
        )
        if dist - gap < 1e-7:
            break
        d.qpos[qadr] += dist - gap
    shift = float(d.qpos[qadr]) - q0
    d.qpos[qadr] = q0
    mujoco.mj_forward(m, d)
    return shift


def _scaled_front(vehicle: str, stiffness_scale: float):
    """The front ``vehicle``, every part's stiffness and damping times ``stiffness_scale``."""
    fr = build_front(vehicle)
    if stiffness_scale != 1.0:
        fr = replace(
            fr,
            parts=tuple(
                replace(p, k=p.k * stiffness_scale, c=p.c * stiffness_scale) for p in fr.parts
            ),
        )
    return fr


@dataclass
class _Bodies:
    """Indices into one compiled model: roots, geoms and the vehicle's joint."""

    ped_root: int
    veh_root: int
    geom_kind: np.ndarray
    foot: np.ndarray
    veh_dof: int
    veh_qpos: int
    m_veh: float
    m_ped: float
    seg_names: list
    geom_ids: list
    part_geoms: list
    part_of_geom: dict
    head_geom: int
    head_body: int
    soft_geom: int

    @classmethod
    def of(cls, m, mujoco, fr, ped, compliant_windscreen: bool = False) -> _Bodies:
        ped_root, veh_root, geom_kind, foot = _ids(m, mujoco)
        joint = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "vehicle_x")
        seg_names = [sg.name for sg in ped.segments]
        part_geoms = [
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"front_{p.name}") for p in fr.parts
        ]
        head_geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "head")
        return cls(
            ped_root=ped_root,
            veh_root=veh_root,
            geom_kind=geom_kind,
            foot=foot,
            veh_dof=m.jnt_dofadr[joint],
            veh_qpos=m.jnt_qposadr[joint],
            m_veh=float(m.body_subtreemass[veh_root]),
            m_ped=float(m.body_subtreemass[ped_root]),
            seg_names=seg_names,
            geom_ids=[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n) for n in seg_names],
            part_geoms=part_geoms,
            part_of_geom={g: p.name for g, p in zip(part_geoms, fr.parts, strict=True)},
            head_geom=head_geom,
            head_body=int(m.geom_bodyid[head_geom]),
            soft_geom=(
                mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "front_windscreen")
                if compliant_windscreen
                else -1
            ),
        )


def _stand_and_release(m, d, mujoco, bodies: _Bodies, s: dict, dt: float, v0: float) -> bool:
    """Let the pedestrian stand for the fixed settle with the vehicle away, then place the
    vehicle at the gap with speed ``v0`` at ``t = 0``; False if the pedestrian's cg sank
    more than 2 cm while standing."""
    mujoco.mj_forward(m, d)
    cg0 = float(d.subtree_com[bodies.ped_root][2])
    for _ in range(round(s["settle_s"] / dt)):
        mujoco.mj_step(m, d)
    mujoco.mj_forward(m, d)
    stood = not cg0 - float(d.subtree_com[bodies.ped_root][2]) > 0.02
    d.qpos[bodies.veh_qpos] += _place_vehicle(m, d, mujoco, bodies.geom_kind, s["initial_gap_m"])
    d.qvel[bodies.veh_dof] = v0
    d.time = 0.0
    mujoco.mj_forward(m, d)
    return stood


class _Run:
    """The state of one run while it is stepped: the records, the impulses summed so far,
    the deepest penetration, the first head strike and the kept frames."""

    RECORDS = ("cgx", "cgy", "cgz", "vx", "vz", "vc", "xc", "pc", "pp", "jb", "jg", "jv", "fv")

    def __init__(self, n_max: int, dt: float, every, fr):
        self.rec = {k: np.full(n_max, np.nan) for k in self.RECORDS}
        self.veh_contact = np.zeros(n_max, dtype=bool)
        self.ground_body = np.zeros(n_max, dtype=bool)  # a non-foot part on the ground
        self.f6 = np.zeros(6)
        self.j_brake = self.j_ground = self.j_veh = 0.0
        self.max_pen = 0.0
        self.soft_pen = 0.0  # into the compliant windscreen's contact (3-D model)
        self.every = every
        self.dense = None if every is None else max(1, round(TRAJECTORY_EVERY_S / dt))
        self.frames = {"t": [], "segments": [], "vehicle_x": [], "points_t": [], "points": []}
        self.head = None  # the first head-front contact: (step, WAD, speed to the vehicle, part)
        self.fr = fr

    def record(self, n, m, d, b: _Bodies, dt) -> float:
        """Step ``n``'s cg, velocities, momenta and impulses so far (and frames); returns the
        vehicle's speed."""
        rec = self.rec
        rec["cgx"][n], rec["cgz"][n] = d.subtree_com[b.ped_root][0], d.subtree_com[b.ped_root][2]
        rec["cgy"][n] = d.subtree_com[b.ped_root][1]
        rec["vx"][n], rec["vz"][n] = (
            d.subtree_linvel[b.ped_root][0],
            d.subtree_linvel[b.ped_root][2],
        )
        vc = float(d.subtree_linvel[b.veh_root][0])
        rec["vc"][n], rec["xc"][n] = vc, float(d.qpos[b.veh_qpos])
        rec["pc"][n], rec["pp"][n] = b.m_veh * vc, b.m_ped * rec["vx"][n]
        rec["jb"][n], rec["jg"][n], rec["jv"][n] = self.j_brake, self.j_ground, self.j_veh
        every, frames = self.every, self.frames
        if every and n % every == 0:
            frames["t"].append(n * dt)
            frames["segments"].append(_geom_ends(m, d, b.geom_ids, b.part_geoms))
            frames["vehicle_x"].append(float(d.xpos[b.veh_root][0]))
        if every and (n % every == 0 or (n % self.dense == 0 and n * dt <= TRAJECTORY_DENSE_S)):
            frames["points_t"].append(n * dt)
            frames["points"].append(
                (
                    float(d.xpos[b.veh_root][0]),
                    *(
                        (float(p[0]), float(p[2]))
                        for p in (d.xipos[b.head_body], d.xpos[b.head_body], d.xpos[b.ped_root])
                    ),
                )
            )
        return vc

    def contacts(self, n, m, d, mujoco, b: _Bodies, dt, vc) -> None:
        """Sum step ``n``'s pedestrian contact impulses (vehicle, ground), its contact force
        with the vehicle, the penetration, and the first head strike."""
        fv = 0.0
        for i in range(d.ncon):
            c = d.contact[i]
            k1, k2 = b.geom_kind[c.geom1], b.geom_kind[c.geom2]
            if 1 not in (k1, k2):
                continue
            mujoco.mj_contactForce(m, d, i, self.f6)
            fw = c.frame.reshape(3, 3).T @ self.f6[:3]  # force on geom2 from geom1, world frame
            on_ped = fw if k2 == 1 else -fw
            other = k1 if k2 == 1 else k2
            if other == 2:
                self.veh_contact[n] = True
                self.j_veh += on_ped[0] * dt
                fv += float(np.linalg.norm(on_ped))
                g_veh = c.geom1 if k1 == 2 else c.geom2
                if int(g_veh) == b.soft_geom:  # the compliant windscreen gives by design
                    self.soft_pen = max(self.soft_pen, -float(c.dist))
                else:
                    self.max_pen = max(self.max_pen, -float(c.dist))
                if self.head is None and b.head_geom in (c.geom1, c.geom2):
                    x_veh = float(d.xpos[b.veh_root][0])
                    rel = d.subtree_linvel[b.head_body] - np.array([vc, 0.0, 0.0])
                    self.head = (
                        n,
                        wrap_around_distance(self.fr, float(c.pos[0]) - x_veh, float(c.pos[2])),
                        float(math.hypot(rel[0], rel[2])),
                        b.part_of_geom[int(g_veh)],
                    )
            else:
                self.j_ground += on_ped[0] * dt
                g_ped = c.geom2 if k2 == 1 else c.geom1
                if not b.foot[g_ped]:
                    self.ground_body[n] = True
        self.rec["fv"][n] = fv


def _step_until_rest(m, d, mujoco, b: _Bodies, run: _Run, s, dt, n_max, f_brake):
    """Step, braking the vehicle (constant deceleration while moving, never reversing it),
    until the pedestrian's cg has been at rest for ``rest_hold_s`` after a contact and the
    vehicle has stopped, or ``n_max`` steps, or the accelerations diverged; returns the last
    step and whether at rest."""
    rest_steps, hold = 0, round(s["rest_hold_s"] / dt)
    bad = mujoco.mjtWarning.mjWARN_BADQACC
    n = 0
    for n in range(n_max):
        mujoco.mj_step1(m, d)
        mujoco.mj_subtreeVel(m, d)
        vc = run.record(n, m, d, b, dt)
        # brake: constant deceleration while moving, never reversing the vehicle
        v_root = float(d.qvel[b.veh_dof])
        f = 0.0 if v_root <= 0 else max(f_brake, -b.m_veh * v_root / dt)
        d.qfrc_applied[b.veh_dof] = f
        mujoco.mj_step2(m, d)
        run.j_brake += f * dt
        run.contacts(n, m, d, mujoco, b, dt, vc)
        speed = math.hypot(run.rec["vx"][n], run.rec["vz"][n])
        contact_seen = run.veh_contact[: n + 1].any()
        rest_steps = rest_steps + 1 if (speed < s["rest_speed_m_per_s"] and contact_seen) else 0
        if rest_steps >= hold and abs(vc) < 1e-6:
            break
        if d.warning[bad].number:  # diverged (MuJoCo reset the state): stop here
            break
    return n, rest_steps >= hold


def step_for_speed(speed_m_per_s: float, ped, s: dict | None = None) -> float:
    """Integration step (s) of a run at ``speed_m_per_s``: ``settings.csv`` ``timestep_s``,
    shortened so that the vehicle travels at most ``max_travel_per_step_fraction`` of the
    pedestrian's thinnest limb or trunk capsule radius per step (a fast front cannot pass
    through a limb between two steps; the feet are left out: they stand below every front's
    bumper, ``fronts.csv`` ``bumper_bottom_m`` >= 0.2 m).

    ``dt = min(timestep_s, fraction * r_min / v)``, rounded down to 3 significant digits (so
    that the step, and the digest naming it, print exactly).
    """
    s = settings() if s is None else s
    r_min = min(seg.radius for seg in ped.segments if not seg.name.startswith("foot"))
    dt = min(s["timestep_s"], s["max_travel_per_step_fraction"] * r_min / speed_m_per_s)
    exponent = math.floor(math.log10(dt)) - 2
    return float(f"{math.floor(dt / 10.0**exponent) * 10.0**exponent:.3g}")


UNSTABLE_RETRIES = 2  # a run that diverges is re-run at half the step, at most this often


def _run_once(mujoco, fr, ped, s, dt, overrides, model, side, v0, t_max, frames_every) -> dict:
    """One run at step ``dt``: the flags, the bodies, the stepped run, its analysis and
    whether MuJoCo found the accelerations diverging (``unstable``: MuJoCo then resets the
    state, so the run's values are not the body's; flagged, and re-run by :func:`simulate`
    at a shorter step). MuJoCo's own warning text is kept off the terminal and out of a
    ``MUJOCO_LOG.TXT`` in the working folder; the flag says it."""
    xml = build_mjcf(fr, ped, timestep=dt, overrides=overrides, model=model, side=side or "left")
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    bodies = _Bodies.of(m, mujoco, fr, ped, compliant_windscreen=model == "3d")
    flags: list[str] = []
    previous = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(lambda message: None)
    try:
        if not _stand_and_release(m, d, mujoco, bodies, s, dt, v0):
            flags.append("failed_to_stand")
        n_max = round(t_max / dt) + 1
        every = None if frames_every is None else max(1, round(frames_every / dt))
        run = _Run(n_max, dt, every, fr)
        f_brake = -fr.decel_g * GRAVITY * bodies.m_veh
        last, at_rest = _step_until_rest(m, d, mujoco, bodies, run, s, dt, n_max, f_brake)
    finally:
        mujoco.set_mju_user_warning(previous)
    unstable = int(d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number) > 0
    if unstable:
        flags.append("unstable")
    if not at_rest:
        flags.append("no_rest")
    res = _analyse(
        run.rec, run.veh_contact, run.ground_body, last, dt, s, v0, bodies.m_veh, flags, run.head
    )
    return {"flags": flags, "bodies": bodies, "run": run, "res": res, "unstable": unstable}


def simulate(
    vehicle: str,
    pedestrian: str,
    speed_kmh: float,
    *,
    timestep: float | None = None,
    max_time: float | None = None,
    frames_every: float | None = None,
    stiffness_scale: float = 1.0,
    ground_friction: float | None = None,
    model: str = "3d",
    side: str = "left",
) -> RunResult:
    """Run the open multibody model for one vehicle front, pedestrian and impact speed.

    Parameters
    ----------
    vehicle : str
        A front of ``data/multibody/fronts.csv`` (``SUV``, ``average``, ``OneBox``,
        ``low-sedan``; ``sedan`` names ``low-sedan``).
    pedestrian : str
        A pedestrian of ``data/multibody/pedestrians.csv`` (``male50``, ``child6``,
        ``female5``, ``male95``).
    speed_kmh : float
        Vehicle speed at release, km/h, in [5, 80].
    timestep : float, optional
        Integration step, s, in [5e-5, 2e-3] (default :func:`step_for_speed`: the
        ``settings.csv`` step, shorter at high speed).
    max_time : float, optional
        Simulated time after the release, s (default ``settings.csv`` ``max_time_s``); a
        pedestrian not at rest by then is flagged ``no_rest`` and its throw distance is its
        position at that time.
    frames_every : float, optional
        If given, keep the world positions of every body's geom ends every ``frames_every``
        seconds (for drawing) in ``result.frames`` (x and z: the side view).
    stiffness_scale : float, optional
        Factor on every front part's spring stiffness and damping, in [0.1, 10] (a
        sensitivity study; 1 = ``fronts.csv``).
    ground_friction : float, optional
        Pedestrian-ground Coulomb friction, in [0.1, 1.5] (default ``settings.csv``).
    model : {"3d", "planar"}
        ``"3d"``: the pedestrian struck side-on, with the joints of ``joints_3d.csv``
        (default); ``"planar"``: the sagittal model struck from behind (the comparison).
    side : {"left", "right"}
        3-D model: the pedestrian's side facing the vehicle (ignored by the planar model).

    Returns
    -------
    RunResult
    """
    from pedthrow.model._validate import check
    from pedthrow.multibody.mjcf import MODELS, SIDES

    check("speed_kmh", speed_kmh, 5, 80, unit="km/h")
    if model not in MODELS:
        raise ValueError(f"model={model!r} is not one of {', '.join(MODELS)}")
    if side not in SIDES:
        raise ValueError(f"side={side!r} is not one of {', '.join(SIDES)}")
    side = side if model == "3d" else ""
    mujoco = _mujoco()
    s = settings()
    ped = build_pedestrian(pedestrian)
    v0 = speed_kmh / 3.6
    if timestep is None:
        dt = step_for_speed(v0, ped, s) if model == "3d" else float(s["timestep_s"])
    else:
        dt = float(check("timestep", timestep, 5e-5, 2e-3, unit="s"))
    t_max = float(
        s["max_time_s"] if max_time is None else check("max_time", max_time, 0.05, 30, unit="s")
    )
    if frames_every is not None:
        check("frames_every", frames_every, 0, lower_closed=False, unit="s")
    check("stiffness_scale", stiffness_scale, 0.1, 10)
    vehicle = resolve_front_name(vehicle)
    fr = _scaled_front(vehicle, stiffness_scale)
    overrides = {}
    if ground_friction is not None:
        overrides["ground_friction"] = float(check("ground_friction", ground_friction, 0.1, 1.5))
    variation = {k: v for k, v in overrides.items()}
    if stiffness_scale != 1.0:
        variation["stiffness_scale"] = float(stiffness_scale)
    if model == "3d":  # the model and side name a 3-D row's settings (planar: as before)
        variation.update(model=model, side=side)
    for retry in range(UNSTABLE_RETRIES + 1):
        state = _run_once(mujoco, fr, ped, s, dt, overrides, model, side, v0, t_max, frames_every)
        if not state["unstable"] or timestep is not None or retry == UNSTABLE_RETRIES:
            break
        dt = float(f"{dt / 2:.3g}")  # diverged: the same run at half the step
    flags, bodies, run, res = state["flags"], state["bodies"], state["run"], state["res"]
    m_veh, max_pen, frames, seg_names = bodies.m_veh, run.max_pen, run.frames, bodies.seg_names
    version = mujoco.__version__
    return RunResult(
        vehicle=vehicle,
        pedestrian=pedestrian,
        speed_kmh=float(speed_kmh),
        timestep=dt,
        model=model,
        struck_side=side,
        separation="primary",
        **res,
        max_penetration=max_pen,
        windscreen_penetration=run.soft_pen,
        vehicle_mass=m_veh,
        pedestrian_mass=bodies.m_ped,
        cg_height=float(ped.cg[2]),
        ble_height=fr.ble_height,
        bonnet_angle_deg=math.degrees(fr.bonnet_angle),
        vehicle_decel_g=fr.decel_g,
        flags=tuple(
            sorted(set(flags + (["penetration"] if max_pen > s["penetration_flag_m"] else [])))
        ),
        mujoco_version=version,
        settings_digest=settings_digest(dt, variation),
        frames={"segment_names": seg_names, "part_names": [p.name for p in fr.parts], **frames},
    )


def _geom_ends(m, d, geom_ids, part_geoms):
    """(x, z) of both ends of each pedestrian geom and of each front plate, world frame."""
    out = []
    for g in list(geom_ids) + list(part_geoms):
        c, rot = d.geom_xpos[g], d.geom_xmat[g].reshape(3, 3)
        if m.geom_type[g] == 2:  # sphere
            half = np.zeros(3)
        elif m.geom_type[g] == 6:  # box: along its local x
            half = rot[:, 0] * m.geom_size[g][0]
        else:  # capsule: along its local z
            half = rot[:, 2] * m.geom_size[g][1]
        a, b = c - half, c + half
        out.append((float(a[0]), float(a[2]), float(b[0]), float(b[2]), float(m.geom_size[g][0])))
    return out


def _steps(n: int, dt: float) -> float:
    """``n`` steps of ``dt`` in s, without the round-off of the product (a whole number of
    steps: 0.12, not 0.12000000000000001)."""
    return round(n * dt, 12)


def _analyse(rec, veh_contact, ground_body, last, dt, s, v0, m_veh, flags, head=None) -> dict:
    idx = np.flatnonzero(veh_contact[: last + 1])
    if idx.size == 0:
        raise RuntimeError("the vehicle never touched the pedestrian")
    k0 = int(idx[0])
    gap_steps = round(s["primary_gap_s"] / dt)
    breaks = np.flatnonzero(np.diff(idx) > gap_steps)
    k_end = int(idx[breaks[0]]) if breaks.size else int(idx[-1])
    ks = k_end + 1  # the state after the last contact step
    if ks > last:  # still in contact when the simulated time ran out
        ks = last
        flags.append("no_separation")
    landing = np.flatnonzero(ground_body[ks : last + 1])
    if landing.size:
        k_land = ks + int(landing[0])
        before = idx[idx < k_land]
        ka = int(before[-1]) + 1
        if (idx >= k_land).any():
            flags.append("restrike")  # the vehicle touches the pedestrian after landing
        if ((idx > ks) & (idx < k_land)).any():
            flags.append("secondary_contact")  # contact again after the primary phase
    else:
        flags.append("no_landing")
        ka = None
        k_land = last + 1
    if (rec["vc"][k0 : ks + 1] < s["carry_speed_fraction"] * v0).any():
        flags.append("carry")  # the vehicle stopped while the pedestrian was on it
    if head is not None and head[0] >= k_land:
        head = None  # the head first touches the vehicle after the body landed: no head strike

    def launch(k):
        vx, vz = rec["vx"][k], rec["vz"][k]
        return float(math.hypot(vx, vz)), float(math.degrees(math.atan2(vz, vx)))

    vp, th = launch(ks)
    if th < 0:
        flags.append("launch_below_horizontal")
    loss = m_veh * v0 - rec["pc"][ks]
    lhs = loss + rec["jb"][ks]
    rhs = rec["pp"][ks] - rec["pp"][0] - rec["jg"][ks]
    out = dict(
        launch_speed=vp,
        launch_angle_deg=th,
        throw_distance=float(rec["cgx"][last] - rec["cgx"][k0]),
        throw_lateral=float(rec["cgy"][last] - rec["cgy"][k0]),
        vehicle_speed_at_separation=float(rec["vc"][ks]),
        contact_time=_steps(ks - k0, dt),
        contact_distance=float(rec["xc"][ks] - rec["xc"][k0]),
        peak_contact_force=float(np.nanmax(rec["fv"][k0:ks])),
        separation_time=_steps(ks, dt),
        launch_height=float(rec["cgz"][ks]),
        launch_position=float(rec["cgx"][ks] - rec["cgx"][k0]),
        head_impact_time=math.nan if head is None else _steps(head[0] - k0, dt),
        head_wad=math.nan if head is None else head[1],
        head_impact_speed=math.nan if head is None else head[2],
        head_impact_part="" if head is None else head[3],
        vehicle_rest_position=float(rec["xc"][last] - rec["xc"][k0]),
        vehicle_momentum_loss=float(loss),
        braking_impulse=float(rec["jb"][ks]),
        pedestrian_momentum=float(rec["pp"][ks] - rec["pp"][0]),
        ground_impulse=float(rec["jg"][ks]),
        vehicle_contact_impulse=float(rec["jv"][ks]),
        momentum_residual=float(lhs - rhs),
    )
    if ka is None:
        out.update(
            alt_launch_speed=math.nan,
            alt_launch_angle_deg=math.nan,
            alt_separation_time=math.nan,
            alt_vehicle_speed_at_separation=math.nan,
            alt_launch_height=math.nan,
            alt_launch_position=math.nan,
        )
    else:
        va, tha = launch(ka)
        out.update(
            alt_launch_speed=va,
            alt_launch_angle_deg=tha,
            alt_separation_time=_steps(ka, dt),
            alt_vehicle_speed_at_separation=float(rec["vc"][ka]),
            alt_launch_height=float(rec["cgz"][ka]),
            alt_launch_position=float(rec["cgx"][ka] - rec["cgx"][k0]),
        )
    return out


def _finite_or_none(v):
    """``v`` with every non-finite float, at any depth of lists and dicts, replaced by None."""
    if isinstance(v, dict):
        return {k: _finite_or_none(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_finite_or_none(x) for x in v]
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def as_json(result: RunResult) -> str:
    """``result`` as indented strict JSON (NaN and infinities, at any depth, written as null)."""
    return json.dumps(_finite_or_none(result.as_dict()), indent=2, allow_nan=False)
