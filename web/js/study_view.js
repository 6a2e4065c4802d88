// study_view.js: the #/study/ID page: header, live progress, plots, the trials table and downloads.
import { h, replace, errorBox } from './dom.js';
import { api, getToken } from './api.js';
import { createTable } from './table.js';
import { StudyPoller } from './study_poller.js';
import { studyHeader } from './study_header.js';
import { studyCharts } from './study_charts.js';
import { trialColumns } from './trials_table.js';
import { downloadLinks } from './downloads.js';
import { tokenField } from './token.js';
import { purge } from './plots.js';

const STATUSES = ['queued', 'running', 'complete', 'unstable', 'failed', 'pruned', 'cancelled'];

export function studyView(root, id) {
  const headSlot = h('div');
  const msg = h('div', { class: 'messages' });
  const pollErr = h('div', { class: 'poll-error' });
  const token = tokenField();
  const filter = h('select', { id: 'status-filter', 'aria-label': 'Filter trials by status' },
                   h('option', { value: '' }, 'all statuses'), STATUSES.map((s) => h('option', { value: s }, s)));
  let charts = null, table = null, poller = null, colsSig = '', trials = [];
  let resolveReady, rejectReady;
  const ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });
  let first = true;

  replace(root, h('p', { class: 'muted' }, `Loading study ${id}…`));

  function filtered() { return filter.value ? trials.filter((t) => t.status === filter.value) : trials; }

  function updateFilterCounts() {
    const counts = {};
    for (const t of trials) counts[t.status] = (counts[t.status] || 0) + 1;
    for (const opt of filter.options) {
      opt.textContent = opt.value ? `${opt.value} (${counts[opt.value] || 0})` : `all statuses (${trials.length})`;
    }
  }

  filter.addEventListener('change', () => table && table.setRows(filtered(), { resetPage: true }));

  async function cancel() {
    if (!confirm(`Cancel study ${id}? Its unfinished trials end cancelled.`)) return;
    try {
      const r = await api.cancel(id, token.value() || getToken());
      if (r.status === 401) { token.show('Cancelling needs the server token: type it and press Cancel again.'); return; }
      const text = r.status < 300 ? `Study ${r.body.status}.` : `${r.status}: ${(r.body && r.body.error) || 'refused'}`;
      replace(msg, h('div', { class: r.status < 300 ? 'notice' : 'error' }, text));
      if (poller) { clearTimeout(poller.timer); poller.poll(); }
    } catch (e) { replace(msg, errorBox(e, 'Cancel failed')); }
  }

  function build(study) {
    charts = studyCharts(study);
    table = createTable({ id: 'trials', columns: [], pageSize: 50, sortKey: 'trial', emptyText: 'No trial matches.',
                          rowAttrs: (t) => ({ dataset: { trialId: t.id }, class: `tr-${t.status}` }) });
    replace(root, headSlot, pollErr, msg, token.el, charts.el,
      h('section', { class: 'card' },
        h('div', { class: 'card-head' }, h('h2', null, 'Trials'),
          h('div', { class: 'controls' }, h('label', { for: 'status-filter' }, 'Status '), filter)),
        table.el),
      h('section', { class: 'card' }, h('details', null, h('summary', null, 'Study document (as submitted)'),
        h('pre', { class: 'spec' }, JSON.stringify(study.spec, null, 2)))));
  }

  async function onUpdate({ study, trials: ts, trialsChanged }) {
    trials = ts;
    try {
      if (!charts) build(study);
      replace(headSlot, studyHeader(study, {
        onCancel: cancel,
        downloads: downloadLinks(() => trials, `study_${study.id}_${(study.name || 'trials').replace(/[^\w.-]+/g, '_')}`),
      }));
      if (trialsChanged || first) {
        const cols = trialColumns(study, trials);
        const sig = cols.map((c) => c.key).join('|');
        if (sig !== colsSig) { colsSig = sig; table.setColumns(cols); }
        table.setRows(filtered());
        updateFilterCounts();
        await charts.update(study, trials);
      }
      if (first) { first = false; resolveReady(); }
    } catch (e) {
      if (first) { first = false; rejectReady(e); } else replace(msg, errorBox(e, 'Display failed'));
    }
  }

  function onError(e) {
    if (first) {
      first = false;
      replace(root, errorBox(e, `Could not load study ${id}`), h('p', null, h('a', { href: '#/' }, '← all studies')));
      resolveReady();
    } else {
      replace(pollErr, errorBox(e, 'Refresh failed (retrying)'));
    }
  }

  api.health().then((hl) => { if (hl.token_required) token.show('Cancelling needs the server token (sent as Authorization: Bearer).'); })
    .catch(() => { /* the poller reports an unreachable server */ });
  poller = new StudyPoller(id, { onUpdate: (u) => { replace(pollErr); return onUpdate(u); }, onError });
  poller.start();
  return {
    ready,
    dispose() {
      poller.stop();
      for (const d of root.querySelectorAll('.plot')) purge(d);
    },
  };
}
