// trial_summary.js: a trial's run summary (effects and their time shares, particles, numerics) and its metrics table.
import { h } from './dom.js';
import { num } from './format.js';
import { unitOf } from './units.js';
import { kvTable } from './widgets.js';

export function effectsView(summary) {
  const eff = summary && summary.effects;
  if (!eff) return h('p', { class: 'muted' }, 'No effect timings (the trial has not run).');
  const ran = (eff.ran || []).slice().sort((a, b) => (b.seconds || 0) - (a.seconds || 0));
  return h('div', null,
    h('div', { class: 'table-scroll' }, h('table', { class: 'data effects' },
      h('thead', null, h('tr', null, h('th', null, 'effect run'), h('th', { class: 'num' }, 'time (s)'), h('th', null, 'share of wall time'))),
      h('tbody', null, ran.map((e) => h('tr', null,
        h('td', null, e.name, e.fused_into ? h('span', { class: 'muted small' }, ` (fused into ${e.fused_into})`) : null),
        h('td', { class: 'num' }, num(e.seconds, 3)),
        h('td', null, h('div', { class: 'share' },
          h('span', { class: 'share-bar', style: { width: `${Math.min(100, 100 * (e.share || 0))}%` } }),
          h('span', { class: 'share-text' }, `${num(100 * (e.share || 0), 3)} %`)))))))),
    (eff.skipped || []).length ? h('div', null, h('h4', null, 'Skipped'),
      h('ul', { class: 'skipped' }, eff.skipped.map((e) => h('li', null, h('strong', null, e.name), `: ${e.reason}`)))) : null);
}

export function runView(trial) {
  const s = trial.summary || {};
  const p = s.particles || {};
  const n = s.numerics || {};
  return kvTable([
    ['wall time', `${num(trial.wall_s, 4)} s`],
    s.steps !== undefined && ['steps', num(s.steps)],
    s.sim_time !== undefined && ['simulated time', `${num(s.sim_time)} s`],
    s.threads !== undefined && ['threads', num(s.threads)],
    ['particles', `fluid ${num(p.fluid)} · wall ${num(p.wall)} · body ${num(p.body)} · mooring ${num(p.mooring)}`],
    p.fluid_final !== undefined && ['fluid at the end', `${num(p.fluid_final)} (outflow ${num(p.removed_by_outflow)}, left ${num(p.left_domain)}, leaked ${num(p.leaked)})`],
    n.smoothing_length !== undefined && ['smoothing length h', `${num(n.smoothing_length)} m`],
    n.sound_speed !== undefined && ['sound speed c0', `${num(n.sound_speed)} m/s`],
    n.dt_min !== undefined && ['time step', `${num(n.dt_min)} … ${num(n.dt_max)} s`],
    n.pair_loop && ['pair loop', n.pair_loop],
    ['dp', `${num(trial.fidelity_dp)} m`],
    ['cache hit', trial.cache_hit ? 'yes (reused a stored run)' : 'no'],
    ['attempts', num(trial.attempts)],
    ['scene hash', h('code', { class: 'hash' }, trial.scene_hash || '—')],
  ]);
}

// Metrics with their unit and normalised (_star) form side by side.
export function metricsTable(metrics) {
  const m = metrics || {};
  const names = Object.keys(m).filter((k) => !(k.endsWith('_star') && (k.slice(0, -5) in m))).sort();
  if (!names.length) return h('p', { class: 'muted' }, 'No metrics.');
  return h('div', { class: 'table-scroll' }, h('table', { class: 'data metrics', id: 'metrics' },
    h('thead', null, h('tr', null, h('th', null, 'metric'), h('th', { class: 'num' }, 'value'), h('th', null, 'unit'),
      h('th', { class: 'num' }, 'normalised (_star)'))),
    h('tbody', null, names.map((k) => h('tr', null,
      h('td', null, k), h('td', { class: 'num' }, num(m[k], 5)), h('td', null, unitOf(k) || '–'),
      h('td', { class: 'num' }, (k + '_star') in m ? num(m[k + '_star'], 5) : ''))))));
}
