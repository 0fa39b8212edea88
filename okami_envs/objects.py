"""Procedural object models, added straight to an ``MjSpec``.

Every builder takes sizes in metres and returns the root ``MjsBody``. Body frames: origin at the centre
of the object's footprint on its support surface (z = 0 is the bottom), +z up, +x the object's front.
Geom names are prefixed with the object name so that the renderer's segmentation can be mapped back
to objects.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from okami_envs.geometry import yaw_quat

BOX = mujoco.mjtGeom.mjGEOM_BOX
CYL = mujoco.mjtGeom.mjGEOM_CYLINDER
SPHERE = mujoco.mjtGeom.mjGEOM_SPHERE
CAPSULE = mujoco.mjtGeom.mjGEOM_CAPSULE
ELLIPSOID = mujoco.mjtGeom.mjGEOM_ELLIPSOID

Rgba = tuple[float, float, float, float]


def _ring(
    body: mujoco.MjsBody,
    name: str,
    radius_m: float,
    wall_m: float,
    z_lo_m: float,
    z_hi_m: float,
    rgba: Rgba,
    n_segments: int = 16,
    **geom_kw,
) -> None:
    """A thin-walled tube between heights ``z_lo_m`` and ``z_hi_m`` made of box segments, centred on
    the body's z axis with outer radius ``radius_m``."""
    r_mid = radius_m - wall_m / 2
    half_chord = r_mid * np.tan(np.pi / n_segments) + 1e-4
    for k in range(n_segments):
        a = 2 * np.pi * k / n_segments
        body.add_geom(
            name=f"{name}_wall{k}",
            type=BOX,
            size=[wall_m / 2, half_chord, (z_hi_m - z_lo_m) / 2],
            pos=[r_mid * np.cos(a), r_mid * np.sin(a), (z_lo_m + z_hi_m) / 2],
            quat=yaw_quat(a),
            rgba=list(rgba),
            **geom_kw,
        )


@dataclass(frozen=True)
class BowlSize:
    radius_m: float = 0.075
    height_m: float = 0.05
    wall_m: float = 0.006


def add_bowl(spec: mujoco.MjSpec, name: str, size: BowlSize, rgba: Rgba, mass_kg: float = 0.25) -> mujoco.MjsBody:
    """An open cylindrical bowl (flat bottom, thin walls) on a free joint."""
    body = spec.worldbody.add_body(name=name)
    body.add_freejoint(name=f"{name}_joint")
    body.add_geom(
        name=f"{name}_bottom",
        type=CYL,
        size=[size.radius_m, size.wall_m / 2, 0],
        pos=[0, 0, size.wall_m / 2],
        rgba=list(rgba),
    )
    _ring(body, name, size.radius_m, size.wall_m, size.wall_m + 0.001, size.height_m, rgba, n_segments=20)
    _set_mass(body, mass_kg)
    return body


@dataclass(frozen=True)
class BottleSize:
    radius_m: float = 0.022
    height_m: float = 0.12
    wall_m: float = 0.004
    opening_radius_m: float = 0.0145  # radius of the hole in the lid (grains are 4.5 mm spheres)


# Collision bits for the salt bottle. The hand must see a solid, thick-walled bottle (a thin box wall is
# easily penetrated by a finger, which then ejects the grains), while the grains must see a hollow one.
# So the bottle has a solid outer cylinder that collides with everything but grains, and thin inner
# parts for the grains:  collide(a, b) = (a.contype & b.conaffinity) or (b.contype & a.conaffinity).
# Grains never touch the robot (a palm pressed into the shell would otherwise hold them inside); every
# other surface (table, bowl, clutter) gets GRAIN_BIT in its conaffinity, see ``catch_grains``. Those
# surfaces therefore meet the inner parts too, where they lie flush with the shell (the bottom disc rests
# on the table beside the shell's base); the robot never does. Inner parts that meet grains alone
# (contype 0) poured fewer grains into the bowl, so this stays as it is.
GRAIN_BIT = 2
SOLID_SHELL = {"contype": 4, "conaffinity": 1}
GRAIN_ONLY = {"contype": GRAIN_BIT, "conaffinity": GRAIN_BIT, "condim": 1}
"""A bottle's inside: the grains slide on it without friction (a grain's own ``condim`` is 1 too, and a
pair takes the larger of its geoms' ``condim``), see :func:`add_grains`; the table, bowl and clutter meet
it too (above), the robot does not."""
GRAIN = {"contype": GRAIN_BIT, "conaffinity": GRAIN_BIT}


