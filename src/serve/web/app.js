// The teaching page of heed serve (docs/web.md): plain JavaScript, no library, no build step.
// It shows the state the server publishes (GET /api/state, then the event stream
// /api/events) and sends each line to POST /api/line. It keeps no state of the session.
'use strict';

const $ = (id) => document.getElementById(id);
const SVG = 'http://www.w3.org/2000/svg';
const MAX_LINE = 1000;  // bytes of one line, as the server takes (kMaxLine, docs/web.md "Limits")

// Part colours as the assembly file names them, drawn in friendlier tones.
const PALETTE = {
  yellow: '#f2d21b', red: '#d7263d', blue: '#1f5fbf', white: '#ffffff', green: '#2e9e44',
  purple: '#7b3fa0', orange: '#f28c28', pink: '#f48fb1', grey: '#9e9e9e', gray: '#9e9e9e',
  brown: '#8d5524', cyan: '#26c6da', black: '#222222', gold: '#d4af37', silver: '#c0c0c0',
  violet: '#8f5bd6', teal: '#138d90',
};
const DARK = new Set(['blue', 'purple', 'black', 'brown', 'teal', 'violet', 'red', 'green']);

function colourOf(name) {
  const n = (name || '').toLowerCase();
  if (PALETTE[n]) return PALETTE[n];
  if (window.CSS && CSS.supports('color', n)) return n;
  return '#d0d0d0';
}
function inkOf(name) { return DARK.has((name || '').toLowerCase()) ? '#ffffff' : '#111111'; }

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('data-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  for (const c of children) if (c != null) e.append(c);
  return e;
}
function svg(tag, attrs) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === 'text') e.textContent = v;
    else e.setAttribute(k, String(v));
  }
  return e;
}

const page = {
  state: null,        // the newest state from the server
  busy: false,        // this page waits for the answer to its line
  online: false,
  history: [],        // lines sent from this page, oldest first
  historyAt: 0,       // position while walking the history with the arrow keys
  draft: '',
  partsShown: false,
  graphSrc: '',
};

try { page.history = JSON.parse(sessionStorage.getItem('heed-history') || '[]').slice(-200); } catch (e) { page.history = []; }
page.historyAt = page.history.length;

// ---- the status area ----
function renderStatus() {
  const s = page.state;
  const box = $('status');
  let cls = 'connecting', word = 'Connecting…';
  if (!page.online && s) { cls = 'offline'; word = 'Connection lost: reconnecting…'; }
  else if (page.busy) { cls = 'busy'; word = 'Interpreting your advice…'; }
  else if (s) {
    const t = s.trainer;
    if (t.state === 'ready') { cls = 'ready'; word = 'Ready for advice'; }
    else if (t.state === 'stuck') { cls = 'stuck'; word = 'No valid plan within the training budget: more advice, or :undo'; }
    else if (t.state === 'failed') { cls = 'failed'; word = 'The trainer stopped: ' + t.failure; }
    else { cls = 'busy'; word = 'Training…'; }
  }
  box.className = 'status ' + cls;
  box.dataset.state = cls;
  $('status-word').textContent = word;
  $('status-episodes').textContent = s ? `episode ${s.trainer.episodes}` : '';
}

// ---- the plan ----
// The plan as the robot would run it, for the download button: what heed plan --json says.
function planDownload(s) {
  const t = s.trainer, plan = t.plan;
  const json = JSON.stringify({
    assembly: s.assembly.name, episodes: t.episodes, plan: plan.parts,
    actions: plan.actions.map(([part, action]) => ({ part, action })),
    violations: plan.violations, violated: plan.violated, physics_broken: plan.physics_broken || [],
    complete: plan.complete, valid: plan.valid,
  }, null, 2);
  const link = $('download-plan');
  if (page.planUrl) URL.revokeObjectURL(page.planUrl);
  page.planUrl = URL.createObjectURL(new Blob([json + '\n'], { type: 'application/json' }));
  link.href = page.planUrl;
  link.dataset.content = json;  // what the file holds (the page's policy lets no script read a blob)
}

