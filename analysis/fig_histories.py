"""Records against cycles (and against N/N_L), per condition: every replica a thin line, the
median over the replicas still running with its distribution-free interval as a band, and how
many are still running (replicas stop at liquefaction, so late cycles are a survivor sample).
Pore pressure ratio and axial strain; Z and Zm (paper fig. 9), porosity (fig. 11), strong and
weak force chains (fig. 12), fabric and normal-force anisotropy (fig. 13), energies (fig. 14)."""
import numpy as np

import style

GRID = 240  # points of the band's cycle grid


def _histories(study, condition, field, scale=1.0, x_field="cycle", normalise=False):
    """[(x, y)] of the condition's replicas that ran (ok, with records), and the marks of the rest."""
    out, marks = [], {"failed": 0, "flow_first_load": 0, "censored": 0}
    for row, rep in study.replicas_of(condition):
        if study.table["status"][row] != "ok" or rep is None or field not in rep.series:
            marks["failed"] += 1
            continue
        if study.table["flow_first_load"][row]:
            marks["flow_first_load"] += 1
        if study.table["censored"][row]:
            marks["censored"] += 1
        x = np.asarray(rep.series[x_field], dtype=float)
        y = np.asarray(rep.series[field], dtype=float) * scale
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
    and censored have no N_L to scale by and are not drawn; a failed one has no record)."""
    names = {"flow_first_load": "flow on first load", "censored": "censored"}
    parts = [f"{v} {names[k]}" for k, v in marks.items() if v and k in names]
    note = (" (" + ", ".join(parts) + (", not drawn" if normalise else "") + ")") if parts else ""
    if marks["failed"]:
        note += f"; {marks['failed']} failed, no record"
    return note


def _draw(ax, hist, colour, label, grid):
    for x, y in hist:
        ax.plot(x, y, color=colour, lw=0.6, alpha=0.35)
    if not hist:
        ax.plot([], [], color=colour, lw=1.8, label=label)  # still listed, with why nothing is drawn
        return np.zeros(len(grid))
    med, lo, hi, cnt = style.history_band(hist, grid)
    ax.fill_between(grid, lo, hi, color=colour, alpha=0.18, lw=0)
    ax.plot(grid, med, color=colour, lw=1.8, label=label + "; " + style.band_label(len(hist)))
    return cnt


def quantity_figure(study, outdir, stem, panels, xlabel="cycles N", normalise=False, count_panel=True,
                    width=7.0, height=2.6):
    """panels: [(field, scale, y label)], one row each; a last row counts the running replicas."""
    n = study.n_conditions
    labels = style.condition_labels(study)
    rows = len(panels) + (1 if count_panel else 0)
    fig, axes, faceted = style.facets(n, rows, width, height)
    top = max((float(rep.number("cycles_run", 0)) for rep in study.replicas.values()), default=1.0)
    grid = np.linspace(0, 1.0 if normalise else max(top, 1e-3), GRID)
    for c in range(n):
        col = style.colour(c)
        for p, (field, scale, ylabel) in enumerate(panels):
            hist, marks = _histories(study, c, field, scale, normalise=normalise)
            cnt = _draw(axes[p][c], hist, col, labels[c] + f": {len(hist)} drawn" + _note(marks, normalise), grid)
            axes[p][c].set_ylabel(ylabel)
            if faceted:
                axes[p][c].set_title(labels[c], color=col)
        if count_panel:
            a = axes[-1][c]
            a.step(grid, cnt, where="post", color=col, lw=1.2)
            a.set_ylabel("replicas running")
            a.set_ylim(bottom=0)
    for c in range(n):
        axes[-1][c].set_xlabel(xlabel)
    if not faceted:
        axes[0][0].legend(loc="upper left", title="median of the running replicas (2 or more)", title_fontsize=7)
    return style.save(fig, outdir, stem)


def figures(study, outdir, progress):
    out = []
    progress("pore pressure ratio against cycles")
    out.append(("ru_cycles", "Excess pore pressure ratio r_u = du/sigma'_3c against cycles",
                quantity_figure(study, outdir, "ru_cycles", [("ru", 1.0, "r_u (1)")])))
    progress("pore pressure ratio against N/N_L")
    out.append(("ru_life", "r_u against the fraction of life N/N_L (liquefied cyclic replicas only: "
                "censored and flow-on-first-load replicas have no N_L to scale by)",
                quantity_figure(study, outdir, "ru_life", [("ru", 1.0, "r_u (1)")], xlabel="N/N_L (1)",
                                normalise=True, count_panel=False)))
    progress("axial strain against cycles")
    out.append(("strain_cycles", "Axial strain against cycles",
                quantity_figure(study, outdir, "strain_cycles", [("eps_a", 100.0, "eps_a (%)")])))
    progress("coordination numbers")
    out.append(("coordination", "Coordination number Z and mechanical coordination number Zm "
                "(rattlers removed; paper fig. 9)",
                quantity_figure(study, outdir, "coordination", [("Z", 1.0, "Z (1)"), ("Zm", 1.0, "Zm (1)")],
                                count_panel=False)))
    progress("porosity")
    out.append(("porosity", "Porosity of the whole specimen and inside the measurement spheres (paper fig. 11)",
                quantity_figure(study, outdir, "porosity", [("porosity", 1.0, "n (1)"),
                                                            ("porosity_spheres", 1.0, "n, spheres (1)")],
                                count_panel=False)))
    progress("force chains")
    out.append(("chains", "Strong and weak force chains (contacts above and below the mean normal force; "
                "paper fig. 12)",
                quantity_figure(study, outdir, "chains", [("strong_chains", 1.0, "strong (contacts)"),
                                                          ("weak_chains", 1.0, "weak (contacts)")],
                                count_panel=False)))
    progress("anisotropy")
    out.append(("anisotropy", "Fabric anisotropy (l1 - l3 of the contact-normal fabric tensor) and the "
                "normal-force anisotropy a_n (paper fig. 13)",
                quantity_figure(study, outdir, "anisotropy", [("fabric_anisotropy", 1.0, "l1 - l3 (1)"),
                                                              ("normal_force_an", 1.0, "a_n (1)")],
                                count_panel=False)))
    progress("energies")
    out.append(("energies", "Energies since the end of preparation (paper fig. 14): boundary work, stored "
                "strain energy, frictional slip, local damping, kinetic",
                quantity_figure(study, outdir, "energies",
                                [("energy_boundary", 1e3, "boundary work (mJ)"),
                                 ("energy_strain", 1e3, "strain energy (mJ)"),
                                 ("energy_slip", 1e3, "slip (mJ)"),
                                 ("energy_damping_local", 1e3, "local damping (mJ)"),
                                 ("energy_kinetic", 1e3, "kinetic (mJ)")],
                                count_panel=False, height=1.9)))
    return out