def catch_grains(model: mujoco.MjModel, robot_body_ids: np.ndarray) -> None:
    """Let grains land on every colliding geom that is not part of the robot (done after compile)."""
    ids = np.flatnonzero((model.geom_contype & 1).astype(bool) & ~np.isin(model.geom_bodyid, robot_body_ids))
    model.geom_conaffinity[ids] |= GRAIN_BIT
    # MuJoCo's broad phase filters on per-body masks (the OR over each body's geoms) computed at compile
    # time; keep them in step.
    model.body_conaffinity[np.unique(model.geom_bodyid[ids])] |= GRAIN_BIT


def add_salt_bottle(
    spec: mujoco.MjSpec, name: str, size: BottleSize, rgba: Rgba, lid_rgba: Rgba, mass_kg: float = 0.12
) -> mujoco.MjsBody:
    """A hollow bottle: bottom disc, tube wall, and a lid with a round opening (an annulus of boxes),
    so that loose grains inside pour out when it is tilted. A site ``{name}_lid`` marks the lid centre.

    Contacts: to the hands the bottle is a solid cylinder (``{name}_shell``, not drawn); to the table,
    bowl and clutter that cylinder and the inner parts flush with it; to grains the hollow tube (see
    ``SOLID_SHELL`` / ``GRAIN_ONLY``)."""
    body = spec.worldbody.add_body(name=name)
    body.add_freejoint(name=f"{name}_joint")
    body.add_geom(
        name=f"{name}_shell",
        type=CYL,
        size=[size.radius_m, size.height_m / 2, 0],
        pos=[0, 0, size.height_m / 2],
        friction=[1.5, 0.01, 0.001],
        condim=4,
        group=3,
        rgba=[0, 0, 0, 0],
        density=0.0,
        **SOLID_SHELL,
    )
    body.add_geom(
        name=f"{name}_bottom",
        type=CYL,
        size=[size.radius_m, size.wall_m / 2, 0],
        pos=[0, 0, size.wall_m / 2],
        rgba=list(rgba),
        **GRAIN_ONLY,
    )
    _ring(
        body,
        name,
        size.radius_m,
        size.wall_m,
        size.wall_m + 0.001,
        size.height_m - size.wall_m,
        rgba,
        n_segments=12,
        **GRAIN_ONLY,
    )
    # Lid: an annulus from the opening to the outer radius, approximated by radial boxes.
    n = 10
    lid_w = size.radius_m - size.opening_radius_m
    r_mid = size.opening_radius_m + lid_w / 2
    for k in range(n):
        a = 2 * np.pi * k / n
        body.add_geom(
            name=f"{name}_lid{k}",
            type=BOX,
            size=[lid_w / 2, r_mid * np.tan(np.pi / n) + 1e-3, size.wall_m / 2],
            pos=[r_mid * np.cos(a), r_mid * np.sin(a), size.height_m - size.wall_m / 2],
            quat=yaw_quat(a),
            rgba=list(lid_rgba),
            **GRAIN_ONLY,
        )
    body.add_site(name=f"{name}_lid", pos=[0, 0, size.height_m], size=[0.005, 0, 0], group=3)
    _set_mass(body, mass_kg)
    return body


GRAIN_RADIUS_M: float = 0.0045


def add_grains(spec: mujoco.MjSpec, prefix: str, n: int, rgba: Rgba) -> list[mujoco.MjsBody]:
    """``n`` loose salt grains: small spheres that translate freely and do not turn (placed inside their
    container at reset, each by :func:`place_grain`).

    They slide without friction on each other and on the bottle's inside (``condim`` 1 on both sides of
    those contacts) and grip everything else (the bowl, the table: a pair takes the larger ``condim``):
    with friction, 20 grains jammed in the bottle's tube under elliptic cones kept the solver near its
    iteration limit, 10× the physics time of a whole episode (``benchmarks/salt_physics_probe.py``).
    Three slide joints (world x, y, z) rather than a free joint: a frictionless sphere's spin moves
    nothing but itself, and its three rotational degrees of freedom were 60 of the salt scene's 170,
    most of the Newton solver's cost per substep (its Hessian is factorised over every degree of
    freedom). On the bowl and the table a grain slides to rest instead of rolling."""
    grains = []
    for i in range(n):
        b = spec.worldbody.add_body(name=f"{prefix}{i}", pos=[0, 0, -1.0 - 0.02 * i])
        for axis, a in zip(np.eye(3), "xyz", strict=True):
            b.add_joint(name=f"{prefix}{i}_{a}", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=axis.tolist())
        b.add_geom(
            name=f"{prefix}{i}_geom",
            type=SPHERE,
            size=[GRAIN_RADIUS_M, 0, 0],
            mass=0.001,
            rgba=list(rgba),
            friction=[0.3, 0.005, 0.0001],
            condim=1,
            **GRAIN,
        )
        grains.append(b)
    return grains


