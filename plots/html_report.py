"""The self-contained index.html of the report: warnings first, then per (geometry, dim) the
headline estimate (value, statistical and systematic uncertainty, 68 % / 95 % intervals, the
window and the rule that chose it, or the generated sentence why there is none) and its
warnings, the paper's-rule summary next to the paper's reference values (App. B of Clark et
al.), the bootstrap intervals, the Houdayer-Hartmann cross-check, the figures (embedded PNG),
the FSS scan table and the per-point table. Inline CSS, no external files.
"""
import base64
import html
import os

CSS = """
body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1100px;color:#222}
h1{margin-bottom:0}.meta{color:#555;font-size:90%}
.warnings{border:3px solid #c0392b;background:#fdecea;padding:.6em 1em;margin:1em 0}
.warnings h2{color:#c0392b;margin:.2em 0}
table{border-collapse:collapse;margin:.6em 0;font-size:85%}
th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#eee}
td.l,th.l{text-align:left}tr.best{font-weight:bold;background:#eef6ff}
td.flag{background:#fff3cd}td.muted{color:#999}
.headline{border:2px solid #2c6fbb;background:#eef6ff;padding:.4em 1em;margin:.6em 0}
.headline.none{border-color:#c0392b;background:#fdecea}
figure{display:inline-block;margin:.5em;vertical-align:top;max-width:700px}
figure img{max-width:100%}figcaption{font-size:80%;color:#444}
"""
PARAMS = [("sigma_c", "Sigma_c"), ("nu", "nu"), ("beta_over_nu", "beta/nu")]


def esc(text):
    return html.escape(str(text))


def num(v, digits=3):
    return "&mdash;" if v is None else f"{v:.{digits}g}"


def pm(v, err, digits=3):
    return num(v, digits) if err is None or v is None else f"{num(v, digits)} &plusmn; {num(err, 2)}"


def table(head, rows, row_classes=None):
    out = ["<table><tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>"]
    for i, row in enumerate(rows):
        cls = f' class="{row_classes[i]}"' if row_classes and row_classes[i] else ""
        out.append(f"<tr{cls}>" + "".join(c if c.startswith("<td") else f"<td>{c}</td>" for c in row)
                   + "</tr>")
    return "\n".join(out + ["</table>"])


def warnings_box(analysis, skipped):
    items = [esc(w) for w in analysis.get("warnings") or []]
    items += [f"figure {esc(s['name'])} skipped: {esc(s['reason'])}" for s in skipped]
    if not items:
        return ""
    return ('<div class="warnings"><h2>Warnings</h2><ul>'
            + "".join(f"<li>{i}</li>" for i in items) + "</ul></div>")


def interval(iv):
    return f"[{num(iv[0], 4)}, {num(iv[1], 4)}]" if iv else "&mdash;"


def na(v, digits=3):
    """A number, or n/a where it could not be estimated (never 0)."""
    return "n/a" if v is None else f"{v:.{digits}g}"


def bound_interval(iv, open_sides):
    """[lo, hi] with the open side written as a one-sided bound; n/a without an interval."""
    if not iv or iv[0] is None or iv[1] is None:
        return "n/a"
    lo_open, hi_open = (open_sides or [False, False])
    if lo_open and hi_open:
        return "n/a (open on both sides)"
    if lo_open:
        return f"&le; {num(iv[1], 4)}"
    if hi_open:
        return f"&ge; {num(iv[0], 4)}"
    return f"[{num(iv[0], 4)}, {num(iv[1], 4)}]"


def headline_value(u):
    """What a reader may quote: value +- half the 68 % interval, or the bound, or n/a."""
    status = u.get("status")
    iv = u.get("interval_68")
    if status == "not determined" or u.get("value") is None:
        prof = u.get("profile_interval_68")
        if prof:
            return ("not determined (profile likelihood 68 % "
                    + bound_interval(prof, u.get("profile_open_68")) + ")")
        return "not determined"
    if status == "bounded":
        return bound_interval(iv, u.get("open_68"))
    if status == "interval":
        return bound_interval(iv, u.get("open_68"))
    half = 0.5 * (iv[1] - iv[0])
    return f"{num(u.get('value'), 4)} &plusmn; {num(half, 2)}"


