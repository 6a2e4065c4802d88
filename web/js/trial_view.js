// trial_view.js: the #/trial/ID page: status, run summary, metrics, time-series plots, hull and mooring drawing.
import { h, replace, errorBox } from './dom.js';
import { api } from './api.js';
import { paramName, valueLabel } from './format.js';
import { badge, kvTable } from './widgets.js';
import { effectsView, runView, metricsTable } from './trial_summary.js';
import { drawSeries } from './series_plots.js';
import { resolveShelter } from './scene_hull.js';
import { hullSvg } from './hull_svg.js';
import { purge, emptyPlot } from './plots.js';

export function trialView(root, id) {
  replace(root, h('p', { class: 'muted' }, `Loading trial ${id}…`));

  async function load() {
    let trial;
    try { trial = await api.trial(id); } catch (e) {
      replace(root, errorBox(e, `Could not load trial ${id}`), h('p', null, h('a', { href: '#/' }, '← all studies')));
      return;
    }
    const study = await api.study(trial.study_id).catch(() => null);
    const shelter = resolveShelter(trial, study);
    const seriesBox = h('div', { class: 'series-grid' });
    const params = Object.entries(trial.params || {});
    replace(root,
      h('section', { class: 'card' },
        h('div', { class: 'card-head' },
          h('h2', null, `Trial ${trial.trial} `, h('span', { class: 'muted' }, `(id ${trial.id})`)),
          h('div', { class: 'actions' },
            h('a', { href: `#/study/${trial.study_id}` }, `← study #${trial.study_id}${study ? ` ${study.name}` : ''}`), ' ',
            trial.summary ? h('a', { class: 'button-link', href: api.seriesCsvUrl(trial.id), download: `trial_${trial.id}_series.csv` }, 'series.csv') : null)),
        h('p', null, badge(trial.status), trial.reason ? h('span', { class: 'reason-text' }, ` ${trial.reason}`) : null,
          trial.phase ? h('span', { class: 'muted' }, ` · ${trial.phase}`) : null,
          trial.feasible === false ? h('span', { class: 'bad' }, ' · infeasible') : null,
          typeof trial.objective === 'number' ? h('span', null, ` · objective ${valueLabel(trial.objective)}`) : null),
        params.length ? kvTable(params.map(([k, v]) => [paramName(k), valueLabel(v)]), 'kv params') : null),
      h('div', { class: 'two-col' },
        h('section', { class: 'card' }, h('h2', null, 'Run'), runView(trial)),
        h('section', { class: 'card' }, h('h2', null, 'Hull and mooring'), hullSvg(shelter),
          shelter.notes.length ? h('p', { class: 'muted small' }, shelter.notes.join('; ')) : null)),
      h('section', { class: 'card' }, h('h2', null, 'Effects'), effectsView(trial.summary)),
      h('section', { class: 'card' }, h('h2', null, 'Time series'), seriesBox),
      h('section', { class: 'card' }, h('h2', null, 'Metrics'), metricsTable(trial.metrics)));

    if (!trial.summary) {
      const div = h('div', { id: 'force-plot', class: 'plot small-plot' });
      seriesBox.appendChild(div);
      emptyPlot(div, `No time series: the trial is ${trial.status} and has not run.`);
      return;
    }
    try {
      await drawSeries(seriesBox, await api.series(trial.id));
    } catch (e) {
      seriesBox.appendChild(errorBox(e, 'Could not load the time series'));
    }
  }

  return {
    ready: load(),
    dispose() { for (const d of root.querySelectorAll('.plot')) purge(d); },
  };
}
