"""A study's outputs from its folder: study.csv (one row per variant: its parameters, its status and
error, its metrics), the figures the study file declares (figures/*.png), study.json, and index.html,
a self-contained report (figures embedded, the table sortable by a click on its head, links to each
run's folder and figures) that a browser shows offline."""
import base64
import csv
import html
import io
import json
import os

from .results import Result

STATUS_COLUMNS = ["name", "status", "error"]


def _rows(study, variants, out):
    """Per variant: its parameters, status (done / failed / missing), error and metrics."""
    rows = []
    for v in variants:
        folder = os.path.join(out, "runs", v.name)
        error_file = folder + ".error.txt"
        row = {"name": v.name, "status": "missing", "error": "", "metrics": {}, "figures": []}
        row.update({k: v.values[k] for k in study.parameters})
        if os.path.isdir(folder):
            r = Result(folder)
            row.update(status="done", metrics=r.metrics(), figures=r.figures())
        elif os.path.exists(error_file):
            with open(error_file) as f:
                row.update(status="failed", error=f.read().strip())
        rows.append(row)
    return rows


def _metric_names(study, rows):
    if study.metrics:
        return list(study.metrics)
    names = []
    for r in rows:
        for k in r["metrics"]:
            if k not in names:
                names.append(k)
    return names


def write_table(study, rows, metrics, file):
    tmp = file + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(STATUS_COLUMNS[:1] + list(study.parameters) + STATUS_COLUMNS[1:] + metrics)
        for r in rows:
            w.writerow([r["name"]] + [r[k] for k in study.parameters] +
                       [r["status"], r["error"].splitlines()[0] if r["error"] else ""] +
                       [repr(r["metrics"][m]) if m in r["metrics"] else "" for m in metrics])
    os.replace(tmp, file)


def _figure_name(fig):
    parts = [fig.metric, "vs", fig.against] + (["and", fig.along] if fig.kind == "map" else []) + \
            (["by", fig.group_by] if fig.group_by else [])
    return "_".join(p.replace(".", "-") for p in parts) + ".png"


def _label(value):
    if isinstance(value, list):
        return "[" + ", ".join(_label(v) for v in value) + "]"
    return f"{value:g}" if isinstance(value, float) else str(value)


