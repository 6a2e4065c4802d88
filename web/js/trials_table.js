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
