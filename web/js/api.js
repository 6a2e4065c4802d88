// api.js: fetch helpers for the Shelter JSON API (errors become ApiError, token in localStorage).

export class ApiError extends Error {
  constructor(status, body, message) {
    super(message);
    this.status = status;       // HTTP status, 0 when the request never got an answer
    this.body = body;           // parsed JSON error body ({error, details}) or null
  }
  get details() { return (this.body && Array.isArray(this.body.details)) ? this.body.details : []; }
}

const TOKEN_KEY = 'shelter-token';

export function getToken() {
  try { return localStorage.getItem(TOKEN_KEY) || ''; } catch { return ''; }
}

export function setToken(token) {
  try {
    if (token) localStorage.setItem(TOKEN_KEY, token); else localStorage.removeItem(TOKEN_KEY);
  } catch { /* storage disabled: the token lives only in the field */ }
}

async function readBody(res) {
  const text = await res.text();
  if (!text) return null;
  try { return JSON.parse(text); } catch { return { error: text.slice(0, 300), details: [] }; }
}

// Any request; resolves to {status, body, headers} for every HTTP answer, throws ApiError(0) on network failure.
export async function request(method, path, { body, token, signal } = {}) {
  const headers = {};
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  if (token) headers['Authorization'] = 'Bearer ' + token;
  let res;
  try {
    res = await fetch(path, { method, headers, body, signal, cache: 'no-store' });
  } catch (e) {
    if (e && e.name === 'AbortError') throw e;
    throw new ApiError(0, null, `${method} ${path}: no answer from the server (${e.message || e})`);
  }
  return { status: res.status, body: await readBody(res), headers: res.headers };
}

// GET returning the JSON body, throwing ApiError on any non-2xx status.
export async function getJSON(path, opts = {}) {
  const r = await request('GET', path, opts);
  if (r.status < 200 || r.status >= 300) {
    const msg = (r.body && r.body.error) || `HTTP ${r.status}`;
    throw new ApiError(r.status, r.body, `GET ${path}: ${r.status} ${msg}`);
  }
  return r.body;
}

// POST with the stored token (if any); returns {status, body} without throwing on HTTP errors.
export function postJSON(path, bodyText, token = getToken()) {
  return request('POST', path, { body: bodyText, token });
}

export const api = {
  health: (o) => getJSON('/api/health', o),
  presets: (o) => getJSON('/api/presets', o),
  studies: (o) => getJSON('/api/studies', o),
  study: (id, o) => getJSON(`/api/studies/${encodeURIComponent(id)}`, o),
  trials: (id, { after, status } = {}, o) => {
    const q = new URLSearchParams();
    if (after !== undefined && after !== null) q.set('after', String(after));
    if (status) q.set('status', status);
    const qs = q.toString();
    return getJSON(`/api/studies/${encodeURIComponent(id)}/trials${qs ? '?' + qs : ''}`, o);
  },
  trial: (id, o) => getJSON(`/api/trials/${encodeURIComponent(id)}`, o),
  series: (id, names, o) => getJSON(`/api/trials/${encodeURIComponent(id)}/series` +
                                    (names ? `?names=${encodeURIComponent(names.join(','))}` : ''), o),
  seriesCsvUrl: (id) => `/api/trials/${encodeURIComponent(id)}/series.csv`,
  submit: (text, token) => postJSON('/api/studies', text, token),
  estimate: (text, token) => postJSON('/api/studies/estimate', text, token),
  cancel: (id, token) => postJSON(`/api/studies/${encodeURIComponent(id)}/cancel`, undefined, token),
};
