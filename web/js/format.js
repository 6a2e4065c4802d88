// format.js: number, time, duration and parameter-name formatting for tables and labels.

export function num(v, digits = 4) {
  if (v === null || v === undefined || v === '') return '—';
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v !== 'number') return typeof v === 'object' ? JSON.stringify(v) : String(v);
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-3) return v.toExponential(digits - 1);
  if (Number.isInteger(v)) return String(v);
  return Number(v.toPrecision(digits)).toString();
}

export function duration(s) {
  if (s === null || s === undefined || !Number.isFinite(s)) return '—';
  if (s < 60) return `${s < 10 ? s.toFixed(1) : Math.round(s)} s`;
  const m = Math.floor(s / 60), sec = Math.round(s % 60);
  if (m < 60) return `${m} min ${sec} s`;
  const hh = Math.floor(m / 60);
  if (hh < 48) return `${hh} h ${m % 60} min`;
  return `${Math.floor(hh / 24)} d ${hh % 24} h`;
}

// A time in unix seconds (created_at, started_at, finished_at) as local "YYYY-MM-DD HH:MM".
export function dateTime(unix) {
  if (!unix) return '—';
  const d = new Date(unix * 1000);
  const p = (x) => String(x).padStart(2, '0');
  return `${d.getFullYear()}-${p(d.getMonth() + 1)}-${p(d.getDate())} ${p(d.getHours())}:${p(d.getMinutes())}`;
}

// "/mooring/stiffness" -> "mooring/stiffness" ("~1" decoded); plain names unchanged.
export function paramName(pointer) {
  if (!pointer || pointer[0] !== '/') return pointer;
  return pointer.slice(1).split('/').map((s) => s.replace(/~1/g, '/').replace(/~0/g, '~')).join('/');
}

// Short label of a value for legends and cells (objects become compact JSON).
export function valueLabel(v) {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'number') return num(v);
  if (typeof v === 'object' && !Array.isArray(v) && v.bow && v.stern && typeof v.length === 'number') {
    const end = (e) => `${num(e.length || 0)} L, n ${num(e.exponent === undefined ? 1 : e.exponent)}`;
    const ends = end(v.bow) === end(v.stern) ? `ends ${end(v.bow)}` : `bow ${end(v.bow)} · stern ${end(v.stern)}`;
    return `hull ${num(v.length)}×${num(v.breadth)}×${num(v.height)} m · ${ends}`;
  }
  if (typeof v === 'object') {
    const s = JSON.stringify(v);
    return s.length > 60 ? s.slice(0, 57) + '…' : s;
  }
  return String(v);
}

export const FINAL_STUDY = new Set(['complete', 'cancelled', 'out of time', 'failed', 'interrupted']);
export const UNFINISHED_TRIAL = new Set(['queued', 'running']);
