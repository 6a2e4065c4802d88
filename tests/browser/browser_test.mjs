// Browser tests of the web page (label `browser`): Debian's chromium driven by
// playwright-core against the real `shelter serve` on a loopback port, with a store this test
// makes with the real CLI (a finished sweep over 4 against 6 lines, a finished optimisation, a
// study whose trial ends unstable). Screenshots of each page go to ARTIFACTS_DIR.
//   node browser_test.mjs SHELTER_BINARY WEB_DIR ARTIFACTS_DIR
import { execFileSync, spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';

const [shelter, webDir, artifacts] = process.argv.slice(2).map((p) => path.resolve(p));
const require = createRequire(path.join(webDir, 'package.json'));
const { chromium } = require('playwright-core');

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'shelter_browser_'));
const db = path.join(work, 'web.db');
fs.mkdirSync(artifacts, { recursive: true });

function study(file, doc) {
  const f = path.join(work, file);
  fs.writeFileSync(f, JSON.stringify(doc));
  return f;
}
const damBreak = {
  '/resolution/dp': 0.005, '/domain/max/1': 0.04, '/fluid/columns/0/max/1': 0.04,
  '/probes/0/at/1': 0.02, '/probes/1/at/1': 0.02, '/time/end': 0.02,
};
const run = (args) => execFileSync(shelter, args, { stdio: ['ignore', 'pipe', 'pipe'] }).toString();
run(['sweep', study('sweep.json', {
  kind: 'sweep', name: 'tiny_stiffness', base_scene: 'paper_stream_moored6_quick',
  overrides: { '/resolution/dp': 0.04, '/resolution/dp_body': 0.015, '/time/end': 0.3 },
  grid: { '/mooring/layout': ['corners4', 'corners4+sides2'], '/mooring/stiffness': [149, 596] },
  record: ['support_max', 'fx_max', 'tension_max'],
}), '--db', db, '--quiet']);
// The tiny fixed streamline of the optimisation tests.
const tinyStream = {
  '/domain/max/0': 1.25, '/domain/max/1': 0.2, '/fluid/columns/0/max/0': 0.5,
  '/fluid/columns/0/max/1': 0.2, '/shelter/position/0': 0.95, '/shelter/position/1': 0.1,
  '/time/end': 0.35, '/resolution/dp': 0.03, '/resolution/dp_body': 0.02,
};
run(['optimize', study('opt.json', {
  kind: 'optimize', name: 'tiny_bow', base_scene: 'paper_stream_fixed_quick',
  overrides: tinyStream,
  variables: { '/shelter/hull/bow/length': { min: 0.0, max: 0.45 } },
  objective: 'fx_max', max_evals: 4,
  verify: { designs: 2, dp: [0.04, 0.035, 0.03] },
}), '--db', db, '--threads', '1', '--quiet']);
run(['optimize', study('scenarios.json', {
  kind: 'optimize', name: 'tiny_bores', base_scene: 'paper_stream_fixed_quick',
  overrides: tinyStream,
  variables: { '/shelter/hull/bow/length': { min: 0.0, max: 0.45 } },
  objective: 'fx_max', max_evals: 3,
  scenarios: [{ name: 'weak', overrides: { '/fluid/columns/0/max/2': 0.15 } },
    { name: 'strong', overrides: { '/fluid/columns/0/max/2': 0.2 } }],
}), '--db', db, '--threads', '1', '--quiet']);
run(['sweep', study('unstable.json', {
  kind: 'sweep', name: 'too_large_a_step', base_scene: 'dambreak_martin_moyce',
  overrides: { ...damBreak, '/resolution/fixed_dt': 0.002 },
  grid: { '/fluid/artificial_viscosity': [0.02] },
}), '--db', db, '--quiet']);

async function freePort() {
  return new Promise((resolve) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => resolve(p)); });
  });
}
const port = await freePort();
fs.writeFileSync(path.join(work, 'token'), 's3cret\n');
const server = spawn(shelter, ['serve', '--db', db, '--port', String(port), '--token-file',
  path.join(work, 'token')], { stdio: ['ignore', 'pipe', 'pipe'] });
