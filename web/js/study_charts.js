// study_charts.js: the study page's plots and their selects (#metric, #x-axis; #parcoords, #pareto for optimisations).
import { h, replace } from './dom.js';
import { paramName } from './format.js';
import { withUnit } from './units.js';
import { sweepAxes, drawSweepPlot } from './sweep_plot.js';
import { drawObjectivePlot, drawParcoords, drawPareto, objectiveMetric } from './opt_plots.js';

function metricNames(study, trials) {
  const names = [...(study.record || [])];
  const seen = new Set(names);
  for (const t of trials) {
    for (const [k, v] of Object.entries(t.metrics || {})) {
      if (!seen.has(k) && typeof v === 'number') { seen.add(k); names.push(k); }
    }
  }
  return names;
}

// Fill a select with [value, label] pairs, keeping the current choice when it is still offered.
function setOptions(select, pairs, fallback) {
  const sig = pairs.map((p) => p[0]).join('\n');
  if (select.dataset.sig === sig) return;
  const keep = select.value;
  replace(select, ...pairs.map(([v, l]) => h('option', { value: v }, l)));
  select.dataset.sig = sig;
  const values = pairs.map((p) => p[0]);
  select.value = values.includes(keep) ? keep : (values.includes(fallback) ? fallback : (values[0] || ''));
}

export function studyCharts(study) {
  const isOpt = study.kind === 'optimize';
  const metric = h('select', { id: 'metric', 'aria-label': 'metric' });
  const xAxis = h('select', { id: 'x-axis', 'aria-label': 'x axis' });
  const plot = h('div', { id: 'study-plot', class: 'plot' });
  const xLabel = h('label', { for: 'x-axis' }, ' against ');
  const controls = h('div', { class: 'controls' }, h('label', { for: 'metric' }, isOpt ? 'Value ' : 'Metric '), metric, xLabel, xAxis);
  const parcoords = isOpt ? h('div', { id: 'parcoords', class: 'plot' }) : null;
  const pareto = isOpt ? h('div', { id: 'pareto', class: 'plot' }) : null;
  const px = h('select', { id: 'pareto-x', 'aria-label': 'Pareto x metric' });
  const py = h('select', { id: 'pareto-y', 'aria-label': 'Pareto y metric' });
  let last = { study, trials: [] };

  const el = h('section', { class: 'card charts' },
    h('h2', null, isOpt ? 'Evaluations' : 'Sweep'), controls, plot,
    isOpt ? h('div', { class: 'opt-grid' },
      h('div', null, h('h3', null, 'Parallel coordinates'), parcoords),
      h('div', null, h('h3', null, 'Two metrics, non-dominated designs'),
        h('div', { class: 'controls' }, h('label', { for: 'pareto-x' }, 'x '), px, h('label', { for: 'pareto-y' }, ' y '), py),
        pareto)) : null);

  async function drawMain() {
    const { study: s, trials } = last;
    if (isOpt) await drawObjectivePlot(plot, s, trials, metric.value || 'objective');
    else await drawSweepPlot(plot, s, trials, { metric: metric.value, xAxis: xAxis.value });
  }
  async function drawPar() { if (isOpt) await drawPareto(pareto, last.trials, px.value, py.value); }

  metric.addEventListener('change', () => { drawMain(); });
  xAxis.addEventListener('change', () => { drawMain(); });
  px.addEventListener('change', () => { drawPar(); });
  py.addEventListener('change', () => { drawPar(); });

  return {
    el,
    async update(s, trials) {
      last = { study: s, trials };
      const names = metricNames(s, trials);
      const labelled = names.map((n) => [n, withUnit(n)]);
      if (isOpt) {
        const obj = objectiveMetric(s);
        setOptions(metric, [['objective', `objective${obj ? ` (${obj})` : ''}`], ...labelled], 'objective');
        xAxis.hidden = true; xLabel.hidden = true;
        setOptions(px, labelled, obj || names[0]);
        const base = (n) => n.replace(/_star$/, '');
        const second = names.find((n) => base(n) !== base(px.value) && !/_star$/.test(n)) || names.find((n) => n !== px.value);
        setOptions(py, labelled, second);
        await Promise.all([drawMain(), drawParcoords(parcoords, s, trials), drawPar()]);
      } else {
        const ax = sweepAxes(s, trials);
        setOptions(metric, labelled, (s.record && s.record[0]) || (names.includes('fx_max') ? 'fx_max' : names[0]));
        const xs = ax.variants ? [] : (ax.numeric.length ? ax.numeric : ax.discrete);
        setOptions(xAxis, xs.map((p) => [p, withUnit(p, paramName(p))]), xs[0]);
        xAxis.hidden = xs.length < 2; xLabel.hidden = xs.length < 2;
        await drawMain();
      }
    },
  };
}