def place_grain(model: mujoco.MjModel, data: mujoco.MjData, body_id: int, pos_world_m: np.ndarray) -> None:
    """Put grain ``body_id`` (of :func:`add_grains`) at ``pos_world_m`` (3,), at rest: its three slide joints
    hold its offset from where the body was parked. A body without those three joints raises ``ValueError``."""
    j0, nj = int(model.body_jntadr[body_id]), int(model.body_jntnum[body_id])
    if nj != 3 or any(int(model.jnt_type[j0 + k]) != mujoco.mjtJoint.mjJNT_SLIDE for k in range(3)):
        raise ValueError(
            f"body {model.body(body_id).name!r} is not a grain of add_grains: it has {nj} joint(s), "
            "expected 3 slide joints (world x, y, z)"
        )
    adr = model.jnt_qposadr[model.body_jntadr[body_id]]
    vadr = model.jnt_dofadr[model.body_jntadr[body_id]]
    data.qpos[adr : adr + 3] = np.asarray(pos_world_m, dtype=np.float64) - model.body_pos[body_id]
    data.qvel[vadr : vadr + 3] = 0.0


HANDLE_PROTRUSION_M: float = 0.028
"""How far the drawer handle's front sticks out of the drawer front (a hand pushing the drawer meets it first)."""


@dataclass(frozen=True)
class CabinetSize:
    width_m: float = 0.32  # along the cabinet's y
    depth_m: float = 0.26  # along the cabinet's x (front is +x... see add_cabinet)
    height_m: float = 0.22
    wall_m: float = 0.012


def add_cabinet(
    spec: mujoco.MjSpec, name: str, size: CabinetSize, rgba: Rgba, drawer_rgba: Rgba, handle_rgba: Rgba
) -> mujoco.MjsBody:
    """A fixed cabinet with one drawer on a slide joint ``{name}_drawer_slide`` (metres, 0 = closed,
    positive = open). The cabinet's front faces its local +x; the drawer opens along +x. A site
    ``{name}_drawer_front`` marks the centre of the drawer's front face (the push point)."""
    body = spec.worldbody.add_body(name=name)
    w, d, h, t = size.width_m / 2, size.depth_m / 2, size.height_m, size.wall_m
    rgba_l = list(rgba)
    body.add_geom(name=f"{name}_top", type=BOX, size=[d, w, t / 2], pos=[0, 0, h - t / 2], rgba=rgba_l)
    body.add_geom(name=f"{name}_base", type=BOX, size=[d, w, t / 2], pos=[0, 0, t / 2], rgba=rgba_l)
    body.add_geom(name=f"{name}_back", type=BOX, size=[t / 2, w, h / 2], pos=[-d + t / 2, 0, h / 2], rgba=rgba_l)
    for s, side in ((-1, "right"), (1, "left")):
        body.add_geom(
            name=f"{name}_{side}", type=BOX, size=[d, t / 2, h / 2], pos=[0, s * (w - t / 2), h / 2], rgba=rgba_l
        )
    # The drawer: a box open at the top, front flush with the cabinet front when closed.
    gap = 0.003
    dw, dd, dh = w - t - gap, d - t / 2 - gap, (h - 2 * t - 2 * gap) / 2
    drawer = body.add_body(name=f"{name}_drawer", pos=[t / 2, 0, t + gap + dh])
    drawer.add_joint(
        name=f"{name}_drawer_slide",
        type=mujoco.mjtJoint.mjJNT_SLIDE,
        axis=[1, 0, 0],
        range=[0.0, 0.9 * size.depth_m],
        damping=25.0,
        frictionloss=1.0,
        armature=0.05,
        solref_limit=[0.005, 1.0],  # a drawer that does not coast on after a push nor bounce off its stop
    )
    dr = list(drawer_rgba)
    drawer.add_geom(
        name=f"{name}_drawer_front", type=BOX, size=[t / 2, dw + gap, dh + gap], pos=[dd - t / 2, 0, 0], rgba=dr
    )
    drawer.add_geom(name=f"{name}_drawer_rear", type=BOX, size=[t / 2, dw, dh], pos=[-dd + t / 2, 0, 0], rgba=dr)
    drawer.add_geom(name=f"{name}_drawer_floor", type=BOX, size=[dd, dw, t / 4], pos=[0, 0, -dh + t / 4], rgba=dr)
    for s, side in ((-1, "right"), (1, "left")):
        drawer.add_geom(
            name=f"{name}_drawer_{side}", type=BOX, size=[dd, t / 4, dh], pos=[0, s * (dw - t / 4), 0], rgba=dr
        )
    drawer.add_geom(
        name=f"{name}_drawer_handle",
        type=CAPSULE,
        size=[0.008, 0.05, 0],
        pos=[dd + HANDLE_PROTRUSION_M - 0.008, 0, 0.0],
        quat=[0.7071068, 0.7071068, 0, 0],
        rgba=list(handle_rgba),
    )
    spec.add_exclude(bodyname1=name, bodyname2=f"{name}_drawer")  # the slide joint keeps it in place
    drawer.add_site(name=f"{name}_drawer_front", pos=[dd, 0, 0], size=[0.005, 0, 0], group=3)
    drawer.add_geom(
        name=f"{name}_drawer_mass",
        type=BOX,
        size=[0.01, 0.01, 0.01],
        mass=0.5,
        contype=0,
        conaffinity=0,
        group=3,
        rgba=[0, 0, 0, 0],
    )
    return body


