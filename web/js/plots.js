// plots.js: thin Plotly wrappers (shared layout, axis titles with units, safe drawing, colours).
import { withUnit } from './units.js';
import { h, replace } from './dom.js';

export const COLOURS = ['#1f6fb2', '#d9480f', '#2b8a3e', '#7048e8', '#c2255c', '#0b7285',
                        '#e67700', '#5c940d', '#862e9c', '#495057'];

export function plotly() {
  if (!window.Plotly) throw new Error('Plotly is not loaded (run `npm install` in web/ so node_modules/plotly.js-dist-min exists)');
  return window.Plotly;
}

// Axis object whose title carries the unit of `name` (or an explicit label).
export function axis(name, extra = {}, label) {
  return { title: { text: label ? label : withUnit(name) }, zeroline: false, automargin: true,
           gridcolor: '#e3e6ea', linecolor: '#8a929b', ...extra };
}

export function baseLayout(extra = {}) {
  return {
    margin: { l: 64, r: 18, t: 36, b: 52 },
    font: { family: 'system-ui, -apple-system, Segoe UI, Roboto, sans-serif', size: 12, color: '#1d2329' },
    paper_bgcolor: '#ffffff', plot_bgcolor: '#ffffff',
    legend: { orientation: 'h', y: -0.22, yanchor: 'top', x: 0, font: { size: 11 } },
    hovermode: 'closest', autosize: true,
    ...extra,
  };
}

const CONFIG = { responsive: true, displaylogo: false, modeBarButtonsToRemove: ['lasso2d', 'select2d'] };

// Draw (or redraw in place) a Plotly chart in `div`; errors become a message in the div.
// With {clickTrial: true} a click on a point whose customdata is a trial id opens that trial.
export async function draw(div, traces, layout, { clickTrial = false } = {}) {
  try {
    await plotly().react(div, traces, baseLayout(layout), CONFIG);
    if (clickTrial && !div.dataset.clickBound && typeof div.on === 'function') {
      div.dataset.clickBound = '1';
      div.on('plotly_click', (ev) => {
        const id = ev && ev.points && ev.points[0] && ev.points[0].customdata;
        if (typeof id === 'number') location.hash = `#/trial/${id}`;
      });
    }
  } catch (e) {
    replace(div, h('div', { class: 'error' }, `Plot failed: ${e.message || e}`));
  }
}

// A div that says there is nothing to plot (keeps its id so the page layout stays).
export function emptyPlot(div, text) {
  if (window.Plotly && div.data) { try { window.Plotly.purge(div); } catch { /* already gone */ } }
  replace(div, h('p', { class: 'muted plot-empty' }, text));
}

export function purge(div) {
  if (window.Plotly && div && div.data) { try { window.Plotly.purge(div); } catch { /* ignore */ } }
}

// Log axis when the name says stiffness or the positive values span more than a decade.
export function wantsLog(name, values) {
  const v = values.filter((x) => typeof x === 'number' && Number.isFinite(x));
  if (!v.length || v.some((x) => x <= 0)) return false;
  if (/stiffness/i.test(name)) return true;
  return Math.max(...v) / Math.min(...v) > 10;
}
