// opt_plots.js: optimisation plots: objective per evaluation with best-so-far, parallel coordinates, Pareto scatter.
import { axis, draw, emptyPlot, COLOURS } from './plots.js';
import { paramName, valueLabel, num } from './format.js';
import { withUnit } from './units.js';

// The objective's metric name (a single metric) or null (a weighted sum).
export function objectiveMetric(study) {
  const o = study.spec && study.spec.objective;
  return typeof o === 'string' ? o : null;
}

export function objectiveOf(t, study) {
  if (typeof t.objective === 'number' && Number.isFinite(t.objective)) return t.objective;
  const m = objectiveMetric(study);
  const v = m && t.metrics ? t.metrics[m] : undefined;
  return typeof v === 'number' && Number.isFinite(v) ? v : null;
}

function label(t) {
  const ps = Object.entries(t.params || {}).map(([k, v]) => `${paramName(k)} = ${valueLabel(v)}`);
  const tags = [t.status, t.phase, t.feasible === false ? 'infeasible' : null].filter(Boolean).join(', ');
  return [`trial ${t.trial} (${tags})`, ...ps, t.reason ? `reason: ${t.reason}` : null].filter(Boolean).join('<br>');
}

const CLASSES = [
  { name: 'feasible', test: (t) => t.status === 'complete' && t.feasible !== false, symbol: 'circle', color: COLOURS[0] },
  { name: 'infeasible', test: (t) => t.status === 'complete' && t.feasible === false, symbol: 'x', color: COLOURS[1] },
  { name: 'pruned', test: (t) => t.status === 'pruned', symbol: 'triangle-down', color: '#868e96' },
  { name: 'unstable / failed', test: (t) => t.status === 'unstable' || t.status === 'failed', symbol: 'square-open', color: COLOURS[4] },
];

// Value per evaluation in trial order: `metric` = 'objective' or a metric name.
export async function drawObjectivePlot(div, study, trials, metric) {
  const useObjective = metric === 'objective';
  const valueOf = (t) => {
    if (t.status === 'pruned') return null;          // a pruned design's objective is a penalty: pin it at the top
    if (useObjective) return objectiveOf(t, study);
    const v = t.metrics ? t.metrics[metric] : undefined;
    return typeof v === 'number' && Number.isFinite(v) ? v : null;
  };
  const ts = trials.slice().sort((a, b) => a.trial - b.trial);
  const vals = ts.map(valueOf).filter((v) => v !== null);
  if (!ts.length) { emptyPlot(div, 'No evaluation yet.'); return; }
  const hi = vals.length ? Math.max(...vals) : 1, lo = vals.length ? Math.min(...vals) : 0;
  const pinY = hi + 0.05 * (hi - lo || Math.abs(hi) || 1);   // where points without a value sit
  const objName = objectiveMetric(study);
  const yName = useObjective ? (objName || 'objective') : metric;
  const traces = [];
  for (const c of CLASSES) {
    const sel = ts.filter(c.test);
    if (!sel.length) continue;
    traces.push({
      type: 'scatter', mode: 'markers', name: c.name,
      x: sel.map((t) => t.trial), y: sel.map((t) => (valueOf(t) === null ? pinY : valueOf(t))),
      text: sel.map((t) => label(t) + (valueOf(t) === null
        ? `<br>(not simulated: drawn at the top${typeof t.objective === 'number' ? `; penalty objective ${num(t.objective)}` : ''})`
        : `<br>${yName} = ${num(valueOf(t))}`)),
      hoverinfo: 'text', customdata: sel.map((t) => t.id),
      marker: { symbol: sel.map((t) => (t.phase === 'refine' && c.symbol === 'circle' ? 'diamond' : c.symbol)),
                size: 9, color: c.color, line: { width: 1, color: c.color } },
    });
  }
  if (useObjective) {
    const bx = [], by = [];
    let best = Infinity;
    for (const t of ts) {
      const v = valueOf(t);
      if (t.status === 'complete' && t.feasible !== false && v !== null && v < best) best = v;
      if (Number.isFinite(best)) { bx.push(t.trial); by.push(best); }
    }
    if (bx.length) traces.push({ type: 'scatter', mode: 'lines', name: 'best feasible so far', x: bx, y: by,
                                 line: { shape: 'hv', color: COLOURS[2], width: 2 }, hoverinfo: 'x+y' });
  }
  await draw(div, traces, {
    xaxis: axis('evaluation', {}, 'evaluation (trial number)'),
    yaxis: axis(yName, {}, useObjective && !objName ? 'objective (weighted sum, dimensionless)' : undefined),
    title: { text: `${useObjective ? 'Objective' : metric} per evaluation (lower is better)`, font: { size: 13 } },
  }, { clickTrial: true });
}

