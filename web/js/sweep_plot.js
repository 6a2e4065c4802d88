// sweep_plot.js: a sweep's chosen metric against one swept parameter, one trace per value of the others.
import { axis, draw, emptyPlot, wantsLog, COLOURS } from './plots.js';
import { paramName, valueLabel, num } from './format.js';

const key = (v) => (typeof v === 'object' && v !== null ? JSON.stringify(v) : String(v));

// The study's parameters split into numeric (usable as an x axis) and discrete ones.
export function sweepAxes(study, trials) {
  const params = study.parameters || [];
  const variants = !!(study.spec && Array.isArray(study.spec.variants)) || params.includes('variant');
  const numeric = [], discrete = [];
  for (const p of params) {
    const vals = trials.map((t) => t.params && t.params[p]).filter((v) => v !== undefined && v !== null);
    const distinct = new Set(vals.map(key));
    if (vals.length && vals.every((v) => typeof v === 'number') && distinct.size > 1) numeric.push(p);
    else if (distinct.size > 1) discrete.push(p);
  }
  return { variants, numeric, discrete, params };
}

function hoverText(t, metric) {
  const ps = Object.entries(t.params || {}).map(([k, v]) => `${paramName(k)} = ${valueLabel(v)}`);
  return [`trial ${t.trial} (${t.status})`, ...ps, `${metric} = ${num(t.metrics[metric])}`].join('<br>');
}

// Draws into div; opts {metric, xAxis}. Returns the number of plotted points.
export async function drawSweepPlot(div, study, trials, { metric, xAxis }) {
  const ax = sweepAxes(study, trials);
  const pts = trials.filter((t) => t.metrics && typeof t.metrics[metric] === 'number' && Number.isFinite(t.metrics[metric]));
  if (!metric) { emptyPlot(div, 'This study records no metric yet.'); return 0; }
  if (!pts.length) { emptyPlot(div, `No trial has a value of ${metric} yet.`); return 0; }

  let xName, xOf, groupOf, xType = 'linear', xLabel;
  if (ax.variants) {
    xName = 'trial'; xLabel = 'trial (grid number)';
    xOf = (t) => t.trial;
    groupOf = (t) => (t.params && t.params.case !== undefined ? `case = ${t.params.case}` : 'trials');
  } else {
    const numericX = xAxis && ax.numeric.includes(xAxis) ? xAxis : ax.numeric[0];
    const x = numericX || xAxis || ax.discrete[0] || ax.params[0];
    xName = x; xLabel = null;
    if (!x) { xOf = (t) => t.trial; xName = 'trial'; xLabel = 'trial'; }
    else if (numericX) {
      xOf = (t) => t.params[x];
      if (wantsLog(x, pts.map(xOf))) xType = 'log';
    } else { xOf = (t) => valueLabel(t.params[x]); xType = 'category'; }
    const others = [...ax.numeric, ...ax.discrete].filter((p) => p !== x);
    groupOf = (t) => (others.length
      ? others.map((p) => `${paramName(p)} = ${valueLabel(t.params[p])}`).join(', ') : 'all trials');
  }

  const groups = new Map();
  for (const t of pts) {
    const g = groupOf(t);
    if (!groups.has(g)) groups.set(g, []);
    groups.get(g).push(t);
  }
  const traces = [];
  let i = 0;
  for (const [name, ts] of groups) {
    if (xType !== 'category') ts.sort((a, b) => xOf(a) - xOf(b));
    const colour = COLOURS[i++ % COLOURS.length];
    traces.push({
      type: 'scatter', mode: ax.variants ? 'markers' : 'lines+markers', name,
      x: ts.map(xOf), y: ts.map((t) => t.metrics[metric]),
      text: ts.map((t) => hoverText(t, metric)), hoverinfo: 'text',
      customdata: ts.map((t) => t.id),
      marker: { size: 8, color: colour, symbol: ts.map((t) => (t.status === 'complete' ? 'circle' : 'x')) },
      line: { color: colour, width: 2 },
    });
  }
  const xTitle = xLabel || (xName === 'trial' ? 'trial' : undefined);
  await draw(div, traces, {
    xaxis: axis(paramName(xName), { type: xType }, xTitle ? xTitle : undefined),
    yaxis: axis(metric),
    title: { text: `${metric} against ${xTitle || paramName(xName)}`, font: { size: 13 } },
    showlegend: traces.length > 1 || traces[0].name !== 'all trials',
  }, { clickTrial: true });
  return pts.length;
}