function renderPlan(s) {
  planDownload(s);
  const a = s.assembly, t = s.trainer, plan = t.plan;
  const byId = new Map(a.parts.map((p) => [p.id, p]));
  const actions = new Map();
  for (const [part, act] of plan.actions) {
    if (!actions.has(part)) actions.set(part, []);
    actions.get(part).push(act);
  }
  const tiles = $('plan-tiles');
  tiles.replaceChildren();
  plan.parts.forEach((id, i) => {
    const p = byId.get(id) || { id, colour: '', name: '' };
    // A long id breaks after its underscores ("square_" "peg1"), not anywhere.
    const name = el('span', { class: 'id' });
    id.split('_').forEach((piece, k, all) => {
      name.append(piece + (k + 1 < all.length ? '_' : ''));
      if (k + 1 < all.length) name.append(el('wbr'));
    });
    const tile = el('div', { class: 'tile', title: `${p.colour} ${p.name}`, 'data-part': id },
      el('span', { class: 'step', text: String(i + 1) }), name,
      el('div', { class: 'actions', text: (actions.get(id) || []).join(' · ') }));
    tile.style.setProperty('--c', colourOf(p.colour));
    tile.style.setProperty('--t', inkOf(p.colour));
    tiles.append(tile);
  });
  for (let i = plan.parts.length; i < a.parts.length; ++i)
    tiles.append(el('div', { class: 'tile missing', text: '?', title: 'not placed by the current plan' }));
  tiles.classList.toggle('with-actions', $('show-actions').checked);

  const v = plan.violations;
  let facts = plan.complete ? `${v} violation${v === 1 ? '' : 's'}` : `incomplete, ${v} violation${v === 1 ? '' : 's'}`;
  const broken = plan.physics_broken || [];
  if (broken.length > 0) facts += ` · ${broken.length} part${broken.length === 1 ? '' : 's'} against the physics`;
  if (t.adapted_after != null && t.state === 'ready')
    facts += ` · ${plan.valid ? 'valid' : 'meets the advice'} after ${t.adapted_after} episode${t.adapted_after === 1 ? '' : 's'}`;
  $('plan-facts').textContent = facts;
  $('sequences').textContent = s.knowledge.sequences_text;
  const list = $('violations');
  list.replaceChildren();
  for (const c of plan.violated) list.append(el('li', { text: (plan.tradeoff_only ? 'misses, to save time: ' : 'violates ') + c }));
  for (const b of broken) list.append(el('li', { text: 'breaks the physics: ' + b }));
  for (const c of s.knowledge.unmet_wishes) list.append(el('li', { text: 'cannot be met: ' + c }));
}

// ---- the precedence graph (SVG drawn by Graphviz on the server) ----
function renderGraph(s) {
  const physical = $('show-physical').checked ? 1 : 0;
  const src = `/api/graph.svg?physical=${physical}&v=${s.graph_version}`;
  if (src === page.graphSrc) return;
  page.graphSrc = src;
  $('download-graph').href = src;  // the same drawing, saved as a file
  const img = $('graph');
  img.dataset.loaded = '';
  img.src = src;
  const hard = s.knowledge.part_constraints;
  $('graph-note').textContent = hard === 0 && !physical
    ? 'No precedence advice yet: every part stands alone.'
    : 'Left to right: what must come first. ' + (physical ? 'Dashed: only the physics requires it.' : '');
}

