"""The self-contained index.html of the report: warnings first, then per (geometry, dim) the
summary next to the paper's reference values (App. B of Clark et al.), the bootstrap intervals,
the Houdayer-Hartmann cross-check, the figures (embedded PNG), the FSS scan table and the
per-point table. Inline CSS, no external files.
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
td.flag{background:#fff3cd}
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


def summary_section(group):
    fss = group.fss or {}
    summary, best = group.summary or {}, fss.get("best") or {}
    boot, hh, ref = fss.get("bootstrap") or {}, fss.get("hh_quality") or {}, group.reference or {}
    level = boot.get("level")
    head = ["quantity", "this analysis (summary)", "best fit", "paper (reference)",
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
    elif not group.summary:
        out.insert(0, "<p><b>fss summary is null: no accepted scaling fit.</b></p>")
    notes = [f"estimator: {esc(fss.get('estimator'))}"] if fss else []
    if summary:
        notes.append(f"{esc(summary.get('n_good_fits'))} good fits; rule: {esc(summary.get('rule'))}")
    if best:
        notes.append(f"best fit: X_max = {num(best.get('x_max'))}, L_min = {esc(best.get('L_min'))}, "
                     f"chi2/n = {num(best.get('chi2_per_n'))}")
    if hh:
        notes.append(f"Houdayer-Hartmann collapse quality S = {num(hh.get('S'))}")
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
    head = ["X_max", "L_min", "points", "dof", "Sigma_c", "nu", "beta/nu", "chi2/n", "converged", "good"]
    rows, classes = [], []
    for e in scan:
        rows.append([num(e.get("x_max")), esc(e.get("L_min")), esc(e.get("n_points")), esc(e.get("dof"))]
                    + [pm(e.get(k), e.get(k + "_err")) for k, _ in PARAMS]
                    + [num(e.get("chi2_per_n")), esc(e.get("converged")), esc(e.get("good"))])
        classes.append("best" if (e.get("x_max"), e.get("L_min")) == (best.get("x_max"), best.get("L_min"))
                       else "")
    return table(head, rows, classes) + "<p>Bold: the best fit (the summary is centred on it).</p>"


def points_table(group):
    head = ["L", group.S_text, "n", "n_ms", "censored", "failed", "mean &plusmn; sem",
            "MLE mean &plusmn; sem", "KM median", "KM restricted mean", "GOF p (exp.)"]
    rows = []
    for p in group.points:
        gof = (p.get("exp_gof") or {}).get("p_value")
        cens = p.get("n_censored") or 0
        rows.append([esc(p["L"]), num(p["sigma"], 4), esc(p.get("n")), esc(p.get("n_ms")),
                     f'<td class="flag">{cens}</td>' if cens else "0", esc(p.get("n_failed")),
                     pm(p.get("mean"), p.get("sem")), pm(p.get("mean_mle"), p.get("sem_mle")),
                     num(p.get("median_km")), num(p.get("rmean_km")),
                     f'<td class="flag">{num(gof, 2)}</td>' if gof is not None and gof < 0.05 else num(gof, 2)])
    return table(head, rows) + "<p>Highlighted: censored trials, and exponential GOF p &lt; 0.05.</p>"


def render(analysis, groups, drawn, skipped, out_dir):
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>yieldscale report</title>"
             f"<style>{CSS}</style></head><body>",
             "<h1>yieldscale report</h1>",
             f"<p class='meta'>version: {esc(analysis.get('version'))}<br>source: "
             f"{esc(analysis.get('source'))}<br>observable: {esc(analysis.get('observable'))}</p>",
             warnings_box(analysis, skipped)]
    for group in groups:
        mine = [d for d in drawn if d["name"].endswith("_" + group.key)]
        parts += [f"<h2 id='{group.key}'>{esc(group.title)}</h2>", "<h3>Critical values</h3>",
                  summary_section(group), "<h3>Figures</h3>",
                  "".join(figure_html(d, out_dir) for d in mine) or "<p>No figure drawn.</p>",
                  "<h3>FSS scan</h3>", scan_table(group),
                  f"<h3>Points ({len(group.points)})</h3>", points_table(group)]
    return "\n".join(parts + ["</body></html>"])
