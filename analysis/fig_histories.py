"""Records against cycles (and against N/N_L), per condition: every replica a thin line, the
median over the replicas still running with its distribution-free interval as a band, and how
many are still running (replicas stop at liquefaction, so late cycles are a survivor sample).
Pore pressure ratio and axial strain; Z and Zm (paper fig. 9), porosity (fig. 11), strong and
weak force chains (fig. 12), fabric and normal-force anisotropy (fig. 13), energies (fig. 14)."""
import numpy as np

import style

GRID = 240  # points of the band's cycle grid

# Records derived from the file's own: name -> (the fields it needs, how).
DERIVED = {"strong_share": (("strong_chains", "weak_chains"), lambda s, w: s / np.maximum(s + w, 1))}


def _series(rep, field):
    if field in DERIVED:
        need, how = DERIVED[field]
        if not all(f in rep.series for f in need):
            return None
        return how(*(np.asarray(rep.series[f], dtype=float) for f in need))
    return np.asarray(rep.series[field], dtype=float) if field in rep.series else None


def _histories(study, condition, field, scale=1.0, x_field="cycle", normalise=False):
    """[(x, y)] of the condition's replicas that ran (ok, with records), and the marks of the rest."""
    out, marks = [], {"failed": 0, "no_record": 0, "flow_first_load": 0, "censored": 0}
    for row, rep in study.replicas_of(condition):
        if study.table["status"][row] != "ok":
            marks["failed"] += 1
            continue
        y = _series(rep, field) if rep is not None else None
        if y is None or len(y) == 0:
            marks["no_record"] += 1
            continue
        if study.table["flow_first_load"][row]:
            marks["flow_first_load"] += 1
        if study.table["censored"][row]:
            marks["censored"] += 1
        x = np.asarray(rep.series[x_field], dtype=float)
        y = y * scale
        if normalise:
            N = float(study.table["N_L"][row])
            if study.table["censored"][row] or study.table["flow_first_load"][row] or not N > 0:
                continue  # no N_L to scale by
            keep = x <= N
            x, y = x[keep] / N, y[keep]
        out.append((x, y))
    return out, marks


def _note(marks, normalise):
    """The condition's replicas that are not ordinary liquefied ones (against N/N_L the flowed
    and censored have no N_L to scale by and are not drawn; a failed one has no N_L at all)."""
    names = {"flow_first_load": "flow on first load", "censored": "censored"}
    parts = [f"{v} {names[k]}" for k, v in marks.items() if v and k in names]
    note = (" (" + ", ".join(parts) + (", not drawn" if normalise else "") + ")") if parts else ""
    if marks["failed"]:
        note += f"; {marks['failed']} failed, not drawn"
    if marks["no_record"]:
        note += f"; {marks['no_record']} without this record"
    return note


def _draw(ax, hist, colour, label, grid, gid):
    for k, (x, y) in enumerate(hist):
        ax.plot(x, y, color=colour, lw=0.6, alpha=0.35, gid=f"{gid}-replica-{k}")
    if not hist:
        ax.plot([], [], color=colour, lw=1.8, label=label)  # still listed, with why nothing is drawn
        return np.zeros(len(grid))
    med, lo, hi, cnt = style.history_band(hist, grid)
    ax.fill_between(grid, lo, hi, color=colour, alpha=0.18, lw=0, gid=f"{gid}-band")
    ax.plot(grid, med, color=colour, lw=1.8, label=label, gid=f"{gid}-median")
    return cnt


def quantity_figure(study, outdir, stem, panels, xlabel="cycles N", normalise=False, count_panel=True,
                    width=7.0, height=2.6, lines=()):
    """panels: [(field, scale, y label)], one row each; a last row counts the running replicas.
    lines: [(panel, y, label)] horizontal reference lines (a criterion)."""
    n = study.n_conditions
    labels = style.condition_labels(study)
    rows = len(panels) + (1 if count_panel else 0)
    fig, axes, faceted = style.facets(n, rows, width, height)
    top = max((float(rep.number("cycles_run", 0)) for rep in study.replicas.values()), default=1.0)
    grid = np.linspace(0, 1.0 if normalise else max(top, 1e-3), GRID)
    for c in range(n):
        col = style.colour(c, n)
        for p, (field, scale, ylabel) in enumerate(panels):
            hist, marks = _histories(study, c, field, scale, normalise=normalise)
            note = f": {len(hist)} drawn" + _note(marks, normalise)
            cnt = _draw(axes[p][c], hist, col, labels[c] + note, grid, f"{stem}-c{c}-p{p}")
            axes[p][c].set_ylabel(ylabel)
            if faceted and p == 0:
                axes[p][c].set_title(labels[c] + note, color=col, fontsize=6.5)
        if count_panel:
            a = axes[-1][c]
            a.step(grid, cnt, where="post", color=col, lw=1.2)
            a.set_ylabel("replicas running")
            a.set_ylim(bottom=0)
            a.yaxis.set_major_locator(style.MaxNLocator(integer=True))
    for p, y, label in lines:
        for ax in {id(axes[p][c]): axes[p][c] for c in range(n)}.values():
            ax.axhline(y, color="0.25", ls="--", lw=0.9, label=label)
    for c in range(n):
        axes[-1][c].set_xlabel(xlabel)
    if not faceted:
        axes[0][0].legend(loc="upper left", fontsize=6.8)
    fig.text(0.01, 0.002, style.BAND_NOTE, fontsize=6.3, color="0.3", wrap=True, va="bottom")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return style.save(fig, outdir, stem, layout=False)


