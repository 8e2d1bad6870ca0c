// The page's practice: an ISO 9241-411 Fitts' law task (a ring of targets,
// selected in the standard's order) with the finger pointer or the mouse.
// The layout, the order, whether a selection hit and the statistics
// (effective-width method) are the package's FittsSession (src/fitts.rs);
// this module places the targets and records the selections.

import { FittsSession, isFingerMouseEvent } from './js/index.js';

const $ = (id) => document.getElementById(id);
let announce = () => {};
let area = null;
let task = null;

/** Wires the practice's controls; `announce(text)` says the result to screen readers. */
export function setupPractice(options) {
  announce = options.announce;
  area = $('fitts-area');
  area.addEventListener('click', onSelect);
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
  task = { n, width, targets, order: FittsSession.sequence(n), k: 0, session: new FittsSession(width), from: null, t: 0, finger: 0, mouse: 0 };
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
  const target = task.targets[task.order[task.k]];
  if (isFingerMouseEvent(e)) task.finger++;
  else task.mouse++;
  const now = performance.now();
  if (task.k === 0) {
    if (!task.session.isHit(target.x, target.y, p.x, p.y)) return;
    task.from = p;
    task.t = now;
    task.k = 1;
    highlight();
    progress(`1 of ${task.n}: go across.`);
    return;
  }
  const hit = task.session.addTrial(task.from.x, task.from.y, target.x, target.y, p.x, p.y, Math.max(1, now - task.t));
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
  const s = task.session.summary();
  area.classList.remove('running');
  for (const t of task.targets) t.el.classList.remove('current');
  if (!s) return progress('Not enough selections to measure.');
  const input = task.finger >= task.mouse ? 'finger' : 'mouse';
  const row = document.createElement('tr');
  const cells = [input, s.trials, s.errors, s.movementTimeMs.toFixed(0), s.id.toFixed(2), s.effectiveWidth.toFixed(1), s.effectiveId.toFixed(2), s.throughput.toFixed(2)];
  for (const c of cells) {
    const td = document.createElement('td');
    td.textContent = String(c);
    row.append(td);
  }
  $('fitts-results').prepend(row);
  const text = `Done: ${s.trials} selections, ${s.errors} errors, movement time ${s.movementTimeMs.toFixed(0)} ms, throughput ${s.throughput.toFixed(2)} bits per second.`;
  progress(text);
  announce(text);
  dispatchEvent(new CustomEvent('fingermouse:fitts', { detail: { input, ...s } }));
}
