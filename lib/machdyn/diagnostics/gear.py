"""Gear diagnosis in one call: :func:`diagnose_gear`.

From the tooth counts and the input speed alone: the spectrum's GMF families and their
shaft-rate sidebands, the shafts' time-synchronous averages (TSA) with the gear condition
indicators of :mod:`machdyn.signal` (FM0, FM4, M6A, M8A, NA4, NB4, SER), ghost components
(synchronous lines at non-mesh orders, e.g. from the index wheel of the gear-cutting machine)
and hunting-tooth components.

Hunting tooth (Randall, *Vibration-based Condition Monitoring*, Wiley 2011, Sect. 2.2.1):
a pinion of ``z1`` and a gear of ``z2`` teeth with ``g = gcd(z1, z2)`` return to the same
tooth pair every ``z2 / g`` pinion revolutions; the hunting-tooth frequency is
``f_HT = GMF g / (z1 z2) = f_1 g / z2``. A fault of one pinion tooth meeting one gear tooth
repeats at ``f_HT``: in a TSA over the hunting cycle (``z2 / g`` pinion revolutions) it holds
orders that are multiples neither of ``z2 / g`` (pinion-synchronous) nor of ``z1 / g``
(gear-synchronous).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from math import gcd

import numpy as np
import pandas as pd

from machdyn.errors import MachdynInputError
from machdyn.signal import (SpectralLine, angle_resample, averaged_amplitude_spectrum,
                            catalogue_tolerances_hz, find_labelled_peaks, gear_condition_indicators,
                            gear_line_catalogue, gear_train, label_frequencies, local_floor, mains_lines, na4, nb4,
                            regular_orders, time_synchronous_average)

from ._evidence import (ambiguous_families, line_evidence, nearer_line, noise_line_threshold_db,
                        peaks_frame, welch_degrees_of_freedom,
                        unexplained_frame)
from ._input import require_duration, require_sample_rate, resolve_signal

__all__ = ["GearDiagnosis", "diagnose_gear", "hunting_tooth_hz"]


def hunting_tooth_hz(pinion_shaft_hz: float, z_pinion: int, z_gear: int) -> float:
    """Hunting-tooth frequency ``f_1 gcd(z1, z2) / z2``, Hz (module docstring)."""
    return float(pinion_shaft_hz) * gcd(int(z_pinion), int(z_gear)) / int(z_gear)


@dataclass
class GearDiagnosis:
    """Result of :func:`diagnose_gear`.

    Attributes
    ----------
    mesh : pandas.DataFrame
        One row per stage: ``family`` (``GMF1``...), ``gmf_hz``, ``teeth``,
        ``harmonics_found`` (k of ``k GMF`` detected), ``prominence_db`` of ``GMF×1``,
        ``sidebands_found`` (labels), ``n_sidebands_found``, ``sideband_shafts`` (which
        shafts modulate), ``hunting_tooth_hz``, ``hunting_db`` (hunting-only energy of the
        hunting-cycle TSA over its noise expectation, dB; NaN if fewer than 2 cycles),
        ``hunting_verdict`` (``present`` when ``hunting_db >= detect_db``, else ``absent``,
        ``"record too short"``).
    gears : pandas.DataFrame
        One row per gear: ``gear`` (``stage1 driver``...), ``teeth``, ``shaft``,
        ``shaft_hz``, ``n_revolutions`` of its shaft's TSA, and ``FM0``, ``FM4``, ``M6A``,
        ``M8A``, ``NA4``, ``NB4``, ``SER`` (NA4/NB4 over an ensemble of 4 consecutive blocks
        of revolutions, latest last).
    ghosts : pandas.DataFrame
        Synchronous lines of each shaft's TSA at orders that are not regular (shaft orders
        1-3, any mesh harmonic of a gear on that shaft +- ``n_sidebands``): ``shaft``,
        ``order``, ``frequency_hz``, ``amplitude``, ``prominence_db`` over the median of the
        TSA order spectrum, ``expected`` (listed in ``ghost_orders``), ``coincides_with``
        (catalogue lines at that frequency, e.g. ``mains×2`` for order 4 of a 25 Hz shaft:
        then it is not a ghost).
    lines : pandas.DataFrame
        Every catalogue line looked for (label, family, kind, frequency, found, dB,
        ambiguous_with).
    peaks, unexplained : pandas.DataFrame
        All spectrum peaks above ``detect_db`` labelled; the unexplained ones ranked.
    train : GearTrain
        Shaft rates and mesh frequencies.
    freqs_hz, amplitude, floor : ndarray
        The averaged amplitude spectrum and its running-median floor.
    tsa : dict
        Shaft name -> :class:`machdyn.signal.TSAResult`.
    resolution_hz : float
    mains_hz : float or None
    rule : str
    """

    mesh: pd.DataFrame
    gears: pd.DataFrame
    ghosts: pd.DataFrame
    lines: pd.DataFrame
    peaks: pd.DataFrame
    unexplained: pd.DataFrame
    train: object
    freqs_hz: np.ndarray = field(repr=False)
    amplitude: np.ndarray = field(repr=False)
    floor: np.ndarray = field(repr=False)
    tsa: dict = field(default_factory=dict, repr=False)
    resolution_hz: float = float("nan")
    mains_hz: float | None = None
    rule: str = ""

    def to_frame(self) -> pd.DataFrame:
        """The per-stage mesh table (:attr:`mesh`)."""
        return self.mesh


def _shaft_names(n: int) -> list[str]:
    return ["f_in"] + [f"f_s{i}" for i in range(1, n - 1)] + ["f_out"]


def _samples_per_rev(sig, shaft_hz, top_order, what):
    need = 2 * int(top_order) + 2
    n = 1 << int(np.ceil(np.log2(need)))
    limit = int(np.floor(sig.fs_hz / shaft_hz))
    if n > limit:
        n = limit - (limit % 2)
    if n < need:
        raise MachdynInputError(
            f"sampled at {sig.fs_hz:.6g} Hz, too slowly for the TSA of {what}: orders up to "
            f"{top_order} at {shaft_hz:.6g} rev/s need a sample rate of at least "
            f"{need * shaft_hz:.6g} Hz", file=sig.source, field="fs_hz",
            fix="record faster, or ask for fewer mesh harmonics (n_harmonics)")
    return n


def _without_orders(x, orders):
    """Revolution(s) at equal angles with the given orders removed (exact for a TSA)."""
    if not len(orders):
        return x
    spec = np.fft.rfft(x, axis=-1)
    spec[..., np.asarray(orders, dtype=int)] = 0.0
    return np.fft.irfft(spec, n=np.shape(x)[-1], axis=-1)


def _hunting(sig, f_pinion, z1, z2, gmf, n_harmonics):
    g = gcd(z1, z2)
    f_ht = f_pinion * g / z2
    n_cycles = int(np.floor(sig.x.size / sig.fs_hz * f_ht))
    if n_cycles < 2:
        return f_ht, float("nan"), f"record too short: needs {2 / f_ht:.3g} s (2 hunting cycles)"
    n_c = min(int(np.floor(sig.fs_hz / f_ht)), 2 * int(np.ceil((n_harmonics + 1) * gmf / f_ht)) + 2)
    n_c -= n_c % 2
    res = angle_resample(sig.x, sig.fs_hz, samples_per_rev=n_c, speed_hz=f_ht)
    revs = res.revolutions
    avg = revs.mean(axis=0)
    var_avg = float(np.var(revs - avg, axis=0, ddof=0).mean()) / max(revs.shape[0] - 1, 1)
    spec = np.fft.rfft(avg - avg.mean())
    orders = np.arange(spec.size)
    p_pin, p_gear = z2 // g, z1 // g
    hunt = (orders > 0) & (orders % p_pin != 0) & (orders % p_gear != 0)
    if n_c % 2 == 0:
        hunt[-1] = False
    # Parseval: mean square of the hunting-only part = sum 2 |X_k|^2 / N^2 over its orders
    p_hunt = float(np.sum(2 * np.abs(spec[hunt]) ** 2) / n_c ** 2)
    p_noise = var_avg * np.count_nonzero(hunt) / (n_c / 2)
    return f_ht, float(10 * np.log10(max(p_hunt, 1e-300) / max(p_noise, 1e-300))), ""


def _line_threshold_db(freqs_hz, ev, dof, detect_db, false_alarm, n_lines) -> float:
    """The level a mesh line must reach over the floor to count as found (dB)."""
    if false_alarm is None:
        return float(detect_db)
    n_bins = int(np.count_nonzero(np.abs(freqs_hz - ev["frequency_hz"]) <= ev["tolerance_hz"]))
    return max(float(detect_db),
               noise_line_threshold_db(n_bins, dof, float(false_alarm) / max(n_lines, 1)))


def diagnose_gear(recording, teeth, speed: float | None = None, *, channel: str | None = None,
                  fs_hz: float | None = None, tolerance_rel: float = 0.005,
                  n_harmonics: int = 3, n_sidebands: int = 3, shaft_harmonics: int = 5,
                  resolution_hz: float | None = None, min_averages: int = 4,
                  mains_hz: float | None = None, mains_harmonics: int = 4,
                  detect_db: float = 6.0, false_alarm: float | None = 0.01,
                  ghost_orders: dict | None = None, ghost_db: float = 20.0) -> GearDiagnosis:
    """Diagnose a gear train from one vibration record: mesh families, TSA indicators, ghosts.

    Parameters
    ----------
    recording : Recording, str, Path or array_like
        The record (with ``fs_hz`` for a bare array). A tach channel of the recording is used
        for the input shaft's TSA; the other shafts use the constant speed.
    teeth : (int, int) or sequence of (int, int)
        Tooth counts (driver, driven) per stage, input first.
    speed : float, optional
        Input shaft speed, rev/s; default the recording's.
    channel, fs_hz
        As in :func:`machdyn.diagnostics.diagnose_bearing`.
    tolerance_rel : float
        Speed tolerance relative to each line's order (default 0.005; gears do not slip,
        so only the speed uncertainty enters): a line at ``f`` matches within
        ``df + tolerance_rel f``.
    n_harmonics, n_sidebands, shaft_harmonics : int
        GMF harmonics, sideband orders per side, shaft harmonics in the catalogue.
    resolution_hz : float, optional
        Spectrum bin width, Hz (default: slowest shaft rate / 8).
    min_averages : int
        Fewest spectrum segments the record must give.
    mains_hz : {50, 60}, optional
        Label the supply family (stated).
    mains_harmonics : int
        Mains harmonics in the catalogue (default 4: electromagnetic forces of a motor sit at
        1-4 x mains; higher ones would collide with every shaft harmonic of a 25 Hz shaft).
    detect_db : float
        A line counts as found at this level over the running-median floor (dB,
        ``20 log10``), the least level whatever ``false_alarm`` gives; also the
        hunting-tooth threshold (dB, power).
    false_alarm : float or None
        Probability that a record of noise only shows any mesh line or sideband of the
        catalogue as found (default 0.01; ``None``: ``detect_db`` alone). Split evenly over
        the catalogue's mesh lines (Bonferroni); each line's level is
        :func:`machdyn.diagnostics._evidence.noise_line_threshold_db` for the bins of its
        tolerance window and the Welch average's degrees of freedom, or ``detect_db`` if
        higher (column ``threshold_db`` of ``lines``).
    ghost_orders : dict, optional
        Shaft name (``"f_in"``...) -> orders where ghosts are expected (e.g. the index-wheel
        tooth count of the hobbing machine); listed with ``expected=True`` and added to the
        spectrum catalogue as family ``"ghost"``.
    ghost_db : float
        Level over the TSA order-spectrum median for an unexpected ghost (default 20 dB).

    Returns
    -------
    GearDiagnosis

    Notes
    -----
    A mesh line or sideband is *found* when the largest spectrum bin within its tolerance
    stands at its threshold (``detect_db``, or the ``false_alarm`` level) over the floor
    and lies in the window of no line of another family (another mesh, a shaft harmonic,
    mains) and is not nearer (in tolerance units) to another
    line of any family: otherwise it is listed as ambiguous. Indicators:
    :func:`machdyn.signal.gear_condition_indicators` on the TSA of the gear's own shaft with
    its tooth count as mesh order. In a multi-stage train the other gear on the same shaft is
    regular there too: its mesh harmonics and first sidebands are removed from that TSA
    before this gear's indicators (its own regular orders are kept).

    Raises
    ------
    MachdynInputError
        Sampled too slowly for the GMF harmonics and sidebands or for the TSA orders; record
        too short for ``resolution_hz``; bad tooth counts; no speed; ``false_alarm`` not in
        (0, 1).
    """
    if false_alarm is not None and not 0.0 < float(false_alarm) < 1.0:
        raise MachdynInputError(f"false_alarm = {false_alarm!r} is not a probability in (0, 1)",
                                field="false_alarm",
                                fix="give e.g. 0.01, or None for the fixed detect_db level")
    sig = resolve_signal(recording, channel=channel, speed_hz=speed, fs_hz=fs_hz)
    stages = [tuple(teeth)] if np.ndim(teeth) == 1 else [tuple(s) for s in teeth]
    train = gear_train(sig.speed_hz, stages)
    names = _shaft_names(len(train.shaft_hz))
    n_h, n_sb = int(n_harmonics), int(n_sidebands)
    f_top = n_h * max(train.mesh_hz) + n_sb * max(train.shaft_hz)
    require_sample_rate(sig, f_top, what=f"{n_h} GMF harmonics with {n_sb} sidebands",
                        field="fs_hz")
    res = min(train.shaft_hz) / 8 if resolution_hz is None else float(resolution_hz)
    nseg = require_duration(sig, res, min_averages, what="the gear spectrum")
    spec = averaged_amplitude_spectrum(sig.x, sig.fs_hz, segment_length=nseg, overlap=0.5,
                                       window="hann")
    f, a, df = spec.freqs_hz, spec.amplitude, spec.resolution_hz
    dof = welch_degrees_of_freedom(spec.n_averages, spec.segment_length,
                                   spec.segment_length - spec.segment_length // 2, "hann")
    floor = local_floor(a, max(21, int(round(4 * max(train.shaft_hz) / df))))

    catalogue = gear_line_catalogue(train, n_harmonics=n_h, n_sidebands=n_sb,
                                    shaft_harmonics=shaft_harmonics)
    if mains_hz is not None:
        catalogue += mains_lines(mains_hz, int(mains_harmonics))
    ghost_orders = ghost_orders or {}
    for nm, orders in ghost_orders.items():
        if nm not in names:
            raise MachdynInputError(f"unknown shaft {nm!r} in ghost_orders", field="ghost_orders",
                                    fix=f"use one of {', '.join(names)}")
        fj = train.shaft_hz[names.index(nm)]
        catalogue += [SpectralLine(int(o) * fj, f"ghost {nm}×{int(o)}", "ghost") for o in orders]
    rel = {"*": float(tolerance_rel), "mains": 0.002}
    tols = catalogue_tolerances_hz(catalogue, df, rel)
    lines_only, tl = list(catalogue), list(tols)

    line_rows, mesh_rows = [], []
    hunting = {}
    n_mesh_lines = sum(ln.family.startswith("GMF") for ln in catalogue)
    for i, gmf in enumerate(train.mesh_hz):
        fam = f"GMF{i + 1}"
        evs = []
        for ln, t in zip(catalogue, tols):
            if ln.family != fam:
                continue
            ev = line_evidence(f, a, floor, ln, t)
            ev["ambiguous_with"] = ambiguous_families(ev["found_hz"], fam, lines_only, tl)
            nearer = nearer_line(ev["found_hz"], ln, lines_only, tl)
            if nearer is not None:            # the bin belongs to a nearer line of any family
                ev["ambiguous_with"].append(f"nearer {nearer}")
            evs.append(ev)
        for ev in evs:
            ev["threshold_db"] = _line_threshold_db(f, ev, dof, detect_db, false_alarm,
                                                    n_mesh_lines)
        det = [ev for ev in evs if not ev["ambiguous_with"]
               and np.nan_to_num(ev["prominence_db"], nan=-np.inf) >= ev["threshold_db"]]
        line_rows += [dict(ev, ambiguous_with=", ".join(ev["ambiguous_with"])) for ev in evs]
        sbs = [ev["label"] for ev in det if ev["kind"] == "sideband"]
        z1, z2 = train.teeth[i]
        f_ht, ht_db, note = _hunting(sig, train.shaft_hz[i], z1, z2, gmf, n_h)
        hunting[fam] = f_ht
        mesh_rows.append(dict(
            family=fam, gmf_hz=gmf, teeth=f"{z1}/{z2}",
            harmonics_found=[int(ev["label"].split("×")[1]) for ev in det if ev["kind"] == "harmonic"],
            prominence_db=evs[0]["prominence_db"], sidebands_found=sbs, n_sidebands_found=len(sbs),
            sideband_shafts=sorted({s.split("×")[-1] for s in sbs}),
            hunting_tooth_hz=f_ht, hunting_db=ht_db,
            hunting_verdict=note or ("present" if ht_db >= detect_db else "absent")))
    # shaft-harmonic lines as rows of the line table too
    for ln, t in zip(catalogue, tols):
        if not ln.family.startswith("GMF"):
            ev = line_evidence(f, a, floor, ln, t)
            ev["ambiguous_with"] = ", ".join(ambiguous_families(ev["found_hz"], ln.family,
                                                                lines_only, tl))
            line_rows.append(dict(ev))

    # TSA per shaft, indicators per gear, ghosts per shaft
    gears_on = {nm: [] for nm in names}
    for i, (z1, z2) in enumerate(train.teeth):
        gears_on[names[i]].append((f"stage{i + 1} driver", z1))
        gears_on[names[i + 1]].append((f"stage{i + 1} driven", z2))
    gear_rows, ghost_rows, tsas = [], [], {}
    for j, nm in enumerate(names):
        fj = train.shaft_hz[j]
        z_max = max(z for _, z in gears_on[nm])
        n_ang = _samples_per_rev(sig, fj, n_h * z_max + max(n_sb, 6) + 1, f"shaft {nm}")
        use_tach = j == 0 and sig.tach_times_s is not None
        tsa = time_synchronous_average(sig.x, sig.fs_hz, samples_per_rev=n_ang,
                                       tach_times_s=sig.tach_times_s if use_tach else None,
                                       speed_hz=None if use_tach else fj)
        tsas[nm] = tsa
        blocks = np.array_split(tsa.revolutions, 4) if tsa.n_revolutions >= 8 else [tsa.revolutions]
        block_avgs = np.stack([b.mean(axis=0) for b in blocks])
        for gname, z in gears_on[nm]:
            # the other mesh on this shaft (multi-stage trains) is regular here too: remove its
            # harmonics and first sidebands, keeping this gear's own regular orders
            own = set(regular_orders(n_ang, z, n_shaft_orders=3, sideband_orders=1).tolist())
            other = sorted({o for g2, z2 in gears_on[nm] if g2 != gname
                            for o in regular_orders(n_ang, z2, n_shaft_orders=0,
                                                    sideband_orders=1).tolist()} - own)
            avg_g, blocks_g = _without_orders(tsa.average, other), _without_orders(block_avgs, other)
            ind = gear_condition_indicators(avg_g, z)
            if len(blocks) > 1:   # NA4/NB4 of the latest block over the block ensemble
                ind = ind._replace(NA4=na4(blocks_g, z), NB4=nb4(blocks_g, z))
            gear_rows.append(dict(gear=gname, teeth=z, shaft=nm, shaft_hz=fj,
                                  n_revolutions=tsa.n_revolutions, **ind._asdict()))
        regular = set()
        for _, z in gears_on[nm]:
            regular |= set(regular_orders(n_ang, z, n_shaft_orders=3, sideband_orders=n_sb).tolist())
        amp = tsa.order_spectrum.amplitude
        orders = np.arange(amp.size)
        cand = np.array([o for o in orders[1:] if o not in regular])
        if cand.size:
            med = float(np.median(amp[cand]))
            expected = set(int(o) for o in ghost_orders.get(nm, ()))
            for o in cand:
                db = float(20 * np.log10(max(amp[o], 1e-300) / max(med, 1e-300)))
                if db >= ghost_db or o in expected:
                    lab = label_frequencies([o * fj], catalogue, df, tolerance_rel=rel)[0]
                    ghost_rows.append(dict(shaft=nm, order=int(o), frequency_hz=o * fj,
                                           amplitude=float(amp[o]), prominence_db=db,
                                           expected=o in expected,
                                           coincides_with=", ".join(
                                               ([] if lab.label == "unexplained" else [lab.label])
                                               + list(lab.alternatives))))
    ghosts = pd.DataFrame(ghost_rows, columns=["shaft", "order", "frequency_hz", "amplitude",
                                               "prominence_db", "expected", "coincides_with"])
    ghosts = ghosts.sort_values("prominence_db", ascending=False).reset_index(drop=True)

    peaks = find_labelled_peaks(f, a, catalogue, tolerance_hz=df, tolerance_rel=rel,
                                prominence_ratio=10 ** (detect_db / 20),
                                floor_window_hz=max(21 * df, 4 * max(train.shaft_hz)),
                                min_frequency_hz=0.5 * min(train.shaft_hz),
                                max_frequency_hz=1.05 * f_top)
    level = (f">= {detect_db:g} dB" if false_alarm is None else
             f">= max({detect_db:g} dB, the level noise alone reaches with probability "
             f"{false_alarm:g} / {n_mesh_lines} lines in its window, {dof:.1f} dof)")
    rule = (f"found: largest bin within df + {tolerance_rel:g} f stands {level} over "
            f"the running-median floor and lies in no other family's window; hunting tooth "
            f"present when the hunting-only power of the hunting-cycle TSA is >= {detect_db:g} dB "
            f"over its noise expectation; ghost: a non-regular TSA order >= {ghost_db:g} dB over "
            f"the order-spectrum median (or listed in ghost_orders).")
    mesh = pd.DataFrame(mesh_rows)
    return GearDiagnosis(mesh, pd.DataFrame(gear_rows), ghosts, pd.DataFrame(line_rows),
                         peaks_frame(peaks, sig.speed_hz), unexplained_frame(peaks, sig.speed_hz),
                         train, f, a, floor, tsas, df,
                         None if mains_hz is None else float(mains_hz), rule)
