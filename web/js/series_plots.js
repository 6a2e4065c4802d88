// series_plots.js: a trial's time series grouped by prefix into plots (#force-plot first), units on every axis.
import { h } from './dom.js';
import { axis, draw, emptyPlot, COLOURS } from './plots.js';
import { unitOf } from './units.js';

const GROUPS = [
  { id: 'force-plot', title: 'Fluid force on the hull', test: (c) => /^f[xyz]$/.test(c), unit: 'N', label: 'force', hide: ['fy'] },
  { id: 'support-plot', title: 'Load to the ground (support)', test: (c) => /^support_/.test(c), unit: 'N', label: 'load' },
  { id: 'tension-plot', title: 'Line tension at the fairleads', test: (c) => /^tension_\d+$/.test(c), unit: 'N', label: 'tension' },
  { id: 'anchor-plot', title: 'Line tension at the anchors', test: (c) => /^anchor_tension_\d+$/.test(c), unit: 'N', label: 'tension' },
  { id: 'accel-plot', title: 'Acceleration of the centre of gravity', test: (c) => /^a[xyz]$/.test(c), unit: 'm/s²', label: 'acceleration' },
  { id: 'attitude-plot', title: 'Roll, pitch and yaw', test: (c) => /^(roll|pitch|yaw)$/.test(c), unit: 'deg', label: 'angle' },
  { id: 'position-plot', title: 'Centre of gravity', test: (c) => /^[xyz]$/.test(c), unit: 'm', label: 'position' },
  { id: 'moment-plot', title: 'Fluid moment about the centre of gravity', test: (c) => /^m[xyz]$/.test(c), unit: 'N m', label: 'moment' },
  { id: 'front-plot', title: 'Water front', test: (c) => /^front_x$/.test(c), unit: 'm' },
];

// [{id, title, columns, y2columns?, unit, unit2?}] covering every column but t.
export function groupColumns(names) {
  const cols = names.filter((c) => c !== 't');
  const used = new Set();
  const out = [];
  for (const g of GROUPS) {
    const cs = cols.filter((c) => !used.has(c) && g.test(c));
    if (!cs.length) continue;
    cs.forEach((c) => used.add(c));
    out.push({ id: g.id, title: g.title, columns: cs, unit: g.unit, label: g.label, hide: g.hide || [] });
  }
  // Probes: NAME with NAME_u/_v/_w (elevation and velocity) share one plot on two axes.
  for (const c of cols) {
    if (used.has(c)) continue;
    const vel = cols.filter((v) => !used.has(v) && new RegExp(`^${c.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}_[uvw]$`).test(v));
    if (!vel.length) continue;
    [c, ...vel].forEach((v) => used.add(v));
    out.push({ id: `probe-${c}-plot`, title: `Probe ${c}: elevation and velocity`, columns: [c], unit: 'm', label: 'elevation',
               y2columns: vel, unit2: 'm/s', hide: vel.filter((v) => !/_u$/.test(v)) });
  }
  // Whatever is left, one plot per unit.
  const byUnit = new Map();
  for (const c of cols) {
    if (used.has(c)) continue;
    const u = unitOf(c);
    if (!byUnit.has(u)) byUnit.set(u, []);
    byUnit.get(u).push(c);
  }
  for (const [u, cs] of byUnit) {
    out.push({ id: `other-${cs[0]}-plot`.replace(/[^\w-]/g, '_'), title: cs.join(', '), columns: cs, unit: u, hide: [] });
  }
  return out;
}

function traces(series, cols, hide, yaxis, offset) {
  return cols.map((c, i) => ({
    type: 'scatter', mode: 'lines', name: c, x: series.t, y: series[c], yaxis,
    line: { width: 1.5, color: COLOURS[(i + offset) % COLOURS.length], dash: yaxis === 'y2' ? 'dot' : 'solid' },
    visible: hide.includes(c) ? 'legendonly' : true,
  }));
}

// Builds the plot cards into `container` and draws them; resolves when every plot is drawn.
export async function drawSeries(container, data) {
  const groups = groupColumns(data.names || Object.keys(data.series || {}));
  const jobs = [];
  if (!groups.some((g) => g.id === 'force-plot')) {
    const div = h('div', { id: 'force-plot', class: 'plot small-plot' });
    container.appendChild(h('div', { class: 'card plot-card' }, h('h3', null, 'Fluid force on the hull'), div));
    emptyPlot(div, 'This trial has no force series (no shelter in its scene).');
  }
  for (const g of groups) {
    const div = h('div', { id: g.id, class: 'plot small-plot' });
    container.appendChild(h('div', { class: 'card plot-card' }, h('h3', null, g.title), div));
    const ts = [...traces(data.series, g.columns, g.hide, 'y', 0),
                ...(g.y2columns ? traces(data.series, g.y2columns, g.hide, 'y2', g.columns.length) : [])];
    const yLabel = (cols, unit) => `${g.label || (cols.length === 1 ? cols[0] : cols.join(', '))}${unit ? ` (${unit})` : ''}`;
    const layout = {
      xaxis: axis('t', {}, 't (s)'),
      yaxis: axis(g.columns[0], {}, yLabel(g.columns, g.unit)),
      margin: { l: 64, r: g.y2columns ? 64 : 18, t: 12, b: 48 },
      legend: { orientation: 'h', y: 1.02, yanchor: 'bottom', x: 0, font: { size: 11 } },
      height: 300,
    };
    if (g.y2columns) layout.yaxis2 = axis(g.y2columns[0], { overlaying: 'y', side: 'right', showgrid: false }, `velocity (${g.unit2})`);
    jobs.push(draw(div, ts, layout));
  }
  await Promise.all(jobs);
}
