"""Disc levels and material constants from the data tables, converted to SI once."""

import csv
import dataclasses
import tomllib
from collections.abc import Iterable, Sequence
from importlib import resources

import numpy as np

from spine_mj.errors import InputError
from spine_mj.fe import disc, element, material, mesh, params, viscoelastic
from spine_mj.units import DEG, KPA, MM, MPA

LEVELS_FILE = "fe_disc_levels.csv"
MATERIALS_FILE = "fe_materials.toml"
FIBRE_CURVES_FILE = "fe_fibre_curves.csv"
FIBRE_REGIONS = ("anterior", "lateral", "posterior")
"""Circumferential annulus regions with their own tabulated fibre law (fe_fibre_curves.csv)."""
FIBRE_LAWS = ("linear", "tabulated")


@dataclasses.dataclass(frozen=True)
class Level:
    """Geometry of one disc level (SI)."""

    name: str
    width: float
    depth: float
    anterior_height: float
    posterior_height: float
    nucleus_area_ratio: float
    centre_height: float | None = None
    """Height at the disc centre [m] (domed upper endplate); None = flat (wedge) endplates."""

    @property
    def height(self) -> float:
        """Height of the slave point P1 above P2 [m] (the mesh's ``height``, no endplate).

        The centre height if domed, otherwise the mean of the rim heights.
        """
        if self.centre_height is not None:
            return self.centre_height
        return 0.5 * (self.anterior_height + self.posterior_height)

    @property
    def lumbar(self) -> bool:
        """True for an L level."""
        return self.name.startswith("L")


def _data(name: str):
    return resources.files("spine_mj.data").joinpath(name)


def levels() -> dict[str, Level]:
    """Every level of fe_disc_levels.csv."""
    out = {}
    with _data(LEVELS_FILE).open() as fh:
        for i, row in enumerate(csv.DictReader(fh), start=2):
            try:
                out[row["level"]] = Level(
                    row["level"],
                    float(row["width_mm"]) * MM,
                    float(row["depth_mm"]) * MM,
                    float(row["anterior_height_mm"]) * MM,
                    float(row["posterior_height_mm"]) * MM,
                    float(row["nucleus_area_ratio_1"]),
                    float(row["centre_height_mm"]) * MM if row.get("centre_height_mm") else None,
                )
            except (KeyError, ValueError) as exc:
                raise InputError(f"{LEVELS_FILE} row {i}: bad or missing field ({exc})") from exc
    return out


def level(name: str) -> Level:
    """One level by name, e.g. ``L4-L5``."""
    table = levels()
    if name not in table:
        raise InputError(f"disc level {name!r}: expected one of {sorted(table)}")
    return table[name]


def materials() -> dict:
    """The raw tables of fe_materials.toml (literature units)."""
    with _data(MATERIALS_FILE).open("rb") as fh:
        return tomllib.load(fh)


def fibre_curves(name: str = FIBRE_CURVES_FILE) -> dict[str, material.FibreCurve]:
    """The tabulated fibre laws of every annulus region (stress converted to Pa).

    Args:
        name: file name in spine_mj/data (columns region, strain_1, stress_MPa, source).

    Raises:
        InputError: unknown region, bad number, negative strain or stress, a curve that is not
            monotone or does not start at zero stress, or a region without a curve (the message
            names the file, row and field).
    """
    rows: dict[str, list[tuple[int, float, float]]] = {}
    with _data(name).open() as fh:
        for i, row in enumerate(csv.DictReader(fh), start=2):
            region = row.get("region")
            if region not in FIBRE_REGIONS:
                raise InputError(
                    f"{name} row {i} field region: {region!r}: expected one of {FIBRE_REGIONS}"
                )
            vals = []
            for key in ("strain_1", "stress_MPa"):
                try:
                    v = float(row[key])
                except (KeyError, TypeError, ValueError) as exc:
                    raise InputError(f"{name} row {i} field {key}: bad or missing ({exc})") from exc
                if not np.isfinite(v) or v < 0:
                    raise InputError(f"{name} row {i} field {key} = {v!r}: expected >= 0")
                vals.append(v)
            prev = rows.setdefault(region, [])
            if prev and not vals[0] > prev[-1][1]:
                raise InputError(
                    f"{name} row {i} field strain_1 = {vals[0]!r}: expected > {prev[-1][1]!r} "
                    f"(strictly increasing within region {region!r})"
                )
            if prev and vals[1] < prev[-1][2]:
                raise InputError(
                    f"{name} row {i} field stress_MPa = {vals[1]!r}: expected >= "
                    f"{prev[-1][2]!r} (non-decreasing, monotone curve of region {region!r})"
                )
            if not prev and vals[1] != 0:
                raise InputError(
                    f"{name} row {i} field stress_MPa = {vals[1]!r}: the first point of region "
                    f"{region!r} must have zero stress (end of the slack region)"
                )
            prev.append((i, vals[0], vals[1]))
    out = {}
    for region in FIBRE_REGIONS:
        pts = rows.get(region, [])
        if len(pts) < 2:
            raise InputError(f"{name}: region {region!r} needs at least 2 rows, found {len(pts)}")
        _, x, y = np.array(pts).T
        out[region] = material.pchip_curve(x, y * MPA)
    return out