// ---- the learning curve (the paper's Figure 8) ----
function renderCurve(s) {
  const box = $('curve');
  box.replaceChildren();
  const W = 420, H = 230, L = 38, R = 10, T = 12, B = 28;
  const points = s.curve;
  const advice = s.knowledge.advice.filter((a) => a.episode >= 0);
  let maxE = Math.max(10, s.trainer.episodes, ...points.map((p) => p[0]), ...advice.map((a) => a.episode));
  const step = niceStep(maxE / 5);
  maxE = Math.ceil(maxE / step) * step;
  const x = (e) => L + (W - L - R) * (e / maxE);
  const y = (r) => T + (H - T - B) * (1 - r);
  for (let r = 0; r <= 1.0001; r += 0.25) {
    box.append(svg('line', { class: 'grid', x1: L, x2: W - R, y1: y(r), y2: y(r) }));
    box.append(svg('text', { class: 'tick', x: L - 4, y: y(r) + 3, 'text-anchor': 'end', text: `${Math.round(r * 100)}%` }));
  }
  for (let e = 0; e <= maxE; e += step)
    box.append(svg('text', { class: 'tick', x: x(e), y: H - B + 13, 'text-anchor': 'middle', text: String(e) }));
  box.append(svg('text', { class: 'tick', x: (L + W - R) / 2, y: H - 3, 'text-anchor': 'middle', text: 'training episode' }));
  box.append(svg('line', { class: 'axis', x1: L, x2: L, y1: T, y2: H - B }));
  box.append(svg('line', { class: 'axis', x1: L, x2: W - R, y1: H - B, y2: H - B }));
  if (points.length > 0) {
    const line = points.map(([e, r]) => `${x(e).toFixed(1)},${y(r).toFixed(1)}`).join(' ');
    const first = points[0], last = points[points.length - 1];
    box.append(svg('polygon', { class: 'area', points: `${x(first[0]).toFixed(1)},${y(0)} ${line} ${x(last[0]).toFixed(1)},${y(0)}` }));
    box.append(svg('polyline', { class: 'rate', points: line }));
  }
  for (const a of advice) {
    box.append(svg('line', { class: 'mark' + (a.retracted ? ' retracted' : ''), x1: x(a.episode), x2: x(a.episode), y1: T, y2: H - B }));
    box.append(svg('text', { class: 'mark-label', x: x(a.episode) + 2, y: T + 8, text: String(a.id) }));
  }
}
function niceStep(raw) {
  const p = Math.pow(10, Math.floor(Math.log10(Math.max(raw, 1))));
  for (const m of [1, 2, 5, 10]) if (raw <= m * p) return m * p;
  return 10 * p;
}

// ---- the advice list ----
function renderAdvice(s) {
  const list = $('advice-list');
  list.replaceChildren();
  const items = s.knowledge.advice;
  const inForce = items.filter((a) => !a.retracted);
  const lastId = inForce.length ? inForce[inForce.length - 1].id : -1;
  for (const a of items) {
    const meta = a.retracted ? 'retracted'
      : `${a.constraints} constraint${a.constraints === 1 ? '' : 's'}` + (a.episode >= 0 ? ` · at episode ${a.episode}` : '');
    const li = el('li', { class: a.retracted ? 'retracted' : '', 'data-id': String(a.id), 'data-retracted': String(a.retracted) },
      el('span', { class: 'num', text: `${a.id}.` }),
      el('span', { class: 'text', text: a.sentence }, el('span', { class: 'meta', text: meta })));
    if (!a.retracted) {
      if (a.id === lastId) li.append(el('button', { class: 'undo', type: 'button', text: 'undo', title: 'retract the last advice (:undo)', onclick: () => send(':undo') }));
      li.append(el('button', { class: 'forget', type: 'button', text: 'forget', title: `retract advice ${a.id} (:forget ${a.id})`, onclick: () => send(`:forget ${a.id}`) }));
    }
    list.append(li);
  }
  $('no-advice').hidden = items.length > 0;
  $('advice-count').textContent = items.length ? `${inForce.length} in force` : '';
}

// ---- the manual, in the loaded assembly's own words ----
function renderManual(s) {
  if (page.partsShown) return;
  page.partsShown = true;
  const a = s.assembly;
  $('assembly-name').textContent = `· teaching the ${a.name} assembly`;
  $('heed-version').textContent = `${s.heed.version} (commit ${s.heed.commit})`;
  document.title = `Heed · ${a.name}`;
  const parts = $('parts');
  for (const p of a.parts) {
    const sw = el('span', { class: 'swatch' });
    sw.style.setProperty('--c', colourOf(p.colour));
    parts.append(el('li', { title: p.id }, sw, `${p.colour} ${p.name}`));
  }
  const ex = $('examples');
  for (const sentence of a.examples) {
    ex.append(el('li', {}, el('button', {
      type: 'button', text: sentence,
      onclick: () => { const line = $('line'); line.value = sentence; line.focus(); },
    })));
  }
}

function render(s) {
  if (page.state && s.version <= page.state.version) return;
  page.state = s;
  document.body.dataset.version = String(s.version);
  renderManual(s);
  renderStatus();
  renderPlan(s);
  renderGraph(s);
  renderCurve(s);
  renderAdvice(s);
}

