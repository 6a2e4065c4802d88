// scene_hull.js: a trial's hull and mooring from what the API gives (inline scene, preset name, overrides, params).

// The seed presets' hulls, keyed by the family in the preset name (the API does not expose preset scenes).
const PRESET_HULLS = {
  rect: { length: 0.497, breadth: 0.14, height: 0.049, bow: { length: 0, exponent: 1 }, stern: { length: 0, exponent: 1 } },
  trap: { length: 0.497, breadth: 0.14, height: 0.049, bow: { length: 0.2, exponent: 1 }, stern: { length: 0.2, exponent: 1 } },
  stream: { length: 0.56, breadth: 0.14, height: 0.05, bow: { length: 0.25, exponent: 2 }, stern: { length: 0.25, exponent: 2 } },
};

const clone = (v) => (v === undefined ? v : JSON.parse(JSON.stringify(v)));

function setPointer(obj, ptr, value) {
  const parts = ptr.split('/').slice(1).map((s) => s.replace(/~1/g, '/').replace(/~0/g, '~'));
  let o = obj;
  for (let i = 0; i < parts.length - 1; i++) {
    if (typeof o[parts[i]] !== 'object' || o[parts[i]] === null) o[parts[i]] = {};
    o = o[parts[i]];
  }
  o[parts[parts.length - 1]] = clone(value);
}

function applyOverrides(scene, overrides) {
  for (const [ptr, v] of Object.entries(overrides || {})) {
    if (ptr.startsWith('/shelter') || ptr.startsWith('/mooring')) setPointer(scene, ptr, v);
  }
}

function presetScene(name, notes) {
  const scene = {};
  const fam = /rect/.test(name) ? 'rect' : /trap/.test(name) ? 'trap' : /stream/.test(name) ? 'stream' : null;
  if (fam && /^paper_/.test(name)) {
    scene.shelter = { hull: clone(PRESET_HULLS[fam]), support: /moored/.test(name) ? 'moored' : 'fixed' };
    if (/moored/.test(name)) scene.mooring = { layout: /moored6/.test(name) ? 'corners4+sides2' : 'corners4', line_length: 0.2 };
    notes.push(`hull of the seed's ${fam} preset, assumed from the name "${name}" (the API does not give the resolved scene)`);
  }
  return scene;
}

// {hull, support, mooring, notes, hasShelter} for a trial of a study (study may be null).
export function resolveShelter(trial, study) {
  const notes = [];
  if (trial.scene && typeof trial.scene === 'object') {  // the resolved scene the trial ran
    const s = trial.scene;
    const hasShelter = !!s.shelter;
    const support = hasShelter ? s.shelter.support : null;
    return { hull: hasShelter ? s.shelter.hull : null, support,
             mooring: support === 'moored' ? (s.mooring || null) : null,
             notes: ['hull and mooring from the trial\'s resolved scene'], hasShelter };
  }
  const spec = (study && study.spec) || {};
  let base = spec.base_scene;
  const params = trial.params || {};
  const variant = Array.isArray(spec.variants) ? spec.variants.find((v) => v.name === params.variant) : null;
  if (variant && variant.base_scene) base = variant.base_scene;
  let scene = {};
  if (base && typeof base === 'object') { scene = clone(base); notes.push('hull from the study\'s inline scene'); }
  else if (typeof base === 'string') scene = presetScene(base, notes);
  const layers = [['the study\'s overrides', spec.overrides], ['the variant\'s overrides', variant && variant.overrides],
                  ['the trial\'s parameters', params]];
  for (const [what, o] of layers) {
    if (!o) continue;
    applyOverrides(scene, o);
    const keys = Object.keys(o);
    if (keys.some((k) => k === '/shelter' || k === '/shelter/hull')) {
      notes.length = 0; notes.push(`hull from ${what}`);
    } else if (keys.some((k) => k.startsWith('/shelter/hull') || k.startsWith('/mooring'))) {
      notes.push(`${what} applied`);
    }
  }

  const summary = trial.summary || {};
  const bodyParticles = summary.particles ? summary.particles.body : undefined;
  const hasShelter = bodyParticles === undefined ? !!scene.shelter : bodyParticles > 0;
  const sh = scene.shelter || {};
  const m = trial.metrics || {};
  let support = sh.support || (typeof m.mooring_lines === 'number' && m.mooring_lines > 0 ? 'moored' : null);
  let mooring = support === 'moored' ? { layout: 'corners4', line_length: 0.2, slack: 0, ...(scene.mooring || {}) } : null;
  if (mooring && typeof m.mooring_lines === 'number' && !(scene.mooring && scene.mooring.layout)) {
    mooring.layout = m.mooring_lines === 6 ? 'corners4+sides2' : 'corners4';
  }
  const h = sh.hull;
  const hull = h && h.length && h.breadth && h.height ? {
    length: h.length, breadth: h.breadth, height: h.height,
    bow: { length: 0, exponent: 1, ...(h.bow || {}) }, stern: { length: 0, exponent: 1, ...(h.stern || {}) },
  } : null;
  return { hull, support, mooring, notes, hasShelter };
}

// Indent of a shaped end at height fraction w: l L (1 - (1 - w^n)^(1/n)) (solver/core/hull_geometry.cpp).
export function indent(end, L, w) {
  if (!end || !(end.length > 0)) return 0;
  const n = end.exponent || 1;
  const ww = Math.min(1, Math.max(0, w));
  return end.length * L * (1 - Math.pow(1 - Math.pow(ww, n), 1 / n));
}