@dataclass(frozen=True)
class LaptopSize:
    width_m: float = 0.30  # along the laptop's y
    depth_m: float = 0.18  # along its x; the lid is as long
    base_m: float = 0.02  # base thickness
    lid_m: float = 0.008  # lid thickness


LID_FRICTION_NM: float = 0.28
"""Dry friction of the laptop's hinge (N·m). Gravity's torque on the default lid (0.35 kg, 18 cm) is
0.31 N·m × |cos θ|: the hinge holds the lid wherever it is left between ≈ 25° and the 130° stop (creeping
< 0.3° a second: MuJoCo's friction loss is a soft constraint, made as stiff as the 2 ms step allows), as
a laptop's hinge does, and a lid let go of below ≈ 25° falls shut. A hand at the lid's free edge
overcomes it with ≈ 1.6 N."""


def add_laptop(
    spec: mujoco.MjSpec,
    name: str,
    size: LaptopSize,
    base_rgba: Rgba,
    lid_rgba: Rgba,
    screen_rgba: Rgba,
    keys_rgba: Rgba,
    lid_mass_kg: float = 0.35,
) -> mujoco.MjsBody:
    """A fixed laptop: a base (keyboard on top) and a lid on a hinge ``{name}_lid_hinge`` along the base's
    back top edge (radians, 0 = closed onto the base, π/2 = upright, more = tilted back), held at its
    angle by friction. The laptop's front faces its local +x. Sites: ``{name}_hinge`` on the hinge axis
    (centre), ``{name}_lid_top`` at the centre of the lid's free edge."""
    body = spec.worldbody.add_body(name=name)
    d, w, tb, tl = size.depth_m / 2, size.width_m / 2, size.base_m, size.lid_m
    body.add_geom(name=f"{name}_base", type=BOX, size=[d, w, tb / 2], pos=[0, 0, tb / 2], rgba=list(base_rgba))
    body.add_geom(
        name=f"{name}_keys",
        type=BOX,
        size=[0.45 * d, 0.85 * w, 0.0008],
        pos=[-0.15 * d, 0, tb],
        rgba=list(keys_rgba),
        contype=0,
        conaffinity=0,
    )
    body.add_site(name=f"{name}_hinge", pos=[-d, 0, tb], size=[0.005, 0, 0], group=3)
    lid = body.add_body(name=f"{name}_lid", pos=[-d, 0, tb])
    lid.add_joint(
        name=f"{name}_lid_hinge",
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0, -1, 0],  # positive angles lift the free edge (+x when closed) up
        range=[0.0, np.deg2rad(130.0)],
        damping=0.2,
        frictionloss=LID_FRICTION_NM,
        solref_friction=[0.004, 1.0],  # twice the 2 ms physics step: the stiffest stable friction
        armature=0.005,
        solref_limit=[0.005, 1.0],
    )
    lid.add_geom(
        name=f"{name}_lid", type=BOX, size=[d, w, tl / 2], pos=[d, 0, tl / 2], rgba=list(lid_rgba), mass=lid_mass_kg
    )
    lid.add_geom(  # the screen, on the lid's inner face (which lies on the keyboard when closed)
        name=f"{name}_screen",
        type=BOX,
        size=[d - 0.012, w - 0.012, 0.0006],
        pos=[d + 0.004, 0, -0.0004],
        rgba=list(screen_rgba),
        contype=0,
        conaffinity=0,
    )
    lid.add_site(name=f"{name}_lid_top", pos=[2 * d, 0, tl / 2], size=[0.005, 0, 0], group=3)
    spec.add_exclude(bodyname1=name, bodyname2=f"{name}_lid")  # the hinge's lower limit keeps it on the base
    return body