def other_estimates(group):
    """The folded block: the fit's own error, the bootstrap's and the profile's intervals, the
    Gaussian-process scaling analysis, the model-light Sigma_c, the paper's rule,
    Houdayer-Hartmann."""
    h = group.headline or {}
    fss = group.fss or {}
    summary, hh = group.summary or {}, fss.get("hh_quality") or {}
    gp = fss.get("gp_scaling") or {}
    gprof = gp.get("profile") or {}
    head = ["quantity", "headline fit &plusmn; fit error", "bootstrap 68 %", "profile 68 %",
            "profile 95 %", "Gaussian process 68 %", "paper's rule", "Houdayer-Hartmann"]
    rows = []
    for key, name in PARAMS:
        u = h.get(key) or {}
        rows.append([f'<td class="l">{name}</td>', pm(u.get("value"), u.get("fit_err"), 4),
                     interval(u.get("bootstrap_interval_68")),
                     bound_interval(u.get("profile_interval_68"), u.get("profile_open_68")),
                     bound_interval(u.get("profile_interval_95"), u.get("profile_open_95")),
                     bound_interval((gprof.get(key) or {}).get("interval_68"),
                                    (gprof.get(key) or {}).get("open_68")) if gp.get("converged") else "n/a",
                     pm(summary.get(key), summary.get(key + "_err")), pm(hh.get(key), hh.get(key + "_err"))])
    ml = fss.get("model_light") or {}
    notes = []
    if ml:
        L = ml.get("L") or []
        notes.append(f"model-light {group.S_text}_c (curvature of ln &lt;{group.obs_text}&gt; in ln L changes sign, "
                     f"L = {', '.join(str(x) for x in L)}): {na(ml.get('sigma_c'), 4)}, 68 % "
                     f"{interval(ml.get('interval_68'))}, 95 % {interval(ml.get('interval_95'))} "
                     f"({esc(ml.get('n_ok'))} of {esc(ml.get('n_resamples'))} resamples gave a sign change)")
    if gp:
        if gp.get("converged"):
            g95 = {k: bound_interval((gprof.get(k) or {}).get("interval_95"), (gprof.get(k) or {}).get("open_95"))
                   for k, _ in PARAMS}
            notes.append(f"Gaussian-process scaling (Harada 2011, no cubic; {esc(gp.get('n_points'))} points of "
                         f"{esc(gp.get('n_sizes'))} sizes, {esc(gp.get('points', 'the headline window'))}): maximum likelihood "
                         f"{group.S_text}_c = {na(gp.get('sigma_c'), 4)}, nu = {na(gp.get('nu'), 3)}, "
                         f"beta/nu = {na(gp.get('beta_over_nu'), 3)}; 95 % {g95['sigma_c']}, {g95['nu']}, "
                         f"{g95['beta_over_nu']}")
        else:
            notes.append(f"Gaussian-process scaling: {esc(gp.get('reason', 'not converged'))}")
    pc = h.get("parameter_correlation") or {}
    m = pc.get("matrix")
    if m and all(x is not None for x in m):
        notes.append(f"correlation of the headline fit's parameters: corr({group.S_text}_c, nu) = {m[1]:.2f}, "
                     f"corr({group.S_text}_c, beta/nu) = {m[2]:.2f}, corr(nu, beta/nu) = {m[5]:.2f}")
    fp = h.get("other_fixed_points") or []
    if fp:
        notes.append(f"other fixed points of the headline window: "
                     + "; ".join(f"{group.S_text}_c = {na(e.get('sigma_c'), 4)} ({e.get('n_points')} points, "
                                 f"{'acceptable' if e.get('acceptable') else 'not acceptable'})" for e in fp))
    return ("<details><summary>Other estimates (not the headline)</summary>" + table(head, rows)
            + "<p>" + "<br>".join(notes) + "</p></details>")


