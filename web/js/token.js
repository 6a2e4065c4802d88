// token.js: the bearer-token field (#token), shown when the server asks for one (401 or health.token_required).
import { h } from './dom.js';
import { getToken, setToken } from './api.js';

// Returns {el, show(message), value()}; the field is hidden until show() is called.
export function tokenField() {
  const input = h('input', { id: 'token', type: 'password', autocomplete: 'off', spellcheck: 'false',
                             placeholder: 'server token', value: getToken(),
                             oninput: (ev) => setToken(ev.target.value.trim()) });
  const note = h('span', { class: 'muted token-note' });
  const el = h('div', { class: 'token-box', hidden: true },
    h('label', { for: 'token' }, 'Token '), input, ' ', note);
  return {
    el,
    show(message = 'This server needs a token for changes (sent as Authorization: Bearer).') {
      el.hidden = false; note.textContent = message;
    },
    value: () => input.value.trim(),
  };
}