@dataclass(frozen=True)
class ToySize:
    length_m: float = 0.13  # nose to tail
    mass_kg: float = 0.06


PLUSH = {"friction": [1.5, 0.02, 0.001], "condim": 4}
"""Contact of a plush toy: grippy (friction 1.5 with torsional friction, as the bottle's shell). MuJoCo's
default contact softness: a softer toy (a 30 ms time constant, a 4 mm impedance ramp) let the Inspire's
light thumb links go unstable when they pressed it on the table."""


def add_plush_toy(spec: mujoco.MjSpec, name: str, size: ToySize, rgba: Rgba, accent_rgba: Rgba) -> mujoco.MjsBody:
    """A plush puppy lying on its belly, on a free joint: a compound of ellipsoids, capsules and spheres
    (body, head, snout, floppy ears, four stubby legs, tail); its nose points along local +x. All proportions
    are fractions of ``size.length_m``: it is 0.46 of it across (legs) and 0.5 of it high (ears)."""
    s = size.length_m
    body = spec.worldbody.add_body(name=name)
    body.add_freejoint(name=f"{name}_joint")

    def geom(part: str, gtype: mujoco.mjtGeom, gsize: list[float], colour: Rgba, **kw) -> None:
        body.add_geom(name=f"{name}_{part}", type=gtype, size=[v * s for v in gsize], rgba=list(colour), **PLUSH, **kw)

    geom("body", ELLIPSOID, [0.34, 0.22, 0.2], rgba, pos=[0, 0, 0.21 * s])
    geom("head", SPHERE, [0.19, 0, 0], rgba, pos=[0.38 * s, 0, 0.3 * s])
    geom("snout", ELLIPSOID, [0.09, 0.1, 0.075], accent_rgba, pos=[0.56 * s, 0, 0.26 * s])
    geom("tail", SPHERE, [0.07, 0, 0], accent_rgba, pos=[-0.36 * s, 0, 0.28 * s])
    for k, side in ((1, "left"), (-1, "right")):
        geom(f"{side}_ear", ELLIPSOID, [0.06, 0.05, 0.13], accent_rgba, pos=[0.36 * s, k * 0.17 * s, 0.3 * s])
        for end, x in (("front", 0.2), ("back", -0.2)):
            geom(
                f"{side}_{end}_leg",
                CAPSULE,
                [0.08, 0, 0],
                rgba,
                fromto=[x * s, k * 0.1 * s, 0.08 * s, (x + 0.12) * s, k * 0.15 * s, 0.08 * s],
            )
    _set_mass(body, size.mass_kg)
    return body


@dataclass(frozen=True)
class BasketSize:
    depth_m: float = 0.18  # along its x (towards the robot when placed facing it)
    width_m: float = 0.26  # along its y
    height_m: float = 0.08
    wall_m: float = 0.008


def _open_box(
    body: mujoco.MjsBody,
    name: str,
    depth_m: float,
    width_m: float,
    height_m: float,
    wall_m: float,
    rgba: Rgba,
    rim_rgba: Rgba | None = None,
) -> None:
    """An open box's geoms on ``body``, its frame at the floor's centre: a floor and four walls (front/back
    across its x ends, left/right along it), each wall followed by a visual rim band along its top when
    ``rim_rgba`` is given."""
    d, w, h, t = depth_m / 2, width_m / 2, height_m, wall_m
    body.add_geom(name=f"{name}_floor", type=BOX, size=[d, w, t / 2], pos=[0, 0, t / 2], rgba=list(rgba))
    walls = [  # side, half size, centre; the rim thickens the wall's thin axis
        ("front", [t / 2, w], [d - t / 2, 0], 0),
        ("back", [t / 2, w], [-(d - t / 2), 0], 0),
        ("left", [d - t, t / 2], [0, w - t / 2], 1),
        ("right", [d - t, t / 2], [0, -(w - t / 2)], 1),
    ]
    for side, half, (x, y), thin in walls:
        body.add_geom(name=f"{name}_{side}", type=BOX, size=[*half, h / 2], pos=[x, y, h / 2], rgba=list(rgba))
        if rim_rgba is not None:
            rim = list(half)
            rim[thin] += 0.002
            body.add_geom(
                name=f"{name}_{side}_rim",
                type=BOX,
                size=[*rim, 0.008],
                pos=[x, y, h - 0.008],
                rgba=list(rim_rgba),
                contype=0,
                conaffinity=0,
                density=0.0,
            )