def headline_section(group):
    """The headline block: what a reader should quote, or why there is nothing to quote."""
    h = group.headline
    if h is None:
        return ""
    ws = (group.fss or {}).get("warnings") or []
    warn_html = ""
    if ws:
        warn_html = ("<details><summary><b>" + (f"{len(ws)} warning" + ("s" if len(ws) != 1 else ""))
                     + " on this estimate</b></summary><ul>"
                     + "".join(f"<li>{'<b>model</b>: ' if w.get('model') else ''}{esc(w.get('message'))} "
                               f"<code>{esc(w.get('code'))}</code></li>" for w in ws) + "</ul></details>")
    if not group.has_estimate():
        return (f'<div class="headline none"><p><b>No headline estimate.</b> {esc(h.get("reason"))}</p>'
                f"{warn_html}</div>")
    ref = group.reference or {}
    head = ["quantity", "result", "status", "68 % interval", "95 % interval", "stat", "sys", "paper"]
    rows = []
    for key, name in PARAMS:
        u = h.get(key) or {}
        r = ref.get(key)
        rows.append([f'<td class="l"><b>{name}</b></td>', f"<b>{headline_value(u)}</b>", esc(u.get("status", "")),
                     bound_interval(u.get("interval_68"), u.get("open_68")),
                     bound_interval(u.get("interval_95"), u.get("open_95")),
                     na(u.get("stat"), 2), na(u.get("sys"), 2), pm(*r) if r else "n/a"])
    w = h.get("window") or {}
    boot = h.get("bootstrap") or {}
    notes = [f"window: X_max = {num(w.get('x_max'))}, L_min = {esc(w.get('L_min'))}, {esc(w.get('n_points'))} "
             f"points, dof = {esc(w.get('dof'))}, chi2/n = {num(w.get('chi2_per_n'))} (p = {num(w.get('p_value'), 2)}); "
             f"{esc(h.get('n_acceptable_windows'))} of {esc(h.get('n_windows'))} scan windows acceptable; "
             + ("agrees with its acceptable neighbours" if h.get("consistent")
                else "<b>does not agree with its neighbours</b>")]
    if boot:
        notes.append(f"statistical part: bootstrap over trials of the whole procedure, {esc(boot.get('n_ok'))} of "
                     f"{esc(boot.get('n_resamples'))} resamples gave a headline; the others count as outside "
                     f"every interval (docs/analysis-plan.md)")
    notes.append("intervals: the hull of value &plusmn; sqrt(stat^2 + sys^2), the bootstrap's own interval and "
                 "the profile likelihood's, so never narrower than the profile; "
                 "status: measured, interval (closed but wide), bounded (one-sided) or not determined")
    rc = h.get("reference_comparison")
    if rc:
        notes.append(f"the paper's values on the same points: delta chi2 = {num(rc.get('delta_chi2'))} for 3 "
                     f"parameters (p = {num(rc.get('p_value'), 2)})")
    cs = h.get("correction_to_scaling")
    if cs and cs.get("converged"):
        cv = [f"{name} = {pm((cs.get(k) or {}).get('value'), (cs.get(k) or {}).get('err'), 3)}"
              for k, name in PARAMS]
        notes.append(f"correction to scaling (1 + c L^-{num(cs.get('omega'))}) on the same points: "
                     f"c = {pm(cs.get('c'), cs.get('c_err'), 2)}, delta chi2 = {num(cs.get('delta_chi2'))} "
                     f"for 1 parameter (p = {num(cs.get('p_value'), 2)}); corrected values "
                     + ", ".join(cv))
    elif cs:
        notes.append("correction to scaling on the same points: the corrected fit did not converge "
                     "or ran away")
    if h.get("reason"):
        notes.append(f"<b>{esc(h['reason'])}</b>")
    notes.append(f"rule: {esc(h.get('rule'))}")
    return (f'<div class="headline">{table(head, rows)}<p>' + "<br>".join(notes) + f"</p>{warn_html}"
            + other_estimates(group) + "</div>")