def _criterion(study):
    """The r_u criterion of the study's replicas (liquefaction.ru of their resolved config)."""
    import re
    for rep in study.replicas.values():
        m = re.search(r"^liquefaction:\n(?:  .*\n)*?  ru: (\S+)", rep.resolved + "\n", re.M)
        if m:
            return float(m.group(1))
    return None


def _any_nonzero(study, field):
    return any(field in r.series and np.any(np.asarray(r.series[field]) != 0) for r in study.replicas.values())


def figures(study, outdir, progress):
    out = []
    ru = _criterion(study)
    ru_line = [(0, ru, f"criterion r_u = {ru:g}")] if ru else []
    progress("pore pressure ratio against cycles")
    out.append(("ru_cycles", "Excess pore pressure ratio r_u = du/sigma'_3c against cycles",
                quantity_figure(study, outdir, "ru_cycles", [("ru", 1.0, "r_u (1)")], lines=ru_line)))
    progress("pore pressure ratio against N/N_L")
    out.append(("ru_life", "r_u against the fraction of life N/N_L (liquefied cyclic replicas only: "
                "censored and flow-on-first-load replicas have no N_L to scale by)",
                quantity_figure(study, outdir, "ru_life", [("ru", 1.0, "r_u (1)")], xlabel="N/N_L (1)",
                                normalise=True, count_panel=False, lines=ru_line)))
    progress("axial strain against cycles")
    out.append(("strain_cycles", "Axial strain against cycles",
                quantity_figure(study, outdir, "strain_cycles", [("eps_a", 100.0, "eps_a (%)")])))
    progress("coordination numbers")
    out.append(("coordination", "Coordination number Z and mechanical coordination number Zm "
                "(rattlers removed; paper fig. 9)",
                quantity_figure(study, outdir, "coordination", [("Z", 1.0, "Z (1)"), ("Zm", 1.0, "Zm (1)")],
                                count_panel=False)))
    progress("porosity")
    out.append(("porosity", "Porosity inside the measurement spheres (paper fig. 11; the whole specimen's "
                "porosity is constant in a constant-volume test)",
                quantity_figure(study, outdir, "porosity", [("porosity_spheres", 1.0, "porosity n, spheres (1)")],
                                count_panel=False)))
    progress("force chains")
    out.append(("chains", "Strong and weak force chains (contacts above and below the mean normal force; "
                "paper fig. 12)",
                quantity_figure(study, outdir, "chains", [("strong_chains", 1.0, "strong (contacts)"),
                                                          ("weak_chains", 1.0, "weak (contacts)"),
                                                          ("strong_share", 1.0, "strong share (1)")],
                                count_panel=False)))
    progress("anisotropy")
    out.append(("anisotropy", "Fabric anisotropy (l1 - l3 of the contact-normal fabric tensor) and the "
                "normal-force anisotropy a_n (paper fig. 13)",
                quantity_figure(study, outdir, "anisotropy", [("fabric_anisotropy", 1.0, "l1 - l3 (1)"),
                                                              ("normal_force_an", 1.0, "a_n (1)")],
                                count_panel=False)))
    progress("energies")
    energies = [("energy_boundary", "boundary work"), ("energy_strain", "strain energy"), ("energy_slip", "slip"),
                ("energy_rolling_slip", "rolling slip"), ("energy_damping_local", "local damping"),
                ("energy_damping_dashpot", "dashpots"), ("energy_kinetic", "kinetic")]
    shown = [(f, 1e3, name + " (mJ)") for f, name in energies if _any_nonzero(study, f)]
    left = [name for f, name in energies if not _any_nonzero(study, f)]
    out.append(("energies", "Energies since the end of preparation, totals for the specimen (paper fig. 14)" +
                (f"; zero throughout, not drawn: {', '.join(left)}" if left else ""),
                quantity_figure(study, outdir, "energies", shown, count_panel=False, height=1.9)))
    return out
