// submit_form.js: the study submission form (#example presets, #spec JSON, #submit, #errors, #estimate).
import { h, replace, clear } from './dom.js';
import { api } from './api.js';
import { num, duration } from './format.js';
import { tokenField } from './token.js';

// A small sweep over a preset, chosen by the preset's family.
export function exampleSpec(preset) {
  const name = preset.name;
  const spec = { kind: 'sweep', name: `${name}_example`, description: `Example sweep over the ${name} preset`,
                 base_scene: name };
  if (/moored|^mooring_/.test(name)) {
    spec.grid = { '/mooring/stiffness': [149, 298, 596] };
    spec.record = /^paper_/.test(name) ? ['support_max', 'fx_max', 'tension_max', 'ax_max_g', 'roll_max_deg'] : ['tension_max'];
  } else if (/^paper_/.test(name)) {
    spec.grid = { '/fluid/artificial_viscosity': [0.01, 0.02] };
    spec.record = ['fx_max', 'fx_mean', 'fx_max_star', 'support_max'];
  } else if (/dambreak|hydrostatic|box/.test(name)) {
    spec.grid = { '/fluid/artificial_viscosity': [0.01, 0.02] };
    if (/dambreak/.test(name)) spec.record = ['front_x_max'];
  } else {
    const end = preset.end_time || 1;
    spec.grid = { '/time/end': [Number((end / 2).toPrecision(3)), end] };
  }
  return JSON.stringify(spec, null, 2);
}

function estimateView(e, status) {
  const row = (k, v) => h('tr', null, h('th', { scope: 'row' }, k), h('td', null, v));
  return [
    h('h3', null, status === 'estimate' ? 'Estimate before submitting (nothing stored)'
      : status === 201 ? 'Submitted: estimate of the costliest trial' : 'Already stored: estimate'),
    h('table', { class: 'kv' },
      row('particles', num(e.particles)),
      row('steps', num(e.steps)),
      row('cost (particle-steps)', num(e.cost)),
      row('predicted trial time', `${duration(e.predicted_trial_s)} (${num(e.predicted_trial_s)} s)`),
      row('predicted study time', `${duration(e.predicted_study_s)} (${num(e.predicted_study_s)} s)`),
      row('basis', e.predicted_basis || '—')),
  ];
}

// onCreated(id) is called after a 201/200 so the list can refresh.
export function submitForm({ onCreated, tokenRequired }) {
  const select = h('select', { id: 'example', 'aria-label': 'Example study over a preset' },
                   h('option', { value: '' }, 'Loading presets…'));
  const spec = h('textarea', { id: 'spec', rows: 16, spellcheck: 'false', 'aria-label': 'Study JSON',
                               placeholder: '{ "name": "...", "base_scene": "preset", "grid": { ... } }' });
  const errors = h('ul', { id: 'errors', 'aria-live': 'polite' });
  const errorNote = h('div', { class: 'error-note' });
  const estimate = h('div', { id: 'estimate', 'aria-live': 'polite' });
  const button = h('button', { id: 'submit', type: 'button', class: 'primary' }, 'Submit study');
  const estimateButton = h('button', { id: 'estimate-button', type: 'button' }, 'Estimate cost');
  const token = tokenField();
  if (tokenRequired) token.show();
  const presets = new Map();

  select.addEventListener('change', () => {
    const p = presets.get(select.value);
    if (p) spec.value = exampleSpec(p);
  });

  function showErrors(status, body) {
    clear(errors); clear(errorNote);
    const details = body && Array.isArray(body.details) && body.details.length
      ? body.details : [{ path: '', message: (body && body.error) || `HTTP ${status}` }];
    for (const d of details) {
      const path = d.path === undefined || d.path === null ? '' : String(d.path);
      errors.appendChild(h('li', { dataset: { path } }, `${path || '(document)'}: ${d.message}`));
    }
    const head = `${status} ${(body && body.error) || ''}`.trim();
    errorNote.append(h('strong', null, head));
    if (status === 422 && body && body.estimate) {
      const e = body.estimate;
      errorNote.append(h('p', { class: 'muted' }, `estimate of the costliest trial: ${num(e.particles)} particles × ${num(e.steps)} steps, predicted ${duration(e.predicted_trial_s)} a trial`));
    }
  }

  estimateButton.addEventListener('click', async () => {
    estimateButton.disabled = true;
    try {
      const r = await api.estimate(spec.value, token.value());
      if (r.status === 200) {
        clear(errors); clear(errorNote);
        replace(estimate, ...estimateView(r.body.estimate || {}, 'estimate'));
      } else {
        if (r.status === 401) token.show('The server refused the request: type its token here and try again.');
        showErrors(r.status, r.body);
      }
    } catch (e) {
      showErrors(0, { error: 'request failed', details: [{ path: '', message: e.message || String(e) }] });
    } finally {
      estimateButton.disabled = false;
    }
  });

  button.addEventListener('click', async () => {
    button.disabled = true;
    try {
      const r = await api.submit(spec.value, token.value());
      if (r.status === 201 || r.status === 200) {
        clear(errors); clear(errorNote);
        replace(estimate, ...estimateView(r.body.estimate || {}, r.status),
                h('p', null, 'Study ', h('a', { href: `#/study/${r.body.id}` }, `#${r.body.id}`),
                  ` ${r.body.created ? 'created' : 'already stored'} (${r.body.status}).`));
        onCreated(r.body.id);
      } else {
        if (r.status === 401) token.show('The server refused the request: type its token here and submit again.');
        showErrors(r.status, r.body);
      }
    } catch (e) {
      showErrors(0, { error: 'request failed', details: [{ path: '', message: e.message || String(e) }] });
    } finally {
      button.disabled = false;
    }
  });

  const el = h('section', { class: 'card submit' },
    h('h2', null, 'Submit a study'),
    h('div', { class: 'submit-grid' },
      h('div', { class: 'submit-left' },
        h('label', { for: 'example' }, 'Start from a preset: '), select,
        spec,
        h('div', { class: 'submit-actions' }, estimateButton, button, token.el)),
      h('div', { class: 'submit-right' },
        h('div', { class: 'errors-box' }, errorNote, errors), estimate)));

  const ready = api.presets().then((res) => {
    replace(select, h('option', { value: '' }, '— example sweep over a preset —'));
    for (const p of res.presets) {
      presets.set(p.name, p);
      const cost = p.error ? `error: ${p.error}` : `${num(p.particles, 3)} particles, ${num(p.cost, 3)} particle-steps${p.within_cap ? '' : ', over the cap'}`;
      select.appendChild(h('option', { value: p.name, title: p.description || '' }, `${p.name} (${cost})`));
    }
    if (!spec.value) {                // start from a cheap shelter example so the form is never blank
      const pick = presets.get('paper_stream_moored4_quick') || res.presets.find((p) => p.within_cap && !p.error);
      if (pick) { select.value = pick.name; spec.value = exampleSpec(pick); }
    }
  }).catch((e) => {
    replace(select, h('option', { value: '' }, 'presets unavailable'));
    errorNote.append(h('div', { class: 'error' }, `Could not load presets: ${e.message}`));
  });
  return { el, ready };
}