// Parallel coordinates over the variables (choices as indices) and the objective.
export async function drawParcoords(div, study, trials) {
  const vars = (study.spec && study.spec.variables) || {};
  const ts = trials.filter((t) => t.status === 'complete' && objectiveOf(t, study) !== null);
  if (!ts.length) { emptyPlot(div, 'No simulated evaluation with an objective value yet.'); return; }
  const short = (ptr) => paramName(ptr).split('/').slice(-2).join('/').replace(/^(hull|mooring)\//, '');
  const dims = [];
  for (const [ptr, v] of Object.entries(vars)) {
    const name = short(ptr);
    if (Array.isArray(v.choices)) {
      const labels = v.choices.map(valueLabel);
      dims.push({ label: name, values: ts.map((t) => Math.max(0, labels.indexOf(valueLabel(t.params[ptr])))),
                  tickvals: labels.map((_, i) => i), ticktext: labels, range: [0, Math.max(1, labels.length - 1)] });
    } else if (v.scale === 'log' && v.min > 0) {
      dims.push({ label: `log10 ${withUnit(ptr, name)}`, values: ts.map((t) => Math.log10(t.params[ptr])),
                  range: [Math.log10(v.min), Math.log10(v.max)] });
    } else {
      dims.push({ label: withUnit(ptr, name), values: ts.map((t) => t.params[ptr]),
                  range: typeof v.min === 'number' ? [v.min, v.max] : undefined });
    }
  }
  const objName = objectiveMetric(study) || 'objective';
  const obj = ts.map((t) => objectiveOf(t, study));
  dims.push({ label: withUnit(objName), values: obj });
  await draw(div, [{
    type: 'parcoords', dimensions: dims, labelangle: -18, labelside: 'top',
    line: { color: obj, colorscale: 'Viridis', reversescale: true, showscale: true,
            colorbar: { title: { text: objName } } },
  }], { margin: { l: 120, r: 90, t: 110, b: 30 }, height: 440,
         title: { text: 'Simulated designs (colour: objective, pruned ones left out)', font: { size: 13 }, y: 0.98 } });
}

// Pareto scatter of two metrics (both minimised): non-dominated complete designs marked.
export async function drawPareto(div, trials, xm, ym) {
  const ok = (v) => typeof v === 'number' && Number.isFinite(v);
  const ts = trials.filter((t) => t.status === 'complete' && t.metrics && ok(t.metrics[xm]) && ok(t.metrics[ym]));
  if (!ts.length) { emptyPlot(div, `No complete design has both ${xm} and ${ym}.`); return; }
  const front = ts.filter((a) => !ts.some((b) => b !== a && b.metrics[xm] <= a.metrics[xm] && b.metrics[ym] <= a.metrics[ym]
                                              && (b.metrics[xm] < a.metrics[xm] || b.metrics[ym] < a.metrics[ym])));
  front.sort((a, b) => a.metrics[xm] - b.metrics[xm]);
  const set = new Set(front);
  const rest = ts.filter((t) => !set.has(t));
  const pt = (sel, extra) => ({
    type: 'scatter', x: sel.map((t) => t.metrics[xm]), y: sel.map((t) => t.metrics[ym]),
    text: sel.map((t) => `${label(t)}<br>${xm} = ${num(t.metrics[xm])}<br>${ym} = ${num(t.metrics[ym])}`),
    hoverinfo: 'text', customdata: sel.map((t) => t.id), ...extra,
  });
  const traces = [
    pt(rest, { mode: 'markers', name: 'dominated', marker: { size: 8, color: '#adb5bd',
               symbol: rest.map((t) => (t.feasible === false ? 'x' : 'circle')) } }),
    pt(front, { mode: 'lines+markers', name: 'non-dominated', line: { shape: 'hv', color: COLOURS[1], width: 1.5, dash: 'dot' },
                marker: { size: 12, color: COLOURS[1], symbol: front.map((t) => (t.feasible === false ? 'x' : 'star')) } }),
  ];
  await draw(div, traces, {
    xaxis: axis(xm), yaxis: axis(ym),
    title: { text: `${ym} against ${xm} (both minimised; × = infeasible)`, font: { size: 13 } },
  }, { clickTrial: true });
}