def _draw(study, fig, rows, file, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [r for r in rows if r["status"] == "done" and fig.metric in r["metrics"]]
    groups = {}
    for r in done:  # keyed by the value's text: a value may be an array
        groups.setdefault(_label(r[fig.group_by]) if fig.group_by else "", []).append(r)
    if fig.kind == "line":
        figure, ax = plt.subplots(figsize=(7, 4.5))
        for label, members in groups.items():
            members.sort(key=lambda r: r[fig.against])
            ax.plot([r[fig.against] for r in members], [r["metrics"][fig.metric] for r in members], "o-",
                    label=str(label) if label != "" else None)
        ax.set_xlabel(fig.against)
        ax.set_ylabel(fig.metric)
        ax.grid(True, alpha=0.3)
        if len(groups) > 1 or (groups and next(iter(groups)) != ""):
            ax.legend(title=fig.group_by or None)
    else:  # a map over two parameters, one panel per group (and one of a difference)
        labels = list(groups) or [""]
        panels = len(labels) + (1 if fig.difference else 0)
        figure, axes = plt.subplots(1, panels, figsize=(4.5 * panels + 1, 4.2), squeeze=False)
        values = [r["metrics"][fig.metric] for r in done] or [0.0]
        lo, hi = min(values), max(values)
        for k, (ax, label) in enumerate(zip(axes[0], labels)):
            members = groups.get(label, [])
            points = ax.scatter([r[fig.against] for r in members], [r[fig.along] for r in members],
                                c=[r["metrics"][fig.metric] for r in members], s=260, marker="s",
                                cmap="viridis", vmin=lo, vmax=hi)
            ax.set_xlabel(fig.against)
            if k == 0:
                ax.set_ylabel(fig.along)
            ax.set_title(f"{fig.group_by} = {label}" if fig.group_by else "")
        figure.colorbar(points, ax=axes[0][:len(labels)].tolist(), label=fig.metric)
        if fig.difference:
            a, b = (str(g) for g in fig.difference)
            of_b = {(r[fig.against], r[fig.along]): r["metrics"][fig.metric] for r in groups.get(b, [])}
            both = [(r[fig.against], r[fig.along], r["metrics"][fig.metric] - of_b[(r[fig.against], r[fig.along])])
                    for r in groups.get(a, []) if (r[fig.against], r[fig.along]) in of_b]
            ax = axes[0][-1]
            span = max([abs(d) for _, _, d in both] + [1e-12])
            shown = ax.scatter([x for x, _, _ in both], [y for _, y, _ in both], c=[d for _, _, d in both], s=260,
                               marker="s", cmap="coolwarm", vmin=-span, vmax=span)
            ax.set_xlabel(fig.against)
            ax.set_title(f"{a} minus {b}")
            figure.colorbar(shown, ax=ax, label=f"difference in {fig.metric}")
    figure.suptitle(title or f"{study.name}: {fig.metric}")
    missing = len(rows) - len(done)
    if missing:
        figure.text(0.01, 0.01, f"{missing} of {len(rows)} variants without this metric (failed or not run)",
                    fontsize=8, color="0.4")
    figure.savefig(file + ".tmp.png", dpi=110, bbox_inches="tight")
    plt.close(figure)
    os.replace(file + ".tmp.png", file)


PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>
body {{ font-family: sans-serif; margin: 2em; color: #222; }}
table {{ border-collapse: collapse; font-size: 0.9em; }}
th, td {{ border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; }}
th {{ background: #eee; cursor: pointer; user-select: none; }}
th.sorted-up::after {{ content: " \\25B2"; }} th.sorted-down::after {{ content: " \\25BC"; }}
tr.failed td {{ background: #fdd; }} tr.missing td {{ color: #999; }}
img {{ max-width: 100%; border: 1px solid #ddd; margin: 0.5em 0; }}
code {{ background: #f4f4f4; padding: 0 0.2em; }}
</style></head>
<body>
<h1>{title}</h1>
<p>{description}</p>
<h2>Parameters</h2>
<table id="parameters"><tr><th>parameter</th><th>values</th></tr>{parameters}</table>
<p>{summary}</p>
<h2>Figures</h2>
{figures}
<h2>Runs</h2>
<p>Click a column's head to sort by it.</p>
<table id="runs"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>
<script>
(function () {{
  var table = document.getElementById("runs");
  var heads = table.tHead.rows[0].cells;
  function key(cell) {{
    var text = cell.getAttribute("data-value") || cell.textContent;
    var number = parseFloat(text);
    return isNaN(number) ? text.toLowerCase() : number;
  }}
  Array.prototype.forEach.call(heads, function (th, column) {{
    th.addEventListener("click", function () {{
      var up = !th.classList.contains("sorted-up");
      Array.prototype.forEach.call(heads, function (h) {{ h.classList.remove("sorted-up", "sorted-down"); }});
      th.classList.add(up ? "sorted-up" : "sorted-down");
      var rows = Array.prototype.slice.call(table.tBodies[0].rows);
      rows.sort(function (a, b) {{
        var x = key(a.cells[column]), y = key(b.cells[column]);
        if (typeof x !== typeof y) {{ x = String(x); y = String(y); }}
        return (x < y ? -1 : x > y ? 1 : 0) * (up ? 1 : -1);
      }});
      rows.forEach(function (r) {{ table.tBodies[0].appendChild(r); }});
    }});
  }});
  table.setAttribute("data-sortable", "ready");
}})();
</script>
</body></html>
"""


def _cell(value):
    if isinstance(value, float):
        return f'<td data-value="{value!r}">{value:.5g}</td>'
    return f"<td>{html.escape(str(value))}</td>"


def write_html(study, rows, metrics, figures, report, file):
    e = html.escape
    parameters = "".join(f"<tr><td><code>{e(k)}</code></td><td>{e(', '.join(map(str, v)))}</td></tr>"
                         for k, v in study.parameters.items())
    bases = ", ".join(f"{e(k)}: <code>{e(os.path.relpath(v, os.path.dirname(study.file)))}</code>"
                      for k, v in study.bases.items())
    counts = {s: sum(r["status"] == s for r in rows) for s in ("done", "failed", "missing")}
    summary = (f"Base scenario{'s' if len(study.bases) > 1 else ''}: {bases}. {len(rows)} variants "
               f"({study.combine} of the parameters): {counts['done']} done, {counts['failed']} failed, "
               f"{counts['missing']} not run. This invocation ran {report.ran} in {report.wall_s:.1f} s.")
    blocks = []
    for name in figures:
        with open(os.path.join(os.path.dirname(file), "figures", name), "rb") as f:
            data = base64.b64encode(f.read()).decode()
        blocks.append(f'<figure><img alt="{e(name)}" src="data:image/png;base64,{data}">'
                      f"<figcaption>{e(name)}</figcaption></figure>")
    head = "".join(f"<th>{e(c)}</th>" for c in ["run"] + list(study.parameters) + ["status"] + metrics + ["figures"])
    body = []
    for r in rows:
        link = f'<a href="runs/{e(r["name"])}/">{e(r["name"])}</a>' if r["status"] == "done" else e(r["name"])
        status = e(r["status"]) if not r["error"] else f'<span title="{e(r["error"])}">{e(r["status"])}</span>'
        cells = [f"<td>{link}</td>"] + [_cell(r[k]) for k in study.parameters] + [f"<td>{status}</td>"]
        cells += [_cell(r["metrics"][m]) if m in r["metrics"] else "<td></td>" for m in metrics]
        cells.append("<td>" + " ".join(f'<a href="runs/{e(r["name"])}/{e(f)}">{e(os.path.basename(f))}</a>'
                                       for f in r["figures"]) + "</td>")
        body.append(f'<tr class="{e(r["status"])}">' + "".join(cells) + "</tr>")
    text = PAGE.format(title=e(f"Study {study.name}"), description=e(study.description), parameters=parameters,
                       summary=summary, figures="\n".join(blocks) or "<p>(none declared)</p>", head=head,
                       body="\n".join(body))
    with open(file + ".tmp", "w") as f:
        f.write(text)
    os.replace(file + ".tmp", file)


def write_outputs(study, variants, out, report):
    """study.csv, figures/, study.json and index.html of the study folder `out`; returns the number
    of failed variants."""
    rows = _rows(study, variants, out)
    metrics = _metric_names(study, rows)
    write_table(study, rows, metrics, os.path.join(out, "study.csv"))
    os.makedirs(os.path.join(out, "figures"), exist_ok=True)
    names = []
    for fig in study.figures:
        # split_by: one figure per value of that parameter, of the rows that have it
        for value in study.parameters[fig.split_by] if fig.split_by else [None]:
            part = rows if value is None else [r for r in rows if r[fig.split_by] == value]
            suffix = "" if value is None else f"_{fig.split_by.replace('.', '-')}-{_label(value)}"
            names.append(_figure_name(fig)[:-len(".png")] + suffix + ".png")
            title = fig.title if value is None else f"{fig.title or study.name}: {fig.split_by} = {_label(value)}"
            _draw(study, fig, part, os.path.join(out, "figures", names[-1]), title)
    for stale in os.listdir(os.path.join(out, "figures")):   # figures the study no longer declares
        if stale.endswith(".png") and stale not in names:
            os.remove(os.path.join(out, "figures", stale))
    failed = sum(r["status"] == "failed" for r in rows)
    previous = 0.0
    try:
        with open(os.path.join(out, "study.json")) as f:
            previous = float(json.load(f).get("wall_time_all_invocations_s", 0.0))
    except (OSError, ValueError):
        pass
    info = {"study": study.name, "file": study.file, "variants": len(rows), "failed": failed,
            "done": sum(r["status"] == "done" for r in rows), "ran_now": report.ran,
            "finished_before": report.finished_before, "wall_time_s": report.wall_s,
            "wall_time_all_invocations_s": previous + report.wall_s, "figures": names}
    with open(os.path.join(out, "study.json.tmp"), "w") as f:
        json.dump(info, f, indent=2)
    os.replace(os.path.join(out, "study.json.tmp"), os.path.join(out, "study.json"))
    write_html(study, rows, metrics, names, report, os.path.join(out, "index.html"))
    return failed