def inside_open_box(
    points_world_m: np.ndarray,
    pos_world_m: np.ndarray,
    R_world_box: np.ndarray,
    depth_m: float,
    width_m: float,
    height_m: float,
    wall_m: float,
) -> np.ndarray:
    """(N,) which of ``points_world_m`` (N, 3) lie in the inner volume of an open box built by
    :func:`_open_box` (a basket, a shopping bag) whose floor centre is at ``pos_world_m`` and turned by
    ``R_world_box``: inside its walls, above its floor (5 mm of slack), below its rim."""
    local = (points_world_m - pos_world_m) @ R_world_box
    return (
        (np.abs(local[:, 0]) < depth_m / 2 - wall_m)
        & (np.abs(local[:, 1]) < width_m / 2 - wall_m)
        & (local[:, 2] > wall_m - 0.005)
        & (local[:, 2] < height_m)
    )


def add_basket(
    spec: mujoco.MjSpec, name: str, size: BasketSize, rgba: Rgba, rim_rgba: Rgba, mass_kg: float = 0.5
) -> mujoco.MjsBody:
    """An open rectangular basket on a free joint: a floor, four walls and a rim band along their tops."""
    body = spec.worldbody.add_body(name=name)
    body.add_freejoint(name=f"{name}_joint")
    _open_box(body, name, size.depth_m, size.width_m, size.height_m, size.wall_m, rgba, rim_rgba)
    _set_mass(body, mass_kg)
    return body


@dataclass(frozen=True)
class SnackBagSize:
    length_m: float = 0.13  # seal to seal, along its x
    width_m: float = 0.056  # along its y
    thickness_m: float = 0.045  # filled with air: a pillow, not a slab
    mass_kg: float = 0.15

    @property
    def pillow_half_length_m(self) -> float:
        """The pillow's half length (its ellipsoid's semi-axis along x): the seals take the rest."""
        return 0.42 * self.length_m


SNACK_FOIL = {"friction": [2.5, 0.02, 0.001], "condim": 4}
"""Contact of a snack bag's foil: grippy enough for the Inspire's fingers to hold it across, with
torsional friction so that it does not spin in the hand. A real bag gives under the fingers and is held
over a patch; this rigid pillow is touched at a point per finger, and at 1.5 it squirted out of the
closing hand on a third of the scripted grasps."""


def add_snack_bag(spec: mujoco.MjSpec, name: str, size: SnackBagSize, rgba: Rgba, seal_rgba: Rgba) -> mujoco.MjsBody:
    """A sealed snack bag lying flat, on a free joint: an air-filled pillow (an ellipsoid) with a crimped seal
    across each end (thin boxes at half its thickness) and a label band round its middle (visual only)."""
    L, W, H = size.length_m, size.width_m, size.thickness_m
    body = spec.worldbody.add_body(name=name)
    body.add_freejoint(name=f"{name}_joint")
    body.add_geom(
        name=f"{name}_pillow",
        type=ELLIPSOID,
        size=[size.pillow_half_length_m, W / 2, H / 2],
        pos=[0, 0, H / 2],
        rgba=list(rgba),
        **SNACK_FOIL,
    )
    for k, end in ((1, "front"), (-1, "back")):
        body.add_geom(
            name=f"{name}_{end}_seal",
            type=BOX,
            size=[0.04 * L, 0.45 * W, 0.002],
            pos=[k * 0.46 * L, 0, H / 2],
            rgba=list(seal_rgba),
            **SNACK_FOIL,
        )
    body.add_geom(
        name=f"{name}_label",
        type=ELLIPSOID,
        size=[0.12 * L, W / 2 + 0.001, H / 2 + 0.001],
        pos=[0, 0, H / 2],
        rgba=list(seal_rgba),
        contype=0,
        conaffinity=0,
        density=0.0,
    )
    _set_mass(body, size.mass_kg)
    return body


def snack_bag_footprint(size: SnackBagSize, n: int) -> np.ndarray:
    """(n, 3) points spread evenly over the inside of a bag's outline (the ellipse of its pillow, its seals
    left out: flat foil), in its mid-plane, in the bag's frame (m): a sunflower spiral, so that every env
    scores the same points."""
    a, b = size.pillow_half_length_m, size.width_m / 2
    k = np.arange(n) + 0.5
    r = np.sqrt(k / n)
    phi = k * np.pi * (3.0 - np.sqrt(5.0))
    return np.stack([a * r * np.cos(phi), b * r * np.sin(phi), np.full(n, size.thickness_m / 2)], axis=1)