let serverLog = '';
server.stdout.on('data', (d) => { serverLog += d; });
server.stderr.on('data', (d) => { serverLog += d; });
const base = `http://127.0.0.1:${port}`;
const api = async (p) => (await fetch(base + p)).json();
for (let i = 0; i < 100; i++) {
  try { await api('/api/health'); break; } catch { await new Promise((r) => setTimeout(r, 100)); }
}

const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu'] });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const consoleErrors = [];
  // Chromium logs every 4xx reply as "Failed to load resource", also the ones the page handles
  // (the refused spec below): those are expected; any other error is not.
  const expected = /Failed to load resource: the server responded with a status of (400|401|404|422)/;
  page.on('console', (m) => {
    if (m.type() === 'error' && !expected.test(m.text())) consoleErrors.push(`${page.url()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => consoleErrors.push(`${page.url()}: ${e.message}`));
  let navigations = 0;
  page.on('framenavigated', (f) => { if (f === page.mainFrame()) navigations++; });
  const ready = async () => page.waitForFunction(() => document.body.dataset.ready === '1', null,
    { timeout: 20000 });
  const studies = (await api('/api/studies')).studies;
  const idOf = (name) => studies.find((s) => s.name === name).id;

  // 1. The studies page lists them; the sweep has one trace per point count; a trial's force plot.
  await page.goto(base + '/');
  await ready();
  const rows = await page.locator('#studies tr[data-study-id]').count();
  check(rows === 4, `the studies page lists the 4 stored studies (${rows} rows)`);
  // Finished studies show when they started and how long they took (the API's started_at and
  // finished_at), not a dash.
  for (const s of studies) {
    const cell = async (key) => (await page.locator(
      `#studies tr[data-study-id="${s.id}"] td[data-key="${key}"]`).innerText()).trim();
    const started = await cell('started'), took = await cell('duration');
    const seconds = s.finished_at - s.started_at;
    check(s.status === 'complete' && seconds >= 0 && s.started_at >= s.created_at - 1,
      `study ${s.name} is complete with created ${s.created_at} ≤ started ${s.started_at} ≤ finished ${s.finished_at}`);
    check(/^\d{4}-\d\d-\d\d \d\d:\d\d$/.test(started), `study ${s.name}'s started cell is a date: "${started}"`);
    const m = took.match(/^(?:(\d+) min )?(\d+(?:\.\d)?) s$/);
    const shown = m ? 60 * Number(m[1] || 0) + Number(m[2]) : NaN;
    check(took !== '—' && Math.abs(shown - seconds) <= 0.51,
      `study ${s.name}'s duration cell shows its ${seconds.toFixed(2)} s: "${took}"`);
  }
  await page.screenshot({ path: path.join(artifacts, 'studies.png'), fullPage: true });

  await page.goto(`${base}/#/study/${idOf('tiny_stiffness')}`);
  await ready();
  const traces = await page.evaluate(() => (document.getElementById('study-plot').data || [])
    .map((t) => ({ name: t.name, n: (t.y || []).filter((v) => v !== null).length })));
  check(traces.length === 2 && traces.every((t) => t.n === 2),
    `the sweep's plot has one trace per layout with its 2 stiffness points: ${JSON.stringify(traces)}`);
  const trialRows = await page.locator('#trials tr[data-trial-id]').count();
  check(trialRows === 4, `the sweep's trials table has its 4 trials (${trialRows})`);
  // Values outside their metric's converged range (the peaks, at dp 0.04 m) are marked.
  const sweepTrials = (await api(`/api/studies/${idOf('tiny_stiffness')}/trials`)).trials;
  const expectMarked = sweepTrials.reduce((n, t) => n + ['support_max', 'fx_max', 'tension_max']
    .filter((m) => (t.screening || []).includes(m)).length, 0);
  const marked = await page.locator('#trials .screening').count();
  check(expectMarked === 12 && marked === expectMarked,
    `the sweep's screening-grade values are marked in its table (${marked} of ${expectMarked})`);
  await page.screenshot({ path: path.join(artifacts, 'study_sweep.png'), fullPage: true });

  await page.goto(`${base}/#/study/${idOf('tiny_bow')}`);
  await ready();
  const optTraces = await page.evaluate(() => (document.getElementById('study-plot').data || [])
    .reduce((n, t) => n + (t.y || []).length, 0));
  check(optTraces >= 4, `the optimisation's plot has its evaluations (${optTraces} points)`);
  const optBest = (await api(`/api/studies/${idOf('tiny_bow')}`)).best;
  const shownBand = await page.locator('.verification .verified-value').first().textContent();
  check(optBest.verification && shownBand === optBest.verification.designs[0].objective.text
    && shownBand.includes(' +- '),
  `the answer is shown with its grid uncertainty as the API gives it (${shownBand})`);
  const answerRow = await page.locator('.verification li').first().textContent();
  const scatter = optBest.verification.designs[0].objective.scatter;
  check(typeof scatter === 'number' && answerRow.includes(`scatter ${await page.evaluate(async (x) => (await import('./js/format.js')).num(x), scatter)}`),
    `the answer's band shows its run-to-run scatter as the API gives it (${answerRow})`);
  const shownVerdict = await page.locator('.verification .verdict').textContent();
  check(shownVerdict === optBest.verification.verdict,
    `the verdict on the answer's margin is shown (${shownVerdict})`);
  await page.screenshot({ path: path.join(artifacts, 'study_optimize.png'), fullPage: true });

  // A scenario study: each design's trials carry their scenario, and the worst is marked, the
  // trial of the design whose fx_max (the objective) is the larger, as the API's trials say.
  await page.goto(`${base}/#/study/${idOf('tiny_bores')}`);
  await ready();
  const boreTrials = (await api(`/api/studies/${idOf('tiny_bores')}/trials`)).trials;
  const worstByDesign = new Map();
  for (const t of boreTrials) {
    const d = Math.floor(t.trial / 2);
    if (t.status === 'complete' && (!worstByDesign.has(d) || t.metrics.fx_max > worstByDesign.get(d).fx)) {
      worstByDesign.set(d, { fx: t.metrics.fx_max, scenario: t.params.scenario });
    }
  }
  const worstShown = await page.locator('#trials .worst').allTextContents();
  const expectWorst = [...worstByDesign.values()].map((w) => `${w.scenario} (worst)`).sort();
  check(boreTrials.length >= 4 && worstShown.length === worstByDesign.size
    && JSON.stringify([...worstShown].sort()) === JSON.stringify(expectWorst),
  `each design's worst scenario is marked in the table (${JSON.stringify(worstShown)} against ${JSON.stringify(expectWorst)})`);
  const answer = (await api(`/api/studies/${idOf('tiny_bores')}`)).best;
  check(answer && typeof answer.worst_scenario === 'string',
    `the scenario study's answer names its worst scenario (${answer && answer.worst_scenario})`);

  const trial = (await api(`/api/studies/${idOf('tiny_stiffness')}/trials`)).trials[0];
  await page.goto(`${base}/#/trial/${trial.id}`);
  await ready();
  const forcePoints = await page.evaluate(() => {
    const d = document.getElementById('force-plot').data || [];
    return d.length ? (d[0].x || []).length : 0;
  });
  check(forcePoints > 20, `a trial's force plot has its data points (${forcePoints})`);
  check(await page.locator('#hull-svg').count() === 1, 'a trial shows the hull outline');
  check((await page.textContent('#hull-svg')).includes('resolved scene') ||
        (await page.textContent('body')).includes("trial's resolved scene"),
        'the hull is drawn from the resolved scene the trial ran');
  await page.screenshot({ path: path.join(artifacts, 'trial.png'), fullPage: true });
  // A trial the bore reached: the design codes' loads beside the simulated one.
  const boreTrial = (await api(`/api/studies/${idOf('tiny_bow')}/trials`)).trials[0];
  await page.goto(`${base}/#/trial/${boreTrial.id}`);
  await ready();
  const cells = await page.$$eval('#metrics tbody tr', (rows) => Object.fromEntries(
    rows.map((r) => [r.cells[0].textContent, [...r.cells].slice(1).map((c) => c.textContent)])));
  check(boreTrial.metrics && boreTrial.metrics.code_japan_a3_N > 0 && cells.code_japan_a3_N
    && cells.code_japan_a3_N[1] === 'N' && cells.fx_max_to_code_japan_a3
    && cells.fx_max_to_code_japan_a3[1] === '–' && cells.code_asce7_drag_N[1] === 'N',
  `a trial's design-code loads are shown in newtons and their ratios without a unit (${JSON.stringify(cells.code_japan_a3_N)}, ${JSON.stringify(cells.fx_max_to_code_japan_a3)})`);

  const unstable = (await api(`/api/studies/${idOf('too_large_a_step')}/trials`)).trials[0];
  check(unstable.status === 'unstable', `the fixture's third study has an unstable trial (${unstable.status})`);
  await page.goto(`${base}/#/trial/${unstable.id}`);
  await ready();
  const text = await page.textContent('body');
  check(text.includes('unstable') && text.includes(unstable.reason.slice(0, 30)),
    'an unstable trial shows its status and reason');

  // 2. An invalid spec shows the field error by its path and changes nothing; a valid one
  // appears and its progress advances without a reload.
  await page.goto(base + '/');
  await ready();
  const before = (await api('/api/studies')).studies.length;
  const bad = { kind: 'sweep', name: 'bad', base_scene: 'dambreak_martin_moyce', overrides: damBreak,
    grid: { '/fluid/artificial_viscosity': { from: 0.05, to: 0.01, steps: 3 } } };
  if (await page.locator('#token').count()) await page.fill('#token', 's3cret');
  await page.fill('#spec', JSON.stringify(bad, null, 2));
  await page.click('#submit');
  await page.waitForSelector('#errors li[data-path]', { timeout: 10000 });
  const paths = await page.$$eval('#errors li[data-path]', (ls) => ls.map((l) => l.dataset.path));
  check(paths.includes('/grid/~1fluid~1artificial_viscosity/to'),
    `the invalid spec's error is shown by its path: ${JSON.stringify(paths)}`);
  check((await api('/api/studies')).studies.length === before, 'the invalid spec stored nothing');

  const good = { kind: 'sweep', name: 'from_the_page', base_scene: 'dambreak_martin_moyce',
    overrides: { ...damBreak, '/time/end': 0.2 }, grid: { '/fluid/artificial_viscosity': [0.01, 0.02, 0.03] } };
  const navBefore = navigations;
  await page.fill('#spec', JSON.stringify(good, null, 2));
  await page.click('#estimate-button');  // the cost before submitting, nothing stored
  await page.waitForFunction(() => /nothing stored/.test(document.getElementById('estimate').textContent),
    null, { timeout: 10000 });
  check((await page.textContent('#estimate')).includes('predicted trial time'),
    'the estimate is shown before submitting');
  check((await api('/api/studies')).studies.length === before, 'estimating stored nothing');
  await page.click('#submit');
  await page.waitForSelector('#estimate', { timeout: 10000 });
  const newId = (await api('/api/studies')).studies.find((s) => s.name === 'from_the_page').id;
  await page.waitForSelector(`#studies tr[data-study-id="${newId}"]`, { timeout: 15000 });
  await page.waitForFunction((id) => {
    const r = document.querySelector(`#studies tr[data-study-id="${id}"]`);
    return r && /complete/.test(r.textContent);
  }, newId, { timeout: 120000 });
  check(navigations === navBefore, `the submitted study appeared and completed in the list without a reload (${navigations - navBefore} navigations)`);
  await page.screenshot({ path: path.join(artifacts, 'submitted.png'), fullPage: true });

  // 3. A narrow window still shows the studies table.
  await page.setViewportSize({ width: 420, height: 800 });
  await page.goto(base + '/');
  await ready();
  check(await page.locator('#studies tr[data-study-id]').count() === 5, 'the narrow window lists the studies');
  await page.screenshot({ path: path.join(artifacts, 'studies_narrow.png'), fullPage: true });

  check(consoleErrors.length === 0, `no console errors${consoleErrors.length ? ': ' + consoleErrors.join(' | ') : ''}`);
} catch (e) {
  failures++;
  console.log(`FAIL ${e.stack}`);
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
if (failures) console.log(serverLog.slice(-2000));
console.log(`${failures} failed; screenshots in ${artifacts}`);
process.exit(failures ? 1 : 0);
