// widgets.js: small shared pieces: status badge, progress bar, key/value table.
import { h } from './dom.js';

export function badge(status) {
  const cls = String(status || 'unknown').replace(/[^a-z]+/gi, '-').toLowerCase();
  return h('span', { class: `badge st-${cls}` }, status || '—');
}

// A progress bar for a study's progress object (complete | unstable/failed | cancelled | running).
export function progressBar(p) {
  const total = p && p.total ? p.total : 0;
  const pct = (n) => `${total ? (100 * (n || 0)) / total : 0}%`;
  const title = p ? `${p.finished}/${p.total} finished: ${p.complete} complete, ${p.unstable} unstable, ${p.failed} failed, ` +
                    `${p.cancelled} cancelled, ${p.running} running, ${p.queued} queued` : '';
  return h('div', { class: 'progress', title, role: 'progressbar', 'aria-valuemin': 0, 'aria-valuemax': 100,
                    'aria-valuenow': Math.round(100 * ((p && p.fraction) || 0)) },
    h('span', { class: 'seg seg-complete', style: { width: pct(p && p.complete) } }),
    h('span', { class: 'seg seg-bad', style: { width: pct(p && ((p.unstable || 0) + (p.failed || 0))) } }),
    h('span', { class: 'seg seg-cancelled', style: { width: pct(p && p.cancelled) } }),
    h('span', { class: 'seg seg-running', style: { width: pct(p && p.running) } }));
}

export function kvTable(rows, cls = 'kv') {
  return h('table', { class: cls },
    h('tbody', null, rows.filter(Boolean).map(([k, v]) => h('tr', null, h('th', { scope: 'row' }, k), h('td', null, v)))));
}
