// table.js: a sortable, paged table that renders only the current page (fast at thousands of rows).
import { h, clear } from './dom.js';

// columns: [{key, label, title?, value(row) -> sort key, render(row) -> Node|string, numeric?}]
export function createTable({ id, columns, pageSize = 50, rowAttrs = () => ({}), emptyText = 'Nothing yet.',
                              sortKey = null, sortDir = 1 }) {
  const state = { columns, rows: [], sorted: [], sortKey, sortDir, page: 0 };
  const table = h('table', { id, class: 'data' });
  const thead = h('thead'); const tbody = h('tbody');
  table.append(thead, tbody);
  const pager = h('div', { class: 'pager' });
  const el = h('div', { class: 'table-block' }, h('div', { class: 'table-scroll' }, table), pager);

  function colOf(key) { return state.columns.find((c) => c.key === key); }

  function sortRows() {
    const col = state.sortKey && colOf(state.sortKey);
    state.sorted = state.rows.slice();
    if (!col) return;
    const get = col.value || ((r) => r[col.key]);
    const dir = state.sortDir;
    state.sorted.sort((a, b) => {
      const va = get(a), vb = get(b);
      const na = va === null || va === undefined || (typeof va === 'number' && Number.isNaN(va));
      const nb = vb === null || vb === undefined || (typeof vb === 'number' && Number.isNaN(vb));
      if (na || nb) return na === nb ? 0 : (na ? 1 : -1);      // blanks last either way
      if (typeof va === 'number' && typeof vb === 'number') return (va - vb) * dir;
      return String(va).localeCompare(String(vb), undefined, { numeric: true }) * dir;
    });
  }

  function renderHead() {
    clear(thead);
    const tr = h('tr');
    for (const c of state.columns) {
      const active = c.key === state.sortKey;
      const arrow = active ? (state.sortDir > 0 ? ' ▲' : ' ▼') : '';
      tr.appendChild(h('th', {
        class: (c.numeric ? 'num ' : '') + 'sortable' + (active ? ' sorted' : ''),
        title: c.title || `Sort by ${c.label}`, dataset: { key: c.key }, scope: 'col',
        'aria-sort': active ? (state.sortDir > 0 ? 'ascending' : 'descending') : 'none',
        onclick: () => {
          if (state.sortKey === c.key) state.sortDir = -state.sortDir;
          else { state.sortKey = c.key; state.sortDir = 1; }
          state.page = 0; sortRows(); render();
        },
      }, c.label + arrow));
    }
    thead.appendChild(tr);
  }

  function renderBody() {
    clear(tbody);
    const n = state.sorted.length;
    const pages = Math.max(1, Math.ceil(n / pageSize));
    if (state.page >= pages) state.page = pages - 1;
    const start = state.page * pageSize, end = Math.min(n, start + pageSize);
    const frag = document.createDocumentFragment();
    for (let i = start; i < end; i++) {
      const row = state.sorted[i];
      const tr = h('tr', rowAttrs(row));
      for (const c of state.columns) {
        const v = c.render ? c.render(row) : row[c.key];
        tr.appendChild(h('td', { class: c.numeric ? 'num' : null, dataset: { key: c.key } }, v));
      }
      frag.appendChild(tr);
    }
    if (n === 0) frag.appendChild(h('tr', { class: 'empty' }, h('td', { colspan: state.columns.length }, emptyText)));
    tbody.appendChild(frag);
    clear(pager);
    if (n > pageSize) {
      pager.append(
        h('button', { type: 'button', class: 'page-prev', disabled: state.page === 0,
                      onclick: () => { state.page--; renderBody(); } }, '‹ Prev'),
        h('span', { class: 'page-info' }, `rows ${start + 1}–${end} of ${n} (page ${state.page + 1}/${pages})`),
        h('button', { type: 'button', class: 'page-next', disabled: state.page >= pages - 1,
                      onclick: () => { state.page++; renderBody(); } }, 'Next ›'));
    } else {
      pager.append(h('span', { class: 'page-info' }, `${n} row${n === 1 ? '' : 's'}`));
    }
  }

  function render() { renderHead(); renderBody(); }

  render();
  return {
    el,
    setRows(rows, { resetPage = false } = {}) {
      state.rows = rows; if (resetPage) state.page = 0; sortRows(); renderBody();
    },
    setColumns(cols) {
      state.columns = cols;
      if (state.sortKey && !colOf(state.sortKey)) state.sortKey = null;
      sortRows(); render();
    },
  };
}