def fibre_regions(m: mesh.Mesh, fb: dict) -> np.ndarray:
    """Annulus region of every element by the angle of its centroid about the disc centre.

    phi = atan2(y, x) (x anterior): |phi| <= anterior_limit_deg -> 0 (anterior),
    |phi| >= posterior_limit_deg -> 2 (posterior), else 1 (lateral); indices into FIBRE_REGIONS.
    """
    lo, hi = fb["anterior_limit_deg"], fb["posterior_limit_deg"]
    if not 0 < lo < hi < 180:
        raise InputError(
            f"{MATERIALS_FILE} [fibres] anterior_limit_deg = {lo!r}, posterior_limit_deg = "
            f"{hi!r}: expected 0 < anterior < posterior < 180"
        )
    c = m.nodes[m.hexes].mean(axis=1)
    phi = np.abs(np.degrees(np.arctan2(c[:, 1], c[:, 0])))
    return np.where(phi <= lo, 0, np.where(phi >= hi, 2, 1))


def disc_params(
    m: mesh.Mesh, table: dict | None = None, *, prepressure: float = 0.0, cervical: bool = False
):
    """Per-element constants of a disc mesh: nucleus, annulus + lamella fibres, endplates.

    Args:
        m: a mesh from :func:`spine_mj.fe.mesh.disc_mesh`.
        table: material tables (default: fe_materials.toml).
        prepressure: nucleus pre-pressure [Pa].
        cervical: a cervical disc: the [annulus], [nucleus] and [fibres] entries
            cervical_<key> replace <key>; otherwise (lumbar) the entries lumbar_<key> do.

    Returns:
        element.Params.
    """
    t = materials() if table is None else table
    ne = len(m.hexes)
    an, nu_, fb, ep = t["annulus"], t["nucleus"], t["fibres"], t["endplate"]
    prefix = _prefix(cervical)
    an, nu_ = _region(an, prefix), _region(nu_, prefix)
    a_c10, a_c01 = an["c10_MPa"] * MPA, an["c01_MPa"] * MPA
    a_k = 2 * (a_c10 + a_c01) / (1 - 2 * an["poisson_1"])
    n_c10, n_c01, n_k = nu_["c10_MPa"] * MPA, nu_["c01_MPa"] * MPA, nu_["bulk_modulus_MPa"] * MPA
    params.check(a_c10, a_c01, a_k, "annulus")
    params.check(n_c10, n_c01, n_k, "nucleus")
    e_c10, e_c01, e_k = params.from_young(ep["young_MPa"] * MPA, ep["poisson_1"])
    c10, c01, kappa = np.full(ne, a_c10), np.full(ne, a_c01), np.full(ne, a_k)
    p0 = np.zeros(ne)
    nuc, plate = m.element_sets["nucleus"], m.element_sets.get("endplate", np.zeros(0, int))
    c10[nuc], c01[nuc], kappa[nuc], p0[nuc] = n_c10, n_c01, n_k, prepressure
    c10[plate], c01[plate], kappa[plate] = e_c10, e_c01, e_k
    fb = _region(fb, prefix)
    frac, modulus, direction, ratio = _fibres(m, fb)
    law = fb.get("law", "linear")
    if law not in FIBRE_LAWS:
        raise InputError(f"{MATERIALS_FILE} [fibres] law = {law!r}: expected one of {FIBRE_LAWS}")
    if law == "linear":
        return element.Params(c10, c01, kappa, p0, frac, modulus, direction)
    curves = fibre_curves(fb.get("curves_file", FIBRE_CURVES_FILE))
    region = np.where(frac > 0, fibre_regions(m, fb), -1)
    return element.Params(
        c10,
        c01,
        kappa,
        p0,
        frac,
        modulus,
        direction,
        fibre_curve=region,
        fibre_scale=ratio,
        fibre_curves=tuple(curves[r] for r in FIBRE_REGIONS),
    )


def _prefix(cervical: bool) -> str:
    """Prefix of the entries that replace the common ones of [annulus], [nucleus], [fibres]."""
    return "cervical_" if cervical else "lumbar_"


REGIONAL_SECTIONS = ("annulus", "nucleus", "fibres")
"""Sections whose entries cervical_<key> / lumbar_<key> replace <key> for those levels."""


