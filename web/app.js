// app.js: the hash router (#/, #/study/ID, #/trial/ID); sets body[data-ready] after each page's first render.
import { h, replace } from './js/dom.js';
import { studiesView } from './js/studies_view.js';
import { studyView } from './js/study_view.js';
import { trialView } from './js/trial_view.js';

const main = document.getElementById('main');
const banner = document.getElementById('banner');
let current = null, generation = 0;

const ROUTES = [
  [/^#?\/?$/, () => studiesView(main), 'Studies'],
  [/^#\/study\/(\d+)$/, (m) => studyView(main, m[1]), 'Study'],
  [/^#\/trial\/(\d+)$/, (m) => trialView(main, m[1]), 'Trial'],
];

function notFound() {
  replace(main, h('section', { class: 'card' }, h('h2', null, 'Not found'),
    h('p', null, `No page at ${location.hash}. `, h('a', { href: '#/' }, 'All studies'))));
  return { ready: Promise.resolve(), dispose() {} };
}

function showBanner(text) {
  if (!banner) return;
  banner.hidden = false;
  banner.appendChild(h('div', null, text));
}

async function route() {
  const gen = ++generation;
  document.body.dataset.ready = '0';
  if (current) { try { current.dispose(); } catch { /* a view that failed to build */ } }
  replace(banner); banner.hidden = true;
  const hash = location.hash || '#/';
  let view = null, title = 'Shelter';
  for (const [re, make, name] of ROUTES) {
    const m = hash.match(re);
    if (m) { view = make(m); title = `${name} · Shelter`; break; }
  }
  if (!view) view = notFound();
  current = view;
  document.title = title;
  for (const a of document.querySelectorAll('nav a')) a.classList.toggle('active', a.getAttribute('href') === hash);
  try {
    await view.ready;
  } catch (e) {
    if (gen === generation) main.appendChild(h('div', { class: 'error' }, `This page failed: ${e.message || e}`));
  }
  if (gen === generation) document.body.dataset.ready = '1';
}

window.addEventListener('unhandledrejection', (ev) => {
  if (ev.reason && ev.reason.name === 'AbortError') { ev.preventDefault(); return; }
  ev.preventDefault();
  showBanner(`Unexpected error: ${(ev.reason && ev.reason.message) || ev.reason}`);
});
window.addEventListener('error', (ev) => showBanner(`Unexpected error: ${ev.message}`));
window.addEventListener('hashchange', route);
route();
