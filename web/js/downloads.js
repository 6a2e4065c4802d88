// downloads.js: CSV and JSON files of a study's trials, built in the browser from the trials JSON.
import { h } from './dom.js';

function cell(v) {
  if (v === null || v === undefined) return '';
  const s = typeof v === 'object' ? JSON.stringify(v) : String(v);
  return /[",\n\r]/.test(s) ? '"' + s.replace(/"/g, '""') + '"' : s;
}

export function trialsCsv(trials) {
  const base = ['id', 'trial', 'status', 'reason', 'wall_s', 'cache_hit', 'attempts', 'fidelity_dp', 'scene_hash'];
  const extra = ['phase', 'feasible', 'objective'].filter((k) => trials.some((t) => k in t));
  const params = [], metrics = [];
  const seenP = new Set(), seenM = new Set();
  for (const t of trials) {
    for (const k of Object.keys(t.params || {})) if (!seenP.has(k)) { seenP.add(k); params.push(k); }
    for (const k of Object.keys(t.metrics || {})) if (!seenM.has(k)) { seenM.add(k); metrics.push(k); }
  }
  const head = [...base, ...extra, ...params, ...metrics];
  const lines = [head.map(cell).join(',')];
  for (const t of trials) {
    lines.push([
      ...base.map((k) => t[k]), ...extra.map((k) => t[k]),
      ...params.map((k) => (t.params || {})[k]), ...metrics.map((k) => (t.metrics || {})[k]),
    ].map(cell).join(','));
  }
  return lines.join('\n') + '\n';
}

// Two links (CSV, JSON) whose blobs are built when clicked, so they always hold the current trials.
export function downloadLinks(getTrials, baseName) {
  const link = (text, type, make, file) => h('a', {
    href: '#', class: 'button-link', download: file,
    onclick: (ev) => {
      const a = ev.currentTarget;
      if (a.dataset.url) URL.revokeObjectURL(a.dataset.url);
      const url = URL.createObjectURL(new Blob([make(getTrials())], { type }));
      a.dataset.url = url; a.href = url;   // the default action then downloads this blob
    },
  }, text);
  return h('span', { class: 'downloads' },
    link('Trials CSV', 'text/csv', trialsCsv, `${baseName}.csv`), ' ',
    link('Trials JSON', 'application/json', (ts) => JSON.stringify({ trials: ts }, null, 1), `${baseName}.json`));
}