def unused_reason(
    table: dict, key: str, name: str, *, viscous: bool, endplate: bool, prepressure: bool = False
) -> str | None:
    """Why the entry ``section.entry`` does not change the disc of level ``name`` (None: it does).

    Follows :func:`disc_params` and :func:`build`: regional entries (``cervical_<key>``
    replaces ``<key>`` at the cervical levels, ``lumbar_<key>`` at the lumbar ones), the fibre
    law's own entries, and the sections a solve reads (``viscous``, ``endplate``, and the
    lumbar pre-pressure with ``prepressure``).
    """
    section, _, entry = key.partition(".")
    if section == "cylinder":
        return "[cylinder] is the co-simulation test cylinder's material (spine-mj cylinder)"
    if section == "prepressure" and not prepressure:
        return "the lumbar pre-pressure is that of disc-tables --table compression"
    if section == "viscoelastic" and not viscous:
        return "the solve is quasi-static (no viscoelasticity)"
    if section == "endplate" and not endplate:
        return "the disc has no endplate layers (--endplate adds them)"
    if section not in REGIONAL_SECTIONS:
        return None
    cervical = not level(name).lumbar
    mine, other = _prefix(cervical), _prefix(not cervical)
    kind = "cervical" if cervical else "lumbar"
    if entry.startswith(other):
        return f"{name} is a {kind} level; {entry} is for the {other[:-1]} levels"
    if not entry.startswith(mine) and mine + entry in table[section]:
        return f"{name} uses {section}.{mine}{entry} instead"
    base = entry.removeprefix(mine)
    if section == "fibres" and base == "spacing_mm":
        return "the smeared fibres use the volume fraction; the spacing only documents the rebar"
    if section == "fibres":
        law = _region(table["fibres"], mine).get("law", "linear")
        tabulated_only = ("curves_file", "anterior_limit_deg", "posterior_limit_deg")
        if (law == "linear" and base in tabulated_only) or (
            law == "tabulated" and base == "outer_modulus_MPa"
        ):
            return f"fibres.law is {law!r} at {name}"
    return None


def check_used(
    table: dict,
    keys: Iterable[str],
    names: Sequence[str],
    *,
    viscous: bool,
    endplate: bool,
    prepressure: bool = False,
    option: str = "--set",
) -> None:
    """Raise if an entry of ``keys`` changes none of the discs of the levels ``names``.

    Raises:
        InputError: naming the entry and why it has no effect (:func:`unused_reason`).
    """
    for key in keys:
        reasons = [
            unused_reason(
                table, key, n, viscous=viscous, endplate=endplate, prepressure=prepressure
            )
            for n in names
        ]
        if all(reasons):
            raise InputError(f"{option} {key}: has no effect here: {reasons[0]}")


def _region(tab: dict, prefix: str) -> dict:
    """A material table with every ``<prefix><key>`` entry in place of ``<key>``."""
    out = dict(tab)
    for key, value in tab.items():
        if key.startswith(prefix) and key[len(prefix) :] in tab:
            out[key[len(prefix) :]] = value
    return out


def _fibres(m: mesh.Mesh, fb: dict):
    """Rebar volume fraction, modulus, direction and radial stiffness factor of every element.

    Zero outside the lamellae; the factor runs linearly from inner_to_outer_ratio_1 (innermost
    lamella) to 1 (outermost) and scales the linear modulus or the tabulated law.
    """
    for key in ("outer_modulus_MPa", "volume_fraction_1", "spacing_mm"):
        if not fb[key] > 0:
            raise InputError(f"{MATERIALS_FILE} [fibres] {key} = {fb[key]!r}: expected > 0")
    if not fb["volume_fraction_1"] < 1:
        raise InputError(f"{MATERIALS_FILE} [fibres] volume_fraction_1: expected in (0, 1)")
    if not 0 < fb["inner_to_outer_ratio_1"] <= 1:
        raise InputError(f"{MATERIALS_FILE} [fibres] inner_to_outer_ratio_1: expected in (0, 1]")
    ne = len(m.hexes)
    frac, modulus, factor = np.zeros(ne), np.zeros(ne), np.zeros(ne)
    direction = m.circumferential.copy()
    lam = sorted((k for k in m.element_sets if k.startswith("lamella_")), key=lambda s: int(s[8:]))
    n = len(lam)
    for k, name in enumerate(lam):
        e = m.element_sets[name]
        s = k / max(n - 1, 1)  # 0 innermost, 1 outermost
        ratio = fb["inner_to_outer_ratio_1"] + (1 - fb["inner_to_outer_ratio_1"]) * s
        modulus[e] = ratio * fb["outer_modulus_MPa"] * MPA
        factor[e] = ratio
        beta = (fb["inner_angle_deg"] + (fb["outer_angle_deg"] - fb["inner_angle_deg"]) * s) * DEG
        frac[e] = fb["volume_fraction_1"]
        sign = 1.0 if k % 2 == 0 else -1.0
        direction[e] = np.cos(beta) * m.circumferential[e] + sign * np.sin(beta) * np.eye(3)[2]
    return frac, modulus, direction, factor