def summary_section(group):
    fss = group.fss or {}
    summary, best = group.summary or {}, fss.get("best") or {}
    boot, hh, ref = fss.get("bootstrap") or {}, fss.get("hh_quality") or {}, group.reference or {}
    level = boot.get("level")
    head = ["quantity", "paper's rule (summary)", "headline window's fit", "paper (reference)",
            f"bootstrap {num(level, 2) if level else ''} interval", "Houdayer-Hartmann"]
    rows = []
    for key, name in PARAMS:
        interval = boot.get(key)
        r = ref.get(key)
        rows.append([f'<td class="l">{name}</td>', pm(summary.get(key), summary.get(key + "_err")),
                     pm(best.get(key), best.get(key + "_err")), pm(*r) if r else "&mdash;",
                     f"[{num(interval[0])}, {num(interval[1])}]" if interval else "&mdash;",
                     pm(hh.get(key), hh.get(key + "_err"))])
    out = [table(head, rows)]
    if not fss:
        out.insert(0, "<p><b>No FSS fit for this geometry.</b></p>")
    elif not group.summary or group.summary.get("sigma_c") is None:
        out.insert(0, "<p><b>fss summary is null: no good fit for the paper's rule.</b></p>")
    notes = [f"estimator: {esc(fss.get('estimator'))}"] if fss else []
    if summary:
        notes.append(f"{esc(summary.get('n_good_fits'))} good fits; rule: {esc(summary.get('rule'))}")
    if best:
        notes.append(f"headline window's fit: X_max = {num(best.get('x_max'))}, L_min = {esc(best.get('L_min'))}, "
                     f"chi2/n = {num(best.get('chi2_per_n'))}")
    if hh:
        where = hh.get("window")
        notes.append(f"Houdayer-Hartmann collapse quality S = {num(hh.get('S'))}"
                     + ((" on all points" if where == "all points" else f" on the {esc(where)} window's points")
                        if where else "")
                     + (", <b>at the edge of its search box</b>" if hh.get("at_bound") else ""))
    if boot:
        notes.append(f"bootstrap: {esc(boot.get('n_resamples'))} resamples")
    if group.nu_j:
        nj = group.nu_j
        fitted = "fitted" if nj.get("phi_J_fitted") else "fixed"
        notes.append(f"phi_J = {num(nj.get('phi_J'), 4)} ({fitted}), nu_J = "
                     f"{pm(nj.get('nu_J'), nj.get('nu_J_err'))} (paper, 3D: phi_J about 0.643, nu_J about 0.8; "
                     "our phi_ms counts the whole height from wall to plate, the looser boundary "
                     "layers included, so it lies below the paper's bulk values)")
    return "\n".join(out) + "<p>" + "<br>".join(notes) + "</p>"


def figure_html(entry, out_dir):
    png = next(f for f in entry["files"] if f.endswith(".png"))
    with open(os.path.join(out_dir, png), "rb") as f:
        data = base64.b64encode(f.read()).decode("ascii")
    return (f'<figure id="{esc(entry["name"])}"><img alt="{esc(entry["name"])}" '
            f'src="data:image/png;base64,{data}"><figcaption><b>{esc(entry["name"])}</b>: '
            f'{esc(entry["caption"])} (<a href="{esc(png[:-4])}.pdf">PDF</a>)</figcaption></figure>')


def scan_table(group):
    fss = group.fss or {}
    scan, best = fss.get("scan") or [], fss.get("best") or {}
    if not scan:
        return "<p>No FSS scan.</p>"
    has_flags = any("acceptable" in e for e in scan)
    head = ["X_max", "L_min", "points", "dof", "Sigma_c", "nu", "beta/nu", "chi2/n"]
    head += ["acceptable / why not"] if has_flags else ["converged", "good"]
    rows, classes = [], []
    marked = False
    for e in scan:
        fitted = e.get("converged") and (e.get("dof") or 0) >= 1
        cells = [num(e.get("x_max")), esc(e.get("L_min")), esc(e.get("n_points")), esc(e.get("dof"))]
        if fitted:
            cells += [pm(e.get(k), e.get(k + "_err")) for k, _ in PARAMS] + [num(e.get("chi2_per_n"))]
        else:
            why = "not fitted (dof &lt; 1)" if (e.get("dof") or 0) < 1 else "fit did not converge"
            cells += [f'<td class="muted" colspan="4">{why}</td>']
        if has_flags:
            cells.append("yes" if e.get("acceptable") else f'<td class="l muted">{esc(e.get("rejected"))}</td>')
        else:
            cells += [esc(e.get("converged")), esc(e.get("good"))]
        rows.append(cells)
        is_best = bool(best) and fitted and (e.get("x_max"), e.get("L_min")) == (best.get("x_max"),
                                                                                best.get("L_min"))
        marked = marked or is_best
        classes.append("best" if is_best else "")
    note = ("<p>Bold: the headline window (the figures' collapses use its fit).</p>" if marked
            else "<p>No window is marked: there is no headline window.</p>")
    return table(head, rows, classes) + note


