// studies_view.js: the #/ page: the studies table (newest first, refreshed every few seconds) and the submit form.
import { h, replace, errorBox } from './dom.js';
import { api } from './api.js';
import { createTable } from './table.js';
import { num, duration, dateTime, FINAL_STUDY } from './format.js';
import { badge, progressBar } from './widgets.js';
import { submitForm } from './submit_form.js';

const REFRESH_MS = 4000;
const DETAIL_LIMIT = 50;     // best values are read for at most this many newest studies

function bestOf(detail) {
  const b = detail && detail.best;
  if (!b) return null;
  if (typeof b.value === 'number') return { value: b.value, by: b.by, trialId: b.trial_id };
  if (typeof b.objective === 'number') return { value: b.objective, by: 'objective', trialId: b.trial_id,
                                                 feasible: b.feasible };
  return null;
}

export function studiesView(root) {
  const details = new Map();               // id -> detail (finished studies kept, unfinished re-read)
  let stopped = false, timer = null;
  const status = h('div', { class: 'status-line muted' });
  const errorSlot = h('div');
  const table = createTable({
    id: 'studies', sortKey: 'id', sortDir: -1, emptyText: 'No study stored yet: submit one below.',
    rowAttrs: (s) => ({ dataset: { studyId: s.id } }),
    columns: [
      { key: 'id', label: 'id', numeric: true, render: (s) => h('a', { href: `#/study/${s.id}` }, `#${s.id}`) },
      { key: 'name', label: 'name', render: (s) => h('a', { href: `#/study/${s.id}` }, s.name || '(unnamed)') },
      { key: 'kind', label: 'kind' },
      { key: 'status', label: 'status', render: (s) => badge(s.status) },
      { key: 'fraction', label: 'progress', value: (s) => s.progress.fraction, render: (s) => progressBar(s.progress) },
      { key: 'done', label: 'trials', numeric: true, value: (s) => s.progress.finished,
        render: (s) => `${s.progress.finished}/${s.progress.total}` },
      { key: 'best', label: 'best', numeric: true, value: (s) => (bestOf(details.get(s.id)) || {}).value,
        render: (s) => {
          const b = bestOf(details.get(s.id));
          if (!b) return '—';
          return h('a', { href: `#/trial/${b.trialId}`, title: `${b.by}${b.feasible === false ? ' (infeasible)' : ''}` },
                   `${num(b.value)} `, h('span', { class: 'muted small' }, b.by));
        } },
      { key: 'started', label: 'started', value: (s) => s.started_at,
        render: (s) => (s.started_at ? h('span', { title: `submitted ${dateTime(s.created_at)}` }, dateTime(s.started_at))
          : h('span', { class: 'muted', title: `no trial has started yet (submitted ${dateTime(s.created_at)})` }, '—')) },
      { key: 'duration', label: 'duration', numeric: true, value: (s) => durationOf(s),
        render: (s) => {
          const d = durationOf(s);
          const eta = s.progress.eta_s;
          if (d === null) return h('span', { class: 'muted', title: 'no trial has run' }, '—');
          if (s.finished_at) return h('span', { title: `first trial started to last trial finished (${dateTime(s.finished_at)})` }, duration(d));
          return [h('span', { title: 'running since the first trial started' }, duration(d)),
                  eta ? h('span', { class: 'muted small' }, ` (ETA ${duration(eta)})`) : null];
        } },
    ],
  });

  // From the first trial's start to the last one's end (finished_at, once the study has ended),
  // or to now while it runs; null before any trial started, or when it ended with none run.
  function durationOf(s) {
    if (!s.started_at) return null;
    if (s.finished_at) return Math.max(0, s.finished_at - s.started_at);
    if (!FINAL_STUDY.has(s.status)) return Math.max(0, Date.now() / 1000 - s.started_at);
    return null;
  }

  async function refreshDetails(studies) {
    const newest = studies.slice().sort((a, b) => b.id - a.id).slice(0, DETAIL_LIMIT);
    const need = newest.filter((s) => !details.has(s.id) || !FINAL_STUDY.has(s.status)
                                      || details.get(s.id).status !== s.status);
    const got = await Promise.allSettled(need.map((s) => api.study(s.id)));
    got.forEach((r, i) => { if (r.status === 'fulfilled') details.set(need[i].id, r.value); });
  }

  async function refresh() {
    try {
      const [list, health] = await Promise.all([api.studies(), api.health().catch(() => null)]);
      await refreshDetails(list.studies);
      if (stopped) return;
      replace(errorSlot);
      table.setRows(list.studies);
      if (health) {
        replace(status, `${list.studies.length} studies · queue ${health.queue_length}/${health.max_queue} · ` +
                `workers busy ${health.workers_busy}/${health.workers} · shelter ${health.version}` +
                (health.token_required ? ' · token required for changes' : ''));
      }
    } catch (e) {
      if (!stopped) replace(errorSlot, errorBox(e, 'Could not load the studies'));
    }
  }

  async function loop() {
    await refresh();
    if (!stopped) timer = setTimeout(loop, REFRESH_MS);
  }

  const first = (async () => {
    const health = await api.health().catch(() => null);
    const form = submitForm({ tokenRequired: !!(health && health.token_required), onCreated: () => refresh() });
    replace(root,
      h('section', { class: 'card' },
        h('div', { class: 'card-head' }, h('h2', null, 'Studies'), status),
        errorSlot, table.el),
      form.el);
    await refresh();
    await form.ready;
    if (!stopped) timer = setTimeout(loop, REFRESH_MS);
  })();

  return {
    ready: first,
    dispose() { stopped = true; clearTimeout(timer); },
  };
}