def prony(table: dict | None = None) -> viscoelastic.Prony:
    """The Prony series of fe_materials.toml [viscoelastic]."""
    v = (materials() if table is None else table)["viscoelastic"]
    return viscoelastic.Prony(np.asarray(v["ratio_1"], float), np.asarray(v["tau_s"], float))


def build(
    name: str,
    *,
    refinement: int = 1,
    n_layers: int = 8,
    endplate: bool = False,
    prepressure: float = 0.0,
    viscous: bool = True,
    shape: str = "kidney",
    backend: str = "superlu",
    tol: disc.Tolerances | None = None,
    table: dict | None = None,
) -> disc.Disc:
    """A ready FE disc of a named level (mesh, materials, Prony series).

    Args:
        name: ``C5-C6``, ``C6-C7``, ``L3-L4`` or ``L4-L5``.
        refinement: in-plane mesh refinement 1, 2, ...
        n_layers: element layers in height.
        endplate: add the 0.5 mm endplate layers.
        prepressure: nucleus pre-pressure [Pa].
        viscous: use the Prony series (otherwise purely hyperelastic).
        shape: ``kidney`` or ``ellipse``.
        backend: sparse factorisation backend.
        tol: Newton tolerances (default ``disc.Tolerances()``).
        table: material tables in the layout of fe_materials.toml (default: that file).
    """
    lv = level(name)
    t = materials() if table is None else table
    thick = t["endplate"]["thickness_mm"] * MM if endplate else 0.0
    m = mesh.disc_mesh(
        lv.width,
        lv.depth,
        lv.anterior_height,
        lv.posterior_height,
        nucleus_area_ratio=lv.nucleus_area_ratio,
        n_layers=n_layers,
        refinement=refinement,
        shape=shape,
        endplate_thickness=thick,
        centre_height=lv.centre_height,
    )
    prm = disc_params(m, t, cervical=not lv.lumbar)
    d = disc.Disc(
        m,
        prm,
        prony=prony(t) if viscous else viscoelastic.NONE,
        backend=backend,
        tol=tol or disc.Tolerances(),
    )
    return pressurize(d, prepressure) if prepressure else d


def pressurize(d: disc.Disc, target: float, *, rtol: float = 1e-3, max_iter: int = 8) -> disc.Disc:
    """Inflate the nucleus until its mean pressure with both endplates at rest is ``target``.

    The nucleus is nearly incompressible, so an initial pressure p0 in its volumetric energy
    mostly relaxes by a tiny expansion; p0 is therefore raised (secant iteration, the response is
    almost linear) until the equilibrium pressure is the target [Pa]. The rest state is committed
    (quasi-statically), so later solves start from the pressurised disc.
    """
    nuc = d.mesh.element_sets["nucleus"]
    p0, p_prev, f_prev = float(target), 0.0, 0.0
    for _ in range(max_iter):
        p0_arr = d.params.p0.copy()
        p0_arr[nuc] = p0
        d.params = dataclasses.replace(d.params, p0=p0_arr)
        sol = d.solve_motion(np.zeros(6), tangent=False)
        f = d.nucleus_pressure(sol)
        if abs(f - target) <= rtol * abs(target):
            d.commit(sol)
            return d
        slope = (f - f_prev) / (p0 - p_prev)
        p_prev, f_prev = p0, f
        p0 = p0 + (target - f) / slope
    raise InputError(f"nucleus pre-pressure {target!r} Pa could not be reached (p0 = {p0!r} Pa)")


def cylinder(
    radius: float,
    height: float,
    *,
    refinement: int = 1,
    n_layers: int = 8,
    backend: str = "superlu",
) -> disc.Disc:
    """The co-simulation test cylinder (fe_materials.toml [cylinder]: E 31,831 MPa, nu 0)."""
    c = materials()["cylinder"]
    m = mesh.cylinder_mesh(radius, height, refinement=refinement, n_layers=n_layers)
    prm = params.uniform(m, *params.from_young(c["young_MPa"] * MPA, c["poisson_1"]))
    return disc.Disc(m, prm, backend=backend)


def lumbar_prepressure(table: dict | None = None) -> float:
    """Nucleus pre-pressure of the seed's lumbar compression case [Pa].

    fe_materials.toml [prepressure] lumbar_kPa (or that entry of ``table``).
    """
    value = (materials() if table is None else table)["prepressure"]["lumbar_kPa"]
    if not value >= 0:
        raise InputError(f"{MATERIALS_FILE} [prepressure] lumbar_kPa = {value!r}: expected >= 0")
    return value * KPA
