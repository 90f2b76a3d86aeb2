// The replay page's style and script (replay.cc puts them in the page).
#include "replay_script.h"

namespace shepherd::experiment {

const char* const kReplayStyle = R"css(
body { font-family: sans-serif; margin: 16px; background: #f3f3f3; color: #202020; }
h1 { font-size: 18px; margin: 0 0 6px 0; }
#info { font-size: 13px; margin-bottom: 8px; }
#info code { background: #e4e4e4; padding: 1px 4px; word-break: break-all; }
#main { display: flex; gap: 16px; align-items: flex-start; flex-wrap: wrap; }
#side { font-size: 13px; max-width: 400px; }
#controls { margin: 8px 0; display: flex; gap: 10px; align-items: center; font-size: 13px; }
#scrub { width: 420px; }
.legend span.swatch { display: inline-block; width: 12px; height: 12px; border-radius: 50%;
  vertical-align: middle; margin-right: 4px; }
#readout { font-size: 15px; margin: 8px 0; }
#arena-view { cursor: grab; background: #ffffff; touch-action: none; }
#arena-view circle.shepherd, #arena-view circle.sheep { cursor: pointer; }
#ids text { font-size: 11px; fill: #000000; paint-order: stroke; stroke: #ffffff; stroke-width: 3px;
  pointer-events: none; }
#inspect { font-size: 13px; margin: 8px 0; padding: 6px 8px; background: #ffffff; border: 1px solid #cccccc; }
#inspect table { border-collapse: collapse; } #inspect td { padding: 1px 6px 1px 0; }
circle.picked { stroke: #d02020 !important; stroke-width: 4 !important; }
)css";

const char* const kReplayScript = R"js(
(function () {
  var D = JSON.parse(document.getElementById('trace').textContent);
  var NS = 'http://www.w3.org/2000/svg';
  var last = D.score.length - 1;
  var robots = document.getElementById('robots'), trails = document.getElementById('trails');
  var scrub = document.getElementById('scrub'), play = document.getElementById('play');
  var speed = document.getElementById('speed'), trailMode = document.getElementById('trail');
  var readout = document.getElementById('readout'), cursor = document.getElementById('cursor');
  var chart = document.getElementById('score-chart');
  var cl = parseFloat(chart.getAttribute('data-left')), cw = parseFloat(chart.getAttribute('data-width'));
  function px(v) { return D.half + v * 1e-4 * D.ppm; }
  function py(v) { return D.half - v * 1e-4 * D.ppm; }
  var bodies = [], heads = [], paths = [], labels = [], picked = -1;
  var arenaSvg = document.getElementById('arena-view'), ids = document.getElementById('ids');
  var showIds = document.getElementById('show-ids'), inspect = document.getElementById('inspect');
  var full = arenaSvg.getAttribute('viewBox').split(' ').map(parseFloat), box = full.slice();
  D.robots.forEach(function (r) {
    var p = document.createElementNS(NS, 'polyline');
    p.setAttribute('fill', 'none');
    p.setAttribute('stroke', r.shepherd ? '#1d4f9a' : '#8a6a10');
    p.setAttribute('stroke-opacity', '0.55');
    p.setAttribute('stroke-width', r.shepherd ? '1.6' : '1.2');
    trails.appendChild(p); paths.push(p);
    var c = document.createElementNS(NS, 'circle');
    c.setAttribute('r', D.radius);
    c.setAttribute('class', r.shepherd ? 'shepherd' : 'sheep');
    c.setAttribute('stroke', r.shepherd ? '#000000' : '#505050');
    c.setAttribute('stroke-width', r.shepherd ? '3' : '1');
    c.setAttribute('id', 'robot-' + r.id);
    c.addEventListener('click', function (e) { pick(r.id); e.stopPropagation(); });
    robots.appendChild(c); bodies.push(c);
    var label = document.createElementNS(NS, 'text');
    label.textContent = r.id;
    ids.appendChild(label); labels.push(label);
    var l = document.createElementNS(NS, 'line');
    l.setAttribute('stroke', '#000000'); l.setAttribute('stroke-width', '1.5');
    l.setAttribute('pointer-events', 'none');  // a click on the heading picks the robot
    robots.appendChild(l); heads.push(l);
  });
  var step = 0, playing = true, lastTime = null, carry = 0;
  function show(t) {
    step = Math.max(0, Math.min(last, t | 0));
    var from = trailMode.value === 'all' ? 0 : Math.max(0, step - parseInt(trailMode.value, 10));
    D.robots.forEach(function (r, i) {
      var x = px(r.x[step]), y = py(r.y[step]), h = r.h[step] * 1e-3;
      bodies[i].setAttribute('cx', x); bodies[i].setAttribute('cy', y);
      bodies[i].setAttribute('fill', D.colors[r.led.charCodeAt(step) - 48]);
      heads[i].setAttribute('x1', x); heads[i].setAttribute('y1', y);
      heads[i].setAttribute('x2', x + D.radius * Math.cos(h));
      heads[i].setAttribute('y2', y - D.radius * Math.sin(h));
      var pts = [];
      if (trailMode.value !== 'none') {
        for (var k = from; k <= step; k += 2) pts.push(px(r.x[k]).toFixed(1) + ',' + py(r.y[k]).toFixed(1));
        pts.push(x.toFixed(1) + ',' + y.toFixed(1));
      }
      paths[i].setAttribute('points', pts.join(' '));
      labels[i].setAttribute('x', x + D.radius + 2); labels[i].setAttribute('y', y - D.radius);
    });
    ids.setAttribute('display', showIds.checked ? 'inline' : 'none');
    describe();
    scrub.value = step;
    var cx = cl + cw * step / Math.max(1, last);
    cursor.setAttribute('x1', cx); cursor.setAttribute('x2', cx);
    readout.textContent = 't = ' + (step * D.period).toFixed(1) + ' s (step ' + step + ' of ' +
        last + '), score = ' + D.score[step];
  }
  // The picked robot at this step: what its controller read, its LED and its FSM state.
  var LEDS = ['off', 'cyan', 'magenta', 'yellow'], GROUND = ['black', 'gray', 'white'];
  var CAMERA = ['cyan', 'magenta', 'yellow'];
  function describe() {
    if (picked < 0) { inspect.textContent = 'Click a robot to see what it sensed at this step.'; return; }
    var r = D.robots[picked], v = r.in[step], rows = [];
    rows.push(['robot', r.id + (r.shepherd ? ' (shepherd)' : ' (sheep)') + ', step ' + step]);
    rows.push(['LED', LEDS[r.led.charCodeAt(step) - 48]]);
    rows.push(['FSM state', r.fsm[step] < 0 ? (r.shepherd ? 'not a state machine' : 'sheep') : 'S' + r.fsm[step]]);
    if (step === 0) {
      rows.push(['sensors', 'none yet (initial placement)']);
    } else {
      rows.push(['proximity', v.slice(0, 8).map(function (p) { return (p / 100).toFixed(2); }).join(' ')]);
      rows.push(['ground', GROUND[v[8]]]);
      CAMERA.forEach(function (c, k) {
        var x = v[10 + 2 * k] / 1000, y = v[11 + 2 * k] / 1000;
        rows.push(['camera ' + c, (v[9] >> k) & 1 ? 'seen, vector (' + x.toFixed(3) + ', ' + y.toFixed(3) + ')' : 'not seen']);
      });
    }
    inspect.innerHTML = '<table>' + rows.map(function (row) {
      return '<tr><td>' + row[0] + '</td><td class="v">' + row[1] + '</td></tr>';
    }).join('') + '</table>';
  }
  function pick(id) {
    if (picked >= 0) bodies[picked].classList.remove('picked');
    picked = id;
    if (picked >= 0) bodies[picked].classList.add('picked');
    describe();
  }
  // Zoom (wheel, about the pointer) and pan (drag) by the arena's viewBox.
  function setBox() { arenaSvg.setAttribute('viewBox', box.map(function (b) { return b.toFixed(2); }).join(' ')); }
  function toArena(e) {
    var rect = arenaSvg.getBoundingClientRect();
    return [box[0] + (e.clientX - rect.left) / rect.width * box[2], box[1] + (e.clientY - rect.top) / rect.height * box[3]];
  }
  arenaSvg.addEventListener('wheel', function (e) {
    e.preventDefault();
    var p = toArena(e), f = e.deltaY > 0 ? 1.25 : 0.8;
    var w = Math.min(full[2], Math.max(full[2] / 20, box[2] * f)), s = w / box[2];
    box = [p[0] - (p[0] - box[0]) * s, p[1] - (p[1] - box[1]) * s, w, box[3] * s];
    setBox();
  }, { passive: false });
  var drag = null;
  arenaSvg.addEventListener('pointerdown', function (e) { drag = [e.clientX, e.clientY, box[0], box[1]]; });
  window.addEventListener('pointermove', function (e) {
    if (!drag) return;
    var rect = arenaSvg.getBoundingClientRect();
    box[0] = drag[2] - (e.clientX - drag[0]) / rect.width * box[2];
    box[1] = drag[3] - (e.clientY - drag[1]) / rect.height * box[3];
    setBox();
  });
  window.addEventListener('pointerup', function () { drag = null; });
  document.getElementById('reset-view').addEventListener('click', function () { box = full.slice(); setBox(); });
  showIds.addEventListener('change', function () { show(step); });
  function setPlaying(p) {
    playing = p; play.textContent = p ? 'Pause' : 'Play'; lastTime = null; carry = 0;
    if (p && step >= last) show(0);
  }
  function tick(now) {
    if (playing) {
      if (lastTime !== null) {
        carry += (now - lastTime) / 1000 / D.period * parseFloat(speed.value);
        var n = Math.floor(carry);
        if (n > 0) { carry -= n; show(step + n); }
        if (step >= last) setPlaying(false);
      }
      lastTime = now;
    }
    window.requestAnimationFrame(tick);
  }
  play.addEventListener('click', function () { setPlaying(!playing); });
  scrub.addEventListener('input', function () { setPlaying(false); show(parseInt(scrub.value, 10)); });
  trailMode.addEventListener('change', function () { show(step); });
  document.addEventListener('keydown', function (e) {
    if (e.key === ' ') { setPlaying(!playing); e.preventDefault(); }
    if (e.key === 'ArrowRight') { setPlaying(false); show(step + 1); }
    if (e.key === 'ArrowLeft') { setPlaying(false); show(step - 1); }
  });
  scrub.max = last;
  var m = /step=(\d+)/.exec(window.location.hash);
  var r0 = /robot=(\d+)/.exec(window.location.hash);
  if (r0 && parseInt(r0[1], 10) < D.robots.length) pick(parseInt(r0[1], 10));
  if (m) { show(parseInt(m[1], 10)); setPlaying(false); } else { show(0); setPlaying(true); }
  window.requestAnimationFrame(tick);
})();
)js";


}  // namespace shepherd::experiment
