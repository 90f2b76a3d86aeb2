#include "shepherd/dashboard/page.h"

namespace shepherd::dashboard {

std::string_view DashboardPage() {
  static constexpr std::string_view kPage = R"HTML(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Shepherd dashboard</title>
<style>
body{font:14px/1.4 system-ui,sans-serif;margin:16px 24px;color:#222;background:#fafafa}
h1{font-size:20px;margin:0 0 4px} h2{font-size:16px;margin:18px 0 6px}
#state{color:#666} #state.down{color:#b00}
table{border-collapse:collapse;background:#fff;box-shadow:0 0 0 1px #ddd}
th,td{padding:4px 10px;text-align:left;border-bottom:1px solid #eee;white-space:nowrap}
th{background:#f0f0f0;font-weight:600} td.n{text-align:right;font-variant-numeric:tabular-nums}
tr.job{cursor:pointer} tr.job:hover{background:#f5f8ff} tr.sel{background:#e8f0ff}
.bar{display:inline-block;width:140px;height:10px;background:#e4e4e4;vertical-align:middle;margin-right:6px}
.bar i{display:block;height:100%;background:#3a7bd5}
.JOB_DONE .bar i{background:#2a9d4a} .JOB_FAILED .bar i,.JOB_CANCELLED .bar i{background:#b55}
tr.JOB_QUEUED td{color:#888}
#detail{display:flex;gap:24px;flex-wrap:wrap;margin-top:8px}
#detail>div{background:#fff;box-shadow:0 0 0 1px #ddd;padding:10px}
#design img{max-width:640px;max-height:420px} pre{white-space:pre-wrap;max-width:640px;margin:0}
a{color:#2557a7}
</style></head>
<body data-events="0">
<h1>Shepherd dashboard</h1>
<div id="state">connecting…</div>
<h2>Jobs</h2>
<table><thead><tr><th>job</th><th>name</th><th>state</th><th>method</th><th>scenario</th>
<th>progress</th><th>ev/s</th><th>best cost</th><th>convergence</th></tr></thead>
<tbody id="jobs"></tbody></table>
<div id="detail"></div>
<h2>Workers</h2>
<table><thead><tr><th>worker</th><th>host</th><th>threads</th><th>in flight</th><th>completed</th>
<th>ev/s</th></tr></thead><tbody id="workers"></tbody></table>
<script>
"use strict";
let selected = null, events = 0, designKey = "";
const first = {};
const $ = (id) => document.getElementById(id);
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({"&":"&amp;","<":"&lt;",">":"&gt;",'"':"&quot;"}[c]));
const fmt = (x, d) => x === null ? "–" : Number(x).toPrecision(d || 4);
const word = (e) => e.replace(/^(JOB|METHOD)_/, "").toLowerCase();
// The curve as an SVG polyline: x = finished evaluations (0..budget), y = best cost.
function curveSvg(job, w, h, axes) {
  const pts = job.curve;
  if (!pts.length) return "";
  const pad = axes ? 40 : 2, x1 = Math.max(job.budget, 1);
  let lo = Math.min(...pts.map(p => p[1])), hi = Math.max(...pts.map(p => p[1]));
  if (hi === lo) { hi += 0.5; lo -= 0.5; }
  const X = (r) => pad + (w - pad - 6) * r / x1, Y = (c) => 6 + (h - pad - 6) * (hi - c) / (hi - lo);
  let d = "", prev = null;
  for (const p of pts) { if (prev !== null) d += ` ${X(p[0])},${Y(prev)}`; d += ` ${X(p[0])},${Y(p[1])}`; prev = p[1]; }
  d += ` ${X(job.results)},${Y(prev)}`;
  let s = `<svg width="${w}" height="${h}" class="curve">`;
  if (axes) {
    s += `<line x1="${pad}" y1="${h-pad}" x2="${w-6}" y2="${h-pad}" stroke="#888"/>` +
         `<line x1="${pad}" y1="6" x2="${pad}" y2="${h-pad}" stroke="#888"/>` +
         `<text x="${pad}" y="${h-pad+14}" font-size="11">0</text>` +
         `<text x="${w-6}" y="${h-pad+14}" font-size="11" text-anchor="end">${x1} evaluations</text>` +
         `<text x="${pad-4}" y="12" font-size="11" text-anchor="end">${fmt(hi,3)}</text>` +
         `<text x="${pad-4}" y="${h-pad}" font-size="11" text-anchor="end">${fmt(lo,3)}</text>` +
         `<text x="${pad+6}" y="${h-8}" font-size="11">best cost against finished evaluations</text>`;
  }
  return s + `<polyline fill="none" stroke="#3a7bd5" stroke-width="1.5" points="${d}"/></svg>`;
}
function jobRow(j) {
  if (!(j.id in first)) first[j.id] = j.results;
  const pct = j.budget > 0 ? Math.min(100, 100 * j.results / j.budget) : 0;
  return `<tr id="job-${j.id}" class="job ${j.state}${j.id === selected ? " sel" : ""}" ` +
    `data-results="${j.results}" data-first-results="${first[j.id]}" onclick="pick(${j.id})">` +
    `<td class="n">${j.id}</td><td>${esc(j.name)}</td><td>${word(j.state)}</td>` +
    `<td>${word(j.method)}</td><td>${esc(j.scenario)}</td>` +
    `<td><span class="bar"><i style="width:${pct.toFixed(1)}%"></i></span>` +
    `<span class="progress">${j.results}/${j.budget}</span> (${pct.toFixed(0)}%)</td>` +
    `<td class="n">${fmt(j.evaluations_per_second, 3)}</td><td class="n">${fmt(j.best_cost)}</td>` +
    `<td>${curveSvg(j, 120, 24, false)}</td></tr>`;
}
function detail(j) {
  const base = `/jobs/${j.id}/`;
  let design = "<i>no design yet</i>";
  if (j.best_controller) {
    const fsm = j.best_controller.startsWith("--nstates");
    design = fsm ? `<img alt="the best design as a state machine" src="${base}design.svg?c=${encodeURIComponent(j.best_cost)}">`
                 : `<pre>${esc(j.best_controller)}</pre>`;
  }
  const key = `${j.id}|${j.best_controller}`;
  const links = `<a href="${base}design.txt">design</a> · <a href="${base}evaluations.csv">evaluations CSV</a>`;
  const head = `<h2>Job ${j.id}: ${esc(j.name)}</h2><div>${word(j.state)} · iteration ${j.iteration} · ` +
    `${j.in_flight} in flight${j.error ? " · error: " + esc(j.error) : ""} · ${links}</div>`;
  if (key !== designKey) {
    designKey = key;
    $("detail").innerHTML = `<div id="convergence"></div><div><h2>Best design</h2>` +
      `<div id="design-cost"></div><div id="design"></div></div>`;
    $("design").innerHTML = design;
  }
  $("design-cost").textContent = j.best_controller ?
    `cost ${fmt(j.best_cost, 6)} (mean of ${j.best_evaluations} evaluations)` : "";
  $("convergence").innerHTML = head + curveSvg(j, 560, 260, true);
}
function pick(id) { selected = id; designKey = ""; render(window.lastState); }
function render(s) {
  if (!s) return;
  $("state").textContent = s.error ? `master ${s.master}: ${s.error}` : `master ${s.master} · ${s.jobs.length} jobs · ${s.workers.length} workers`;
  $("state").className = s.error ? "down" : "";
  if (selected === null && s.jobs.length) selected = s.jobs[s.jobs.length - 1].id;
  $("jobs").innerHTML = s.jobs.slice().reverse().map(jobRow).join("");
  $("workers").innerHTML = s.workers.map(w =>
    `<tr><td>${esc(w.id)}</td><td>${esc(w.hostname)}</td><td class="n">${w.threads}</td>` +
    `<td class="n">${w.in_flight}</td><td class="n">${w.completed}</td>` +
    `<td class="n">${fmt(w.evaluations_per_second, 3)}</td></tr>`).join("");
  const j = s.jobs.find(x => x.id === selected);
  if (j) detail(j);
}
const source = new EventSource("/events");
source.onmessage = (e) => {
  window.lastState = JSON.parse(e.data);
  document.body.dataset.events = ++events;
  render(window.lastState);
};
source.onerror = () => { $("state").textContent = "dashboard server unreachable, retrying…"; $("state").className = "down"; };
</script></body></html>
)HTML";
  return kPage;
}

}  // namespace shepherd::dashboard
