// hull_svg.js: the hull's side and plan outline, and the mooring lines in plan, as inline SVG (#hull-svg).
import { indent } from './scene_hull.js';
import { num } from './format.js';

const NS = 'http://www.w3.org/2000/svg';
const W = 640;

function s(tag, attrs = {}, ...kids) {
  const el = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  for (const k of kids) el.appendChild(typeof k === 'string' ? document.createTextNode(k) : k);
  return el;
}

// Side profile polygon in (x, z): keel bow to stern, up the stern, deck back, down the bow.
export function sideProfile(hull, samples = 48) {
  const { length: L, height: d } = hull;
  const bowX = (z) => -L / 2 + indent(hull.bow, L, z / d);
  const sternX = (z) => L / 2 - indent(hull.stern, L, z / d);
  const pts = [[bowX(0), 0]];
  for (let i = 0; i <= samples; i++) { const z = (d * i) / samples; pts.push([sternX(z), z]); }
  for (let i = samples; i >= 0; i--) { const z = (d * i) / samples; pts.push([bowX(z), z]); }
  return pts;
}

// Fairleads (body frame, at the keel) and anchors in plan, as mooring_layout.cpp places them.
export function mooringPlan(hull, mooring) {
  if (!mooring) return [];
  if (mooring.layout === 'explicit' && Array.isArray(mooring.lines)) {
    return mooring.lines.map((l) => ({ f: [l.fairlead[0], l.fairlead[1]], a: null }));
  }
  const L = hull.length, hb = hull.breadth / 2, c = Math.SQRT1_2;
  const xb = -L / 2, xs = L / 2;
  const pts = [[[xb, -hb], [-c, -c]], [[xb, hb], [-c, c]], [[xs, -hb], [c, -c]], [[xs, hb], [c, c]]];
  if (mooring.layout === 'corners4+sides2') pts.push([[0, -hb], [0, -1]], [[0, hb], [0, 1]]);
  const chord = (mooring.line_length || 0.2) * (1 - (mooring.slack || 0));
  return pts.map(([f, o]) => ({ f, a: [f[0] + chord * o[0], f[1] + chord * o[1]] }));
}

const poly = (pts, flipY) => pts.map(([x, y]) => `${x.toFixed(5)},${(flipY ? -y : y).toFixed(5)}`).join(' ');

function panel(y, height, box, title, ...kids) {
  const [x0, y0, x1, y1] = box;
  return s('g', { transform: `translate(0 ${y})` },
    s('text', { x: 8, y: 14, class: 'svg-title' }, title),
    s('svg', { x: 0, y: 20, width: W, height, viewBox: `${x0} ${y0} ${x1 - x0} ${y1 - y0}`,
               preserveAspectRatio: 'xMidYMid meet' }, ...kids));
}

// The SVG element; shelter = resolveShelter(...) result.
export function hullSvg(shelter) {
  const root = s('svg', { id: 'hull-svg', xmlns: NS, viewBox: `0 0 ${W} 120`, width: '100%', role: 'img',
                          'aria-label': 'hull outline' });
  if (!shelter.hasShelter || !shelter.hull) {
    root.appendChild(s('text', { x: 16, y: 60, class: 'svg-note' },
      shelter.hasShelter ? 'Hull not known: the API does not give this trial\'s resolved scene.' : 'This scene has no shelter.'));
    return root;
  }
  const hull = shelter.hull, L = hull.length, d = hull.height, B = hull.breadth;
  const line = { fill: 'none', 'vector-effect': 'non-scaling-stroke' };

  // Side view, flow from the left (the bow is upstream, at -L/2).
  const m = 0.06 * L;
  const sideBox = [-L / 2 - m, -(d + m), L / 2 + m, -(d + m) + d + 2 * m];   // SVG y = -z
  const sideH = Math.max(70, Math.min(170, (W * (d + 2 * m)) / (L + 2 * m)));
  const side = panel(0, sideH, sideBox, `Side: L = ${num(L)} m, d = ${num(d)} m; bow ${num(hull.bow.length)} L, n = ${num(hull.bow.exponent)}; stern ${num(hull.stern.length)} L, n = ${num(hull.stern.exponent)} (flow →)`,
    s('line', { x1: -L / 2 - m, y1: 0, x2: L / 2 + m, y2: 0, class: 'svg-ground', ...line }),
    s('polygon', { points: poly(sideProfile(hull), true), class: 'svg-hull', 'vector-effect': 'non-scaling-stroke' }));

  // Plan view: keel footprint (full length), deck outline dashed, mooring lines to their anchors.
  const lines = mooringPlan(hull, shelter.mooring);
  const xs = [-L / 2, L / 2], ys = [-B / 2, B / 2];
  for (const l of lines) if (l.a) { xs.push(l.a[0]); ys.push(l.a[1]); }
  const pm = 0.05 * (Math.max(...xs) - Math.min(...xs));
  const planBox = [Math.min(...xs) - pm, Math.min(...ys) - pm, Math.max(...xs) + pm, Math.max(...ys) + pm];
  const planH = Math.max(80, Math.min(300, (W * (planBox[3] - planBox[1])) / (planBox[2] - planBox[0])));
  const deckBow = -L / 2 + indent(hull.bow, L, 1), deckStern = L / 2 - indent(hull.stern, L, 1);
  const kids = [
    s('rect', { x: -L / 2, y: -B / 2, width: L, height: B, class: 'svg-hull', 'vector-effect': 'non-scaling-stroke' }),
    s('rect', { x: deckBow, y: -B / 2, width: Math.max(0, deckStern - deckBow), height: B, class: 'svg-deck', ...line }),
  ];
  lines.forEach((l, i) => {
    if (!l.a) return;
    kids.push(s('line', { x1: l.f[0], y1: l.f[1], x2: l.a[0], y2: l.a[1], class: 'svg-line', ...line }));
    kids.push(s('circle', { cx: l.a[0], cy: l.a[1], r: 0.012 * L, class: 'svg-anchor' },
      s('title', {}, `line ${i + 1} anchor`)));
  });
  const moorText = shelter.mooring ? `; ${shelter.mooring.layout} mooring, lines ${num(shelter.mooring.line_length || 0.2)} m`
                                   : (shelter.support ? `; support ${shelter.support}` : '');
  const plan = panel(sideH + 34, planH, planBox, `Plan: B = ${num(B)} m (dashed: deck)${moorText}`, ...kids);
  root.setAttribute('viewBox', `0 0 ${W} ${sideH + planH + 60}`);
  root.append(side, plan);
  return root;
}
