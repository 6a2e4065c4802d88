// study_header.js: the study page's header: name, kind, status, progress with ETA, counts and the best result.
import { h } from './dom.js';
import { num, duration, dateTime, paramName, valueLabel } from './format.js';
import { badge, progressBar, kvTable } from './widgets.js';

// The verify stage (the answer and runners-up at three or more spacings, and once more with the
// time step perturbed): each design's objective as value +- its band (the grid convergence index
// and the run-to-run scatter in quadrature), and whether the answer's margin over the runner-up
// exceeds the two bands.
// "grid 0.3, scatter 0.2": the two parts of a verified band.
function bandParts(o) {
  const scatter = o.scatter === null || o.scatter === undefined ? 'scatter not measured' : `scatter ${num(o.scatter)}`;
  return `grid ${num(o.grid_uncertainty)}, ${scatter}`;
}

function verificationView(v) {
  if (!v) return null;
  const spacings = (v.spacings || []).map((d) => num(d)).join(', ');
  const rows = (v.designs || []).map((d, i) => h('li', { class: d.ok ? '' : 'bad' },
    `${i === 0 ? 'answer' : 'runner-up'}: `,
    d.ok ? h('strong', { class: 'verified-value' }, (d.objective || {}).text || '') : `not verified (${d.reason || ''})`,
    d.ok ? ` (${bandParts(d.objective)}; GCI ${num(100 * d.objective.gci)}%; ${d.objective.basis || ''})` : '',
    h('span', { class: 'muted small' }, ` — by spacing ${(d.values || []).map((x) => (x === null ? '–' : num(x))).join(', ')}`)));
  const cls = v.verdict === 'distinguishable' ? 'ok' : 'bad';
  return h('div', { class: 'verification' },
    h('p', { class: 'small' }, h('strong', null, 'Verified '), `at dp ${spacings} m: `,
      h('span', { class: `verdict ${cls}` }, v.verdict)),
    h('ul', { class: 'small' }, rows),
    h('p', { class: 'muted small' }, v.text || ''));
}

function bestView(study) {
  const b = study.best;
  if (!b) return h('p', { class: 'muted' }, study.kind === 'optimize' ? 'No best design yet.' : 'No best trial yet (no record metric value).');
  const params = Object.entries(b.params || {}).map(([k, v]) => `${paramName(k)} = ${valueLabel(v)}`).join(', ');
  if (study.kind === 'optimize') {
    const cons = (b.constraints || []).map((c) => h('li', { class: c.met ? 'ok' : 'bad' },
      `${c.constraint}: margin ${num(c.margin)} ${c.met ? '(met)' : '(violated)'}`));
    return h('div', { class: 'best' },
      h('p', null, h('strong', null, 'Best design: '), h('a', { href: `#/trial/${b.trial_id}` }, `trial ${b.trial}`),
        ` (${b.phase || ''}${b.fidelity_dp ? `, dp ${num(b.fidelity_dp)} m` : ''}): objective ${num(b.objective)}`,
        b.feasible === false ? h('span', { class: 'bad' }, ' — infeasible') : ' — feasible'),
      h('p', { class: 'muted small' }, params),
      cons.length ? h('ul', { class: 'constraints' }, cons) : null,
      (b.refined && b.refined.length) ? h('p', { class: 'small' }, 'Refined: ',
        b.refined.map((r, i) => [i ? '; ' : '', `trial ${r.trial}: ${num(r.objective)}${r.feasible === false ? ' (infeasible)' : ''}`])) : null,
      verificationView(b.verification));
  }
  return h('div', { class: 'best' },
    h('p', null, h('strong', null, `Best by ${b.by} (${b.direction}): `),
      h('a', { href: `#/trial/${b.trial_id}` }, `trial ${b.trial}`), ` = ${num(b.value)}`),
    h('p', { class: 'muted small' }, params));
}

// onCancel() is wired to the cancel button, shown while something is left to cancel.
export function studyHeader(study, { onCancel, downloads }) {
  const p = study.progress || {};
  const cancellable = ['queued', 'running', 'interrupted'].includes(study.status);
  const eta = p.eta_s !== null && p.eta_s !== undefined
    ? `${duration(p.eta_s)}${p.eta_basis ? ` (${p.eta_basis})` : ''}` : '—';
  const spec = study.spec || {};
  return h('section', { class: 'card study-head' },
    h('div', { class: 'card-head' },
      h('h2', null, `#${study.id} ${study.name || ''} `, h('span', { class: 'muted kind' }, study.kind)),
      h('div', { class: 'actions' }, downloads,
        cancellable ? h('button', { type: 'button', id: 'cancel', class: 'danger', onclick: onCancel }, 'Cancel study') : null)),
    h('div', { class: 'head-grid' },
      h('div', null,
        h('p', null, badge(study.status), ' ', study.status_text ? h('span', { class: 'status-text' }, study.status_text) : null),
        study.error ? h('p', { class: 'error' }, study.error) : null,
        h('div', { class: 'progress-line' }, progressBar(p),
          h('span', null, ` ${num(100 * (p.fraction || 0), 3)} % · ${p.finished}/${p.total} finished · ETA ${eta}`)),
        spec.description ? h('p', { class: 'muted small description' }, spec.description) : null,
        bestView(study)),
      kvTable([
        ['total', p.total], ['complete', p.complete], ['unstable', p.unstable], ['failed', p.failed],
        ['cancelled', p.cancelled], ['running', p.running], ['queued', p.queued], ['cache hits', p.cache_hits],
        ['base scene', typeof spec.base_scene === 'string' ? spec.base_scene : (spec.base_scene ? 'inline scene' : '—')],
        ['created', dateTime(study.created_at)],
        ['started', dateTime(study.started_at)],
        ['finished', dateTime(study.finished_at)],
        ['duration', study.started_at && study.finished_at ? duration(study.finished_at - study.started_at) : '—'],
      ], 'kv counts')));
}
