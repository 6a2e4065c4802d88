// trials_table.js: the column set of a study's trials table (#trials): number, status, parameters, metrics.
import { h } from './dom.js';
import { num, paramName, valueLabel } from './format.js';
import { badge } from './widgets.js';
import { unitOf } from './units.js';

const sortable = (v) => (typeof v === 'object' && v !== null ? JSON.stringify(v) : v);

// The metrics shown as columns: the study's record, or (none recorded) the first few metrics seen.
export function tableMetrics(study, trials) {
  if (study.record && study.record.length) return study.record;
  const seen = [];
  for (const t of trials) {
    for (const k of Object.keys(t.metrics || {})) if (!seen.includes(k)) seen.push(k);
    if (seen.length >= 8) break;
  }
  return seen.slice(0, 8);
}

// A scenario study stores each design as one trial per scenario, numbered
// design x scenarios + scenario: the trial of each design whose objective metric is largest, its
// worst case, which the study minimises.
export function worstScenarioTrials(study, trials) {
  const spec = study.spec || {};
  const n = Array.isArray(spec.scenarios) ? spec.scenarios.length : 0;
  const worst = new Set();
  if (!n) return worst;
  const objective = typeof spec.objective === 'string' ? spec.objective
    : (Array.isArray(spec.objective) && spec.objective[0] ? spec.objective[0].metric : null);
  const best = new Map();
  for (const t of trials) {
    const v = t.metrics ? t.metrics[objective] : undefined;
    if (t.status !== 'complete' || typeof v !== 'number') continue;
    const design = Math.floor(t.trial / n);
    if (!best.has(design) || v > best.get(design).v) best.set(design, { v, trial: t.trial });
  }
  for (const { trial } of best.values()) worst.add(trial);
  return worst;
}

export function trialColumns(study, trials) {
  const cols = [
    { key: 'trial', label: '#', numeric: true, render: (t) => h('a', { href: `#/trial/${t.id}` }, String(t.trial)) },
    { key: 'status', label: 'status', render: (t) => badge(t.status) },
  ];
  for (const p of study.parameters || []) {
    const u = unitOf(p);
    cols.push({ key: `p:${p}`, label: paramName(p) + (u ? ` (${u})` : ''), value: (t) => sortable((t.params || {})[p]),
                numeric: trials.some((t) => typeof (t.params || {})[p] === 'number'),
                render: (t) => valueLabel((t.params || {})[p]) });
  }
  if (study.spec && Array.isArray(study.spec.scenarios)) {
    const worst = worstScenarioTrials(study, trials);
    const n = study.spec.scenarios.length;
    cols.push(
      { key: 'design', label: 'design', numeric: true, value: (t) => Math.floor(t.trial / n) },
      { key: 'scenario', label: 'scenario', value: (t) => (t.params || {}).scenario,
        render: (t) => (worst.has(t.trial)
          ? h('span', { class: 'worst', title: 'this design\'s worst case: the scenario its objective is' }, `${(t.params || {}).scenario} (worst)`)
          : String((t.params || {}).scenario ?? '—')) });
  }
  if (study.kind === 'optimize') {
    cols.push(
      { key: 'phase', label: 'phase', render: (t) => t.phase || '—' },
      { key: 'objective', label: 'objective', numeric: true, render: (t) => num(t.objective) },
      { key: 'feasible', label: 'feasible', value: (t) => (t.feasible === undefined ? null : String(t.feasible)),
        render: (t) => (t.feasible === undefined || t.feasible === null ? '—' : (t.feasible ? 'yes' : h('span', { class: 'bad' }, 'no'))) });
  }
  for (const m of tableMetrics(study, trials)) {
    const u = unitOf(m);
    cols.push({ key: `m:${m}`, label: m + (u ? ` (${u})` : ''), numeric: true,
                value: (t) => (t.metrics ? t.metrics[m] : null),
                render: (t) => ((t.screening || []).includes(m)
                  ? h('span', { class: 'screening', title: 'screening-grade: computed at a dp / L outside this metric\'s converged range in the accuracy-cost study; good for ranking, not for sizing' },
                    num(t.metrics ? t.metrics[m] : null), '~')
                  : num(t.metrics ? t.metrics[m] : null)) });
  }
  cols.push(
    { key: 'fidelity_dp', label: 'dp (m)', numeric: true, render: (t) => num(t.fidelity_dp) },
    { key: 'wall_s', label: 'wall (s)', numeric: true, render: (t) => num(t.wall_s, 3) },
    { key: 'cache_hit', label: 'cached', value: (t) => String(!!t.cache_hit), render: (t) => (t.cache_hit ? 'yes' : '') },
    { key: 'reason', label: 'reason', render: (t) => (t.reason ? h('span', { class: 'reason', title: t.reason }, t.reason) : '') });
  return cols;
}