// ---- the answer to this page's line ----
function utf8Index(text, column) {
  // The server counts columns in bytes of UTF-8, from 1.
  const bytes = new TextEncoder().encode(text);
  return new TextDecoder().decode(bytes.slice(0, Math.max(0, column - 1))).length;
}
function showAnswer(line, reply, failure) {
  const box = $('answer');
  box.hidden = false;
  const said = $('answer-input');
  said.replaceChildren();
  let cls = 'ok';
  if (failure) cls = 'error';
  else if (!reply.ok) cls = 'error';
  else if (reply.kind === 'question' || reply.kind === 'chat' || reply.command) cls = 'info';
  box.className = 'answer ' + cls;
  box.dataset.ok = String(cls !== 'error');
  if (!failure && !reply.ok && reply.column >= 1 && !reply.command) {
    // The offending words: the span the error underlines with carets under the sentence,
    // or else from the error's column to the end of that word.
    let start = Math.min(utf8Index(line, reply.column), line.length);
    let end = line.indexOf(' ', start + 1);
    if (end < 0) end = line.length;
    const rows = String(reply.error || '').split('\n');
    const carets = rows.findIndex((r, i) => i > 0 && /^ *\^+ *$/.test(r) && rows[i - 1].trim() === line.trim());
    if (carets > 0) {
      const indent = rows[carets - 1].indexOf(line.trim()) - line.indexOf(line.trim());
      const from = rows[carets].indexOf('^') - indent;
      const to = rows[carets].lastIndexOf('^') + 1 - indent;
      if (from >= 0 && to <= line.length && from < to) { start = from; end = to; }
    }
    if (start >= line.length) said.append(line, el('mark', { text: '\u00a0' }));
    else said.append(line.slice(0, start), el('mark', { text: line.slice(start, end) }), line.slice(end));
  } else {
    said.append(line);
  }
  $('answer-text').textContent = failure || reply.text || reply.error || '';
  showAnswerButtons(failure ? null : reply.question);
}

// ---- Heed asks (issue 23): the question's answers as buttons, each sending its words ----
const ANSWERS = {
  pair: [['yes', 'Yes'], ['no, the other way round', 'No, the other way round'], ['either way', 'Either way']],
  set: [['yes', 'Yes, it matters'], ['no', 'No, any order']],
};
function showAnswerButtons(question) {
  const box = $('answer-buttons');
  box.replaceChildren();
  const answers = question && typeof question === 'object' ? ANSWERS[question.kind] : null;
  box.hidden = !answers;
  if (!answers) return;
  box.dataset.kind = question.kind;
  for (const [words, label] of answers)
    box.append(el('button', { type: 'button', text: label, 'data-answer': words, onclick: () => { box.hidden = true; send(words); } }));
}

async function send(line) {
  if (page.busy) return;
  page.busy = true;
  renderStatus();
  try {
    const res = await fetch('/api/line', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ line }),
    });
    let reply = null;
    try { reply = await res.json(); } catch (e) { reply = null; }
    if (res.ok && reply) showAnswer(line, reply, null);
    else showAnswer(line, reply || {}, (reply && reply.error) || `the server answered ${res.status}`);
  } catch (e) {
    showAnswer(line, {}, 'the server cannot be reached: ' + e.message);
  } finally {
    page.busy = false;
    renderStatus();
  }
}