@dataclass(frozen=True)
class PlateSize:
    radius_m: float = 0.105
    height_m: float = 0.016  # table to the plate's top face
    foot_radius_share: float = 0.6


def add_plate(
    spec: mujoco.MjSpec, name: str, size: PlateSize, rgba: Rgba, rim_rgba: Rgba, mass_kg: float = 0.35
) -> mujoco.MjsBody:
    """A flat plate on a free joint: a foot ring under a disc whose top face is ``size.height_m`` above the
    table, and a coloured rim band round the disc's edge (visual only)."""
    r, h = size.radius_m, size.height_m
    foot_h = 0.4 * h
    body = spec.worldbody.add_body(name=name)
    body.add_freejoint(name=f"{name}_joint")
    body.add_geom(
        name=f"{name}_foot",
        type=CYL,
        size=[size.foot_radius_share * r, foot_h / 2, 0],
        pos=[0, 0, foot_h / 2],
        rgba=list(rgba),
    )
    body.add_geom(
        name=f"{name}_disc", type=CYL, size=[r, (h - foot_h) / 2, 0], pos=[0, 0, (h + foot_h) / 2], rgba=list(rgba)
    )
    _ring(
        body,
        f"{name}_rim",
        r + 0.001,
        0.012,
        h - 0.002,
        h + 0.0005,
        rim_rgba,
        n_segments=24,
        contype=0,
        conaffinity=0,
        density=0.0,
    )
    _set_mass(body, mass_kg)
    return body


@dataclass(frozen=True)
class ShoppingBagSize:
    depth_m: float = 0.20  # along its x (towards the robot when placed facing it); the flap is as long
    width_m: float = 0.26  # along its y
    height_m: float = 0.15
    wall_m: float = 0.006
    handle_width_m: float = 0.11  # the handle's bar, along y
    handle_height_m: float = 0.06  # the bar's axis above the flap
    handle_at: float = 0.65  # where the handle stands on the flap: this share of its length from the hinge


FLAP_STIFFNESS_NM_PER_RAD: float = 0.2
"""The flap's spring towards closed (N·m per radian, rest angle 0): like a folded paper bag's mouth, it
falls shut when let go. At the 75° a hand holds it open the spring gives 0.26 N·m, 1.6 N at the handle,
about what the hand carries when it lifts a snack bag."""
FLAP_OPEN_MAX_DEG: float = 110.0
HANDLE_STIFFNESS_NM_PER_RAD: float = 0.05
"""The handle's spring towards standing square to the flap: stiff enough to keep its 15 g upright (it sags
< 0.1 rad), soft enough to turn in a hand that lifts the flap without turning (0.07 N·m at 80°)."""


