// The page's practice: an ISO 9241-411 Fitts' law task (a ring of targets,
// selected in the standard's order) with the finger pointer or the mouse.
// The layout, the order, whether a selection hit and the statistics
// (effective-width method) are the package's FittsSession (src/fitts.rs);
// this module places the targets and records the selections, each with how
// it was made: the finger pointer's dwell or pinch (the <finger-mouse>
// element's `click` event, which follows the DOM click it made, says which)
// or the mouse. The results give each way its own row and throughput.

import { FittsSession, isFingerMouseEvent } from '../js/index.js';

/** The page's element of that id (its HTML has each one used here). @param {string} id @returns {any} */
const $ = (id) => document.getElementById(id);
/** @type {(text: string) => void} */
let announce = () => {};
/** @type {any} */
let area = null;
/** The practice under way: its targets, their order, the trial it is at, the statistics. @type {any} */
let task = null;
// The finger pointer's DOM clicks waiting for the element's click event
// that says how each was made ('dwell' or 'pinch'): it follows its DOM
// click in the same frame (one frame may carry a dwell's and a pinch's).
const unlabelled = [];

/** The results' Input column for each way of selecting. */
const INPUT = Object.freeze({ dwell: 'finger, dwell', pinch: 'finger, pinch', mouse: 'mouse' });

/**
 * Wires the practice's controls; `announce(text)` says the result to screen
 * readers; `pointer` is the <finger-mouse> element (its `click` events say
 * whether a dwell or a pinch clicked).
 */
export function setupPractice(options) {
  announce = options.announce;
  area = $('fitts-area');
  area.addEventListener('click', onSelect);
  options.pointer.addEventListener('click', (e) => {
    const s = unlabelled.find((u) => !u.by);
    if (s) s.by = e.detail.source === 'pinch' ? 'pinch' : 'dwell';
  });
  $('fitts-start').addEventListener('click', startPractice);
}

function startPractice() {
  const n = Number($('fitts-count').value);
  const width = Number($('fitts-width').value);
  for (const el of area.querySelectorAll('.target')) el.remove();
  const r = area.getBoundingClientRect();
  const diameter = Math.max(width * 2, Math.min(r.width, r.height) - width - 24);
  const c = FittsSession.layout(n, r.width / 2, r.height / 2, diameter);
  const targets = [];
  for (let i = 0; i < n; i++) {
    const el = document.createElement('div');
    el.className = 'target';
    el.style.width = el.style.height = `${width}px`;
    el.style.left = `${c[2 * i] - width / 2}px`;
    el.style.top = `${c[2 * i + 1] - width / 2}px`;
    area.append(el);
    targets.push({ el, x: c[2 * i], y: c[2 * i + 1] });
  }
  task?.session.free();
  task = { n, width, targets, order: FittsSession.sequence(n), k: 0, session: new FittsSession(width), from: null, t: 0 };
  area.classList.add('running');
  area.scrollIntoView({ block: 'nearest' });
  highlight();
  progress(`Select the highlighted circle to begin (${n} selections follow).`);
}

function highlight() {
  task.targets.forEach((t, i) => t.el.classList.toggle('current', i === task.order[task.k]));
}

function progress(text) {
  $('fitts-progress').textContent = text;
}

function onSelect(e) {
  if (!task || task.k > task.n) return;
  const r = area.getBoundingClientRect();
  const p = { x: e.clientX - r.left, y: e.clientY - r.top };
  const now = performance.now();
  if (!isFingerMouseEvent(e)) return select(p, now, 'mouse');
  // The element's click event comes after this DOM click, in the same
  // frame's task: a microtask runs once both are done.
  const s = { by: null };
  unlabelled.push(s);
  queueMicrotask(() => {
    unlabelled.splice(unlabelled.indexOf(s), 1);
    select(p, now, s.by ?? 'dwell');
  });
}

/** A selection at `p` (area px) at time `now`, made `by` 'dwell', 'pinch' or 'mouse'. */
function select(p, now, by) {
  if (!task || task.k > task.n) return;
  const target = task.targets[task.order[task.k]];
  if (task.k === 0) {
    if (!task.session.isHit(target.x, target.y, p.x, p.y)) return;
    task.from = p;
    task.t = now;
    task.k = 1;
    highlight();
    progress(`1 of ${task.n}: go across.`);
    return;
  }
  const hit = task.session.addTrial(task.from.x, task.from.y, target.x, target.y, p.x, p.y, Math.max(1, now - task.t), by);
  target.el.classList.add(hit ? 'hit' : 'miss');
  setTimeout(() => target.el.classList.remove('hit', 'miss'), 250);
  task.from = p;
  task.t = now;
  task.k++;
  if (task.k > task.n) return finishPractice();
  highlight();
  progress(`${task.k} of ${task.n}${hit ? '' : ' (missed)'}.`);
}

function finishPractice() {
  const session = task.session;
  area.classList.remove('running');
  for (const t of task.targets) t.el.classList.remove('current');
  // A row for each way of selecting with two trials or more (one needs two
  // for its spread), so that pinch and dwell throughput stand side by side.
  const ways = ['dwell', 'pinch', 'mouse'].map((by) => ({ by, s: session.summary(by) })).filter((w) => w.s);
  const all = session.summary();
  if (!all) return progress('Not enough selections to measure.');
  if (!ways.length) ways.push({ by: 'mixed', s: all });
  for (const { by, s } of ways.reverse()) {
    const row = document.createElement('tr');
    const cells = [INPUT[by] ?? by, s.trials, s.errors, s.movementTimeMs.toFixed(0), s.id.toFixed(2), s.effectiveWidth.toFixed(1), s.effectiveId.toFixed(2), s.throughput.toFixed(2)];
    for (const c of cells) {
      const td = document.createElement('td');
      td.textContent = String(c);
      row.append(td);
    }
    $('fitts-results').prepend(row);
  }
  ways.reverse();
  const each = ways.length > 1 ? ` (${ways.map(({ by, s }) => `${INPUT[by]}: ${s.throughput.toFixed(2)}`).join('; ')})` : '';
  const text = `Done: ${all.trials} selections, ${all.errors} errors, movement time ${all.movementTimeMs.toFixed(0)} ms, throughput ${all.throughput.toFixed(2)} bits per second${each}.`;
  progress(text);
  announce(text);
  const by = Object.fromEntries(ways.map(({ by: b, s }) => [b, s]));
  // `input`: the way most selections were made (as before), `by`: each way's own summary.
  const input = ['dwell', 'pinch', 'mouse'].reduce((a, b) => (session.count(b) > session.count(a) ? b : a));
  dispatchEvent(new CustomEvent('fingermouse:fitts', { detail: { input: input === 'mouse' ? 'mouse' : 'finger', selectedBy: input, by, ...all } }));
}