def points_table(group):
    head = ["L", group.S_text, "n", "n_ms", "censored", "failed", "mean &plusmn; sem",
            "MLE mean &plusmn; sem", "KM median", "KM restricted mean", "GOF p (exp.)"]
    rows = []
    for p in group.points:
        gof = (p.get("exp_gof") or {}).get("p_value")
        floor = 1.0 / (1 + ((p.get("exp_gof") or {}).get("n_resamples") or 200))
        cens = p.get("n_censored") or 0
        rows.append([esc(p["L"]), num(p["sigma"], 4), esc(p.get("n")), esc(p.get("n_ms")),
                     f'<td class="flag">{cens}</td>' if cens else "0", esc(p.get("n_failed")),
                     pm(p.get("mean"), p.get("sem")), pm(p.get("mean_mle"), p.get("sem_mle")),
                     num(p.get("median_km")), num(p.get("rmean_km")),
                     gof_cell(gof, floor)])
    return table(head, rows) + ("<p>Highlighted: censored trials, and exponential GOF p &lt; 0.05 "
                                "(&lt; x: below the bootstrap's resolution 1/(resamples + 1)).</p>")


def gof_cell(p, floor):
    if p is None:
        return num(p)
    text = f"&lt; {floor:.2g}" if p <= floor * (1 + 1e-9) else num(p, 2)
    return f'<td class="flag">{text}</td>' if p < 0.05 else text


def sources_table(analysis):
    """The stores of a study analysed together (analysis.json "sources"), when there are several:
    each with its time step, seed, trial count and sizes."""
    sources = analysis.get("sources") or []
    if len(sources) < 2:
        return ""
    rows = "".join(
        f"<tr><td>{esc(s.get('path'))}</td><td>{esc(s.get('dt_frac'))}</td>"
        f"<td>{esc(s.get('seed'))}</td><td>{esc(s.get('trials'))}</td>"
        f"<td>{esc(', '.join(str(L) for L in sorted({p[1] for p in s.get('points', [])})))}</td></tr>"
        for s in sources)
    return ("<p>Stores analysed together (each point from one store):</p><table><tr><th>store</th>"
            "<th>dt_frac</th><th>seed</th><th>trials</th><th>L</th></tr>" + rows + "</table>")


def render(analysis, groups, drawn, skipped, out_dir):
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>yieldscale report</title>"
             f"<style>{CSS}</style></head><body>",
             "<h1>yieldscale report</h1>",
             f"<p class='meta'>version: {esc(analysis.get('version'))}<br>source: "
             f"{esc(analysis.get('source'))}<br>observable: {esc(analysis.get('observable'))}</p>",
             sources_table(analysis), warnings_box(analysis, skipped)]
    for group in groups:
        mine = [d for d in drawn if d["name"].endswith("_" + group.key)]
        parts += [f"<h2 id='{group.key}'>{esc(group.title)}</h2>", "<h3>Critical values</h3>",
                  headline_section(group), summary_section(group), "<h3>Figures</h3>",
                  "".join(figure_html(d, out_dir) for d in mine) or "<p>No figure drawn.</p>",
                  "<h3>FSS scan</h3>", scan_table(group),
                  f"<h3>Points ({len(group.points)})</h3>", points_table(group)]
    return "\n".join(parts + ["</body></html>"])