// ---- the input line, with its history ----
function remember(line) {
  if (page.history[page.history.length - 1] !== line) page.history.push(line);
  page.history = page.history.slice(-200);
  page.historyAt = page.history.length;
  try { sessionStorage.setItem('heed-history', JSON.stringify(page.history)); } catch (e) { /* private mode */ }
}
$('advice-form').addEventListener('submit', (ev) => {
  ev.preventDefault();
  const input = $('line');
  const line = input.value.trim();
  if (!line || page.busy) return;
  remember(line);
  input.value = '';
  page.draft = '';
  send(line);
});
// Heed asks (issue 23): the answer area shows the question; the worker answers in the input line.
$('ask').addEventListener('click', () => {
  if (page.busy) return;
  remember(':ask');
  send(':ask');
  $('line').focus();
});
// ---- Heed watches (issue 23): the parts dragged into the order of a demonstration ----
function demoIds() { return [...$('demo-list').children].map((li) => li.dataset.part); }
function renumberDemo() { [...$('demo-list').children].forEach((li, i) => { li.querySelector('.step').textContent = `${i + 1}.`; }); }
function openDemo() {
  const s = page.state;
  if (!s) return;
  const byId = new Map(s.assembly.parts.map((p) => [p.id, p]));
  const planned = s.trainer.plan.parts.filter((id) => byId.has(id));  // the plan's order first, then the rest
  const order = planned.concat(s.assembly.parts.map((p) => p.id).filter((id) => !planned.includes(id)));
  const list = $('demo-list');
  list.replaceChildren();
  for (const id of order) {
    const p = byId.get(id);
    const li = el('li', { tabIndex: 0, title: `${p.colour} ${p.name}`, 'data-part': id }, el('span', { class: 'step' }), id);
    li.style.setProperty('--c', colourOf(p.colour));
    li.style.setProperty('--t', inkOf(p.colour));
    list.append(li);
  }
  renumberDemo();
  $('demo').hidden = false;
}
function moveDemo(item, over, after) {
  if (!item || !over || item === over) return;
  over.parentNode.insertBefore(item, after ? over.nextSibling : over);
  renumberDemo();
}
$('demo-list').addEventListener('pointerdown', (ev) => {
  const item = ev.target.closest('#demo-list li');
  if (!item) return;
  ev.preventDefault();
  page.dragging = item;
  item.classList.add('dragging');
  item.focus();
});
document.addEventListener('pointermove', (ev) => {
  const item = page.dragging;
  if (!item) return;
  const hit = document.elementFromPoint(ev.clientX, ev.clientY);
  const over = hit && hit.closest('#demo-list li');
  if (!over || over === item) return;
  const box = over.getBoundingClientRect();
  moveDemo(item, over, ev.clientX > box.left + box.width / 2);
});
document.addEventListener('pointerup', () => {
  if (page.dragging) page.dragging.classList.remove('dragging');
  page.dragging = null;
});
$('demo-list').addEventListener('keydown', (ev) => {
  const item = ev.target.closest('#demo-list li');
  if (!item || !ev.altKey || (ev.key !== 'ArrowLeft' && ev.key !== 'ArrowRight')) return;
  ev.preventDefault();
  if (ev.key === 'ArrowLeft') moveDemo(item, item.previousElementSibling, false);
  else moveDemo(item, item.nextElementSibling, true);
  item.focus();
});
$('demo-start').addEventListener('click', openDemo);
$('demo-cancel').addEventListener('click', () => { $('demo').hidden = true; });
$('demo-watch').addEventListener('click', () => {
  if (page.busy) return;
  const line = ':show ' + demoIds().join(' ');
  const bytes = new TextEncoder().encode(line).length;
  if (bytes > MAX_LINE) {  // the server's limit on a line (docs/web.md)
    showAnswer(line.slice(0, 80) + '…', {}, `this order's :show line is ${bytes} bytes, more than the ${MAX_LINE} a line may have: give it in a file to heed demo FILE`);
    return;
  }
  $('demo').hidden = true;
  send(line);
});
$('line').addEventListener('keydown', (ev) => {
  const input = $('line');
  if (ev.key === 'ArrowUp') {
    if (page.historyAt === page.history.length) page.draft = input.value;
    if (page.historyAt > 0) input.value = page.history[--page.historyAt];
    ev.preventDefault();
  } else if (ev.key === 'ArrowDown') {
    if (page.historyAt < page.history.length) {
      ++page.historyAt;
      input.value = page.historyAt === page.history.length ? page.draft : page.history[page.historyAt];
    }
    ev.preventDefault();
  }
});
$('show-actions').addEventListener('change', () => $('plan-tiles').classList.toggle('with-actions', $('show-actions').checked));
$('show-physical').addEventListener('change', () => { if (page.state) renderGraph(page.state); });
$('graph').addEventListener('load', () => { $('graph').dataset.loaded = page.graphSrc; });
$('graph').addEventListener('error', () => { $('graph-note').textContent = 'The graph could not be drawn (is Graphviz installed?).'; });

// ---- live updates: every open page sees the same session ----
async function loadState() {
  try {
    const res = await fetch('/api/state');
    if (res.ok) { page.online = true; render(await res.json()); }
  } catch (e) { /* the event stream retries */ }
}
function follow() {
  const events = new EventSource('/api/events');
  events.addEventListener('open', () => { page.online = true; renderStatus(); });
  events.addEventListener('state', (ev) => { page.online = true; render(JSON.parse(ev.data)); });
  events.addEventListener('error', () => { page.online = false; renderStatus(); });
}
loadState();
follow();
$('line').focus();