def add_shopping_bag(
    spec: mujoco.MjSpec,
    name: str,
    size: ShoppingBagSize,
    rgba: Rgba,
    flap_rgba: Rgba,
    handle_rgba: Rgba,
    flap_mass_kg: float = 0.06,
) -> mujoco.MjsBody:
    """A fixed shopping bag standing on the table: a floor and four walls, its mouth closed by a flap on a
    hinge ``{name}_flap_hinge`` along the back wall's top edge (radians, 0 = lying on the mouth, positive
    lifts its front edge), sprung shut (``FLAP_STIFFNESS_NM_PER_RAD``). A U-shaped handle (a bar across the
    bag on two posts, body ``{name}_handle``) stands on the flap (``size.handle_at``) on a hinge of its own
    (``{name}_handle_hinge``, sprung square to the flap), so a hand lifting it need not turn as the flap
    swings. Sites: ``{name}_hinge`` on the flap's hinge axis (centre), ``{name}_handle_pivot`` on the
    handle's hinge axis (centre), ``{name}_handle`` at the bar's centre."""
    d, w, h = size.depth_m / 2, size.width_m / 2, size.height_m
    body = spec.worldbody.add_body(name=name)
    _open_box(body, name, size.depth_m, size.width_m, size.height_m, size.wall_m, rgba)
    body.add_site(name=f"{name}_hinge", pos=[-d, 0, h], size=[0.005, 0, 0], group=3)
    flap = body.add_body(name=f"{name}_flap", pos=[-d, 0, h])
    flap.add_joint(
        name=f"{name}_flap_hinge",
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0, -1, 0],  # positive angles lift the front edge (+x when closed) up
        range=[0.0, np.deg2rad(FLAP_OPEN_MAX_DEG)],
        stiffness=FLAP_STIFFNESS_NM_PER_RAD,
        springref=0.0,
        damping=0.03,
        armature=0.002,
        solref_limit=[0.005, 1.0],
    )
    tf = 0.004
    flap.add_geom(name=f"{name}_flap", type=BOX, size=[d, w, tf / 2], pos=[d, 0, tf / 2], rgba=list(flap_rgba))
    pivot_x = size.handle_at * 2 * d
    flap.add_site(name=f"{name}_handle_pivot", pos=[pivot_x, 0, tf], size=[0.004, 0, 0], group=3)
    _set_mass(flap, flap_mass_kg)
    handle = flap.add_body(name=f"{name}_handle", pos=[pivot_x, 0, tf])
    handle.add_joint(
        name=f"{name}_handle_hinge",
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0, -1, 0],
        range=[-np.deg2rad(120.0), np.deg2rad(30.0)],
        stiffness=HANDLE_STIFFNESS_NM_PER_RAD,
        springref=0.0,
        damping=0.005,
        armature=0.0005,
    )
    bar_r, post_r, hw, arm = 0.01, 0.005, size.handle_width_m / 2, size.handle_height_m
    handle.add_geom(
        name=f"{name}_handle_bar",
        type=CAPSULE,
        size=[bar_r, 0, 0],
        fromto=[0, -hw, arm, 0, hw, arm],
        rgba=list(handle_rgba),
    )
    for k in (-1, 1):
        handle.add_geom(
            name=f"{name}_handle_post_{'left' if k > 0 else 'right'}",
            type=CAPSULE,
            size=[post_r, 0, 0],
            fromto=[0, k * hw, 0, 0, k * hw, arm],
            rgba=list(handle_rgba),
        )
    handle.add_site(name=f"{name}_handle", pos=[0, 0, arm], size=[0.005, 0, 0], group=3)
    _set_mass(handle, 0.015)
    spec.add_exclude(bodyname1=name, bodyname2=f"{name}_flap")  # the hinge's lower limit keeps it on the mouth
    return body


def add_distractor(spec: mujoco.MjSpec, name: str, kind: str, half_extent_m: np.ndarray, rgba: Rgba) -> mujoco.MjsBody:
    """A clutter object on a free joint: ``kind`` in {'box', 'cylinder', 'sphere'}. ``half_extent_m`` is
    (hx, hy, hz); cylinders use hx as radius, spheres hx as radius."""
    body = spec.worldbody.add_body(name=name)
    body.add_freejoint(name=f"{name}_joint")
    hx, hy, hz = (float(v) for v in half_extent_m)
    if kind == "box":
        body.add_geom(name=f"{name}_geom", type=BOX, size=[hx, hy, hz], pos=[0, 0, hz], rgba=list(rgba), density=300)
    elif kind == "cylinder":
        body.add_geom(name=f"{name}_geom", type=CYL, size=[hx, hz, 0], pos=[0, 0, hz], rgba=list(rgba), density=300)
    elif kind == "sphere":
        body.add_geom(name=f"{name}_geom", type=SPHERE, size=[hx, 0, 0], pos=[0, 0, hx], rgba=list(rgba), density=300)
    else:
        raise ValueError(f"unknown distractor kind {kind!r}; valid: 'box', 'cylinder', 'sphere'")
    return body


def _set_mass(body: mujoco.MjsBody, mass_kg: float) -> None:
    """Give every geom of ``body`` the same density so that the body weighs ``mass_kg``."""
    geoms = [g for g in body.geoms if g.density != 0.0]
    vol = 0.0
    for g in geoms:
        if g.type == BOX:
            vol += 8 * g.size[0] * g.size[1] * g.size[2]
        elif g.type == CYL:
            vol += np.pi * g.size[0] ** 2 * 2 * g.size[1]
        elif g.type == SPHERE:
            vol += 4 / 3 * np.pi * g.size[0] ** 3
        elif g.type == ELLIPSOID:
            vol += 4 / 3 * np.pi * g.size[0] * g.size[1] * g.size[2]
        elif g.type == CAPSULE:  # a half length from ``fromto`` where given (NaN-led when not)
            ends = np.asarray(g.fromto, dtype=float)
            half = 0.5 * np.linalg.norm(ends[3:] - ends[:3]) if np.all(np.isfinite(ends)) else g.size[1]
            vol += np.pi * g.size[0] ** 2 * 2 * half + 4 / 3 * np.pi * g.size[0] ** 3
    for g in geoms:
        g.density = mass_kg / vol
