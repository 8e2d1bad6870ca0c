// The on-screen keyboard's view (browsers only; private to the package):
// its buttons, placed so that they never cover the field typed into, and
// the events a keyboard makes in that field. What each key types, the
// word prediction and the placement are decided in Rust (Keyboard and
// WordList, src/keyboard/); this builds the DOM and sends the events. The
// buttons are pressed by whatever clicks them (a dwell, a pinch, a switch,
// the mouse): DomDriver takes them as it takes the click window's, and a
// press never takes the focus from the field.

import { Keyboard, WordList } from './extras.js';

/** The package's English word list, fetched when the keyboard first opens. */
export const ENGLISH_WORDS = new URL('../words/en.txt', import.meta.url);

/** The last characters before the caret that prediction looks at. */
const BEFORE_CHARS = 64;

/** The `<input>` types typed into as text. */
const TEXT_INPUTS = new Set(['text', 'search', 'email', 'url', 'tel', 'password', '']);

/**
 * Whether `el` is a field the keyboard types into: an `<input>` of a text
 * type, a `<textarea>` or an editable element (not disabled or read-only).
 * @param {EventTarget | null} el
 * @returns {el is HTMLElement}
 */
export function isTextField(el) {
  if (el instanceof HTMLInputElement) return TEXT_INPUTS.has(el.type) && !el.disabled && !el.readOnly;
  if (el instanceof HTMLTextAreaElement) return !el.disabled && !el.readOnly;
  return el instanceof HTMLElement && el.isContentEditable;
}

/** @param {HTMLElement} field @returns {field is HTMLInputElement | HTMLTextAreaElement} */
const isPlain = (field) => field instanceof HTMLInputElement || field instanceof HTMLTextAreaElement;

/**
 * The text before the caret in `field` (its last BEFORE_CHARS characters).
 * @param {HTMLElement} field
 */
function textBefore(field) {
  if (isPlain(field)) return field.value.slice(Math.max(0, (field.selectionStart ?? 0) - BEFORE_CHARS), field.selectionStart ?? 0);
  const sel = field.ownerDocument.getSelection();
  if (!sel || sel.rangeCount === 0 || !field.contains(sel.focusNode)) return '';
  const r = field.ownerDocument.createRange();
  r.selectNodeContents(field);
  r.setEnd(/** @type {Node} */ (sel.focusNode), sel.focusOffset);
  return r.toString().slice(-BEFORE_CHARS);
}

/**
 * The selection inside the editable `field` (the caret put at its end when
 * it is elsewhere).
 * @param {HTMLElement} field
 */
function selectionIn(field) {
  const sel = /** @type {Selection} */ (field.ownerDocument.getSelection());
  if (sel.rangeCount === 0 || !field.contains(sel.anchorNode)) {
    const r = field.ownerDocument.createRange();
    r.selectNodeContents(field);
    r.collapse(false);
    sel.removeAllRanges();
    sel.addRange(r);
  }
  return sel;
}

/**
 * Makes the edit of `inputType` with `data` in `field`, at its caret: the
 * text inserted with setRangeText (an input, a textarea) or the Selection's
 * Range (an editable element).
 * @param {HTMLElement} field
 * @param {string} inputType
 * @param {string | null} data
 */
function edit(field, inputType, data) {
  if (isPlain(field)) {
    const start = field.selectionStart ?? field.value.length;
    const end = field.selectionEnd ?? start;
    if (inputType === 'deleteContentBackward') {
      const from = start !== end ? start : Keyboard.caretAfter(field.value, start, 'left');
      field.setRangeText('', from, end, 'end');
    } else {
      field.setRangeText(inputType === 'insertLineBreak' ? '\n' : data ?? '', start, end, 'end');
    }
    return;
  }
  const sel = selectionIn(field);
  const range = sel.getRangeAt(0);
  const selected = !range.collapsed;
  if (selected) range.deleteContents();
  const text = textAtCaret(range);
  if (inputType === 'deleteContentBackward') {
    if (selected) return;
    if (text && text.offset > 0) {
      const from = Keyboard.caretAfter(text.node.data, text.offset, 'left');
      text.node.deleteData(from, text.offset - from);
      caretAt(sel, text.node, from);
    } else {
      sel.modify('extend', 'backward', 'character');
      sel.deleteFromDocument();
    }
    return;
  }
  if (inputType !== 'insertLineBreak' && text) {
    // Into the text node at the caret, so that typing makes one text node.
    text.node.insertData(text.offset, data ?? '');
    caretAt(sel, text.node, text.offset + (data ?? '').length);
    return;
  }
  const node = inputType === 'insertLineBreak' ? field.ownerDocument.createElement('br') : field.ownerDocument.createTextNode(data ?? '');
  range.insertNode(node);
  range.setStartAfter(node);
  range.collapse(true);
  sel.removeAllRanges();
  sel.addRange(range);
}

/**
 * The text node the collapsed `range` is in or just after, and the caret's
 * offset in it (null: none).
 * @param {Range} range
 */
function textAtCaret(range) {
  const at = range.startContainer;
  if (at instanceof Text) return { node: at, offset: range.startOffset };
  const before = at.childNodes[range.startOffset - 1];
  return before instanceof Text ? { node: before, offset: before.length } : null;
}

/**
 * Puts the caret of `sel` at `offset` in `node`.
 * @param {Selection} sel
 * @param {Node} node
 * @param {number} offset
 */
function caretAt(sel, node, offset) {
  sel.collapse(node, offset);
}

/**
 * Moves the caret of `field` by an arrow.
 * @param {HTMLElement} field
 * @param {import('./extras.js').Arrow} arrow
 */
function moveCaret(field, arrow) {
  if (isPlain(field)) {
    const at = Keyboard.caretAfter(field.value, field.selectionStart ?? 0, arrow);
    field.setSelectionRange(at, at);
    return;
  }
  const back = arrow === 'left' || arrow === 'up';
  selectionIn(field).modify('move', back ? 'backward' : 'forward', arrow === 'left' || arrow === 'right' ? 'character' : 'line');
}

/**
 * Types into `field` as a keyboard does: `keydown`; unless it was
 * cancelled, `beforeinput` and, unless that was cancelled, the edit and
 * `input` (or the caret moved, for an arrow); then `keyup`. Enter in an
 * `<input>` submits its form instead of an edit, as a keyboard's does.
 * @param {HTMLElement} field
 * @param {{ key: string, code: string, inputType: string | null, data: string | null, move: import('./extras.js').Arrow | null }} press
 */
export function typeInto(field, press) {
  const { key, code, inputType, data, move } = press;
  const keys = { key, code, bubbles: true, cancelable: true, composed: true };
  const go = field.dispatchEvent(new KeyboardEvent('keydown', keys));
  if (go && inputType === 'insertLineBreak' && field instanceof HTMLInputElement) {
    field.form?.requestSubmit();
  } else if (go && inputType) {
    const init = { inputType, data, bubbles: true, composed: true };
    if (field.dispatchEvent(new InputEvent('beforeinput', { ...init, cancelable: true }))) {
      edit(field, inputType, data);
      field.dispatchEvent(new InputEvent('input', init));
    }
  } else if (go && move) {
    moveCaret(field, move);
  }
  field.dispatchEvent(new KeyboardEvent('keyup', keys));
}

/** What the keys that show a symbol are called (their accessible names). */
const KEY_NAMES = {
  space: 'Space', backspace: 'Backspace', enter: 'Enter', shift: 'Shift', caps: 'Caps Lock',
  left: 'Left', right: 'Right', up: 'Up', down: 'Down',
};

/** A button of the keyboard: large, never focused, styled by CSSOM (allowed under a CSP without 'unsafe-inline'). */
function keyButton() {
  const b = document.createElement('button');
  b.type = 'button';
  b.tabIndex = -1;
  Object.assign(b.style, {
    flex: '1 1 0', minWidth: '0', minHeight: '56px', margin: '3px', font: '600 22px system-ui, sans-serif',
    color: '#fff', background: '#3a3a3a', border: '2px solid #777', borderRadius: '8px', padding: '0',
  });
  return b;
}

/**
 * The on-screen keyboard: a row of suggestions over the keys, along the
 * bottom or the top of the viewport (whichever leaves the field uncovered),
 * shown while a text field has the focus or when opened from the click
 * window.
 */
export class KeyboardView {
  #keyboard;
  #suggestions;
  #words;
  /** @type {WordList | null} */
  #list = null;
  /** @type {Promise<void> | null} */
  #loading = null;
  #onError;
  /** @type {HTMLElement | null} */
  #field = null;
  /** @type {HTMLElement | null} */
  #lastField = null;
  #row;
  #keys;
  #ownsPlace;
  /** @type {import('./extras.js').Suggestion[]} */
  #shown = [];
  #abort = new AbortController();

  /**
   * @param {object} o
   * @param {Keyboard} o.keyboard  the keys' state (freed by remove())
   * @param {number} o.suggestions  how many words to suggest (0: none)
   * @param {URL | string | false} o.words  the word list's URL (false: no prediction)
   * @param {HTMLElement} [o.container]  where to show it (default: fixed along the viewport's bottom or top)
   * @param {(e: Error) => void} [o.onError]  hears a word list that cannot be read
   */
  constructor({ keyboard, suggestions, words, container, onError = () => {} }) {
    this.#keyboard = keyboard;
    this.#suggestions = words === false ? 0 : suggestions;
    this.#words = words;
    this.#onError = onError;
    const el = document.createElement('div');
    el.className = 'fm-keyboard';
    el.setAttribute('role', 'group');
    el.setAttribute('aria-label', 'Keyboard');
    el.hidden = true;
    this.#row = document.createElement('div');
    this.#row.className = 'fm-keyboard-suggestions';
    this.#keys = document.createElement('div');
    this.#keys.className = 'fm-keyboard-keys';
    for (const part of [this.#row, this.#keys]) Object.assign(part.style, { display: 'flex', flexDirection: 'column' });
    this.#row.style.flexDirection = 'row';
    el.append(this.#row, this.#keys);
    // A press keeps the focus in the field (a cancelled mousedown does, for
    // the mouse's and the pointer's presses alike).
    el.addEventListener('mousedown', (e) => e.preventDefault(), { signal: this.#abort.signal });
    el.addEventListener('click', (e) => this.#clicked(e), { signal: this.#abort.signal });
    this.#ownsPlace = !container;
    if (container) {
      container.append(el);
    } else {
      Object.assign(el.style, {
        position: 'fixed', left: '0', right: '0', bottom: '0', zIndex: '2147483645', padding: '4px',
        background: 'rgba(20,20,20,.96)', boxShadow: '0 0 0 2px #000',
      });
      document.body.append(el);
    }
    this.element = el;
    const doc = el.ownerDocument;
    doc.addEventListener('focusin', (e) => {
      const t = e.composedPath()[0] ?? e.target;
      if (isTextField(t)) this.open(t);
    }, { capture: true, signal: this.#abort.signal });
    doc.addEventListener('focusout', (e) => {
      const t = e.composedPath()[0] ?? e.target;
      if (t === this.#field && !el.contains(/** @type {Node | null} */ (e.relatedTarget))) this.close();
    }, { capture: true, signal: this.#abort.signal });
    this.#render();
  }

  /** Whether it is shown. */
  get isOpen() {
    return !this.element.hidden;
  }

  /** The field it types into (null: none). */
  get field() {
    return this.#field;
  }

  /**
   * Shows it for `field` (default: the focused text field, or the last one
   * typed into).
   * @param {HTMLElement | null} [field]
   */
  open(field) {
    const active = field ?? (isTextField(document.activeElement) ? document.activeElement : this.#lastField);
    if (!this.isOpen) this.#keyboard.reset();
    this.#field = active && active.isConnected ? active : null;
    if (this.#field) this.#lastField = this.#field;
    this.element.hidden = false;
    this.#render();
    this.#loadWords();
  }

  /** Hides it. */
  close() {
    this.element.hidden = true;
    this.#field = null;
  }

  /** Opens it when closed, closes it when open (the click window's Keyboard). */
  toggle() {
    if (this.isOpen) this.close();
    else this.open();
  }

  /** Removes it and frees its keyboard and word list. */
  remove() {
    this.#abort.abort();
    this.element.remove();
    this.#keyboard.free();
    this.#list?.free();
    this.#list = null;
  }

  /** Fetches and reads the word list once (a failure is reported, and the keyboard types without prediction). */
  #loadWords() {
    if (this.#suggestions === 0 || this.#loading || this.#words === false) return;
    const url = this.#words;
    this.#loading = fetch(url)
      .then((r) => {
        if (!r.ok) throw new Error(`the word list ${url} could not be fetched: HTTP ${r.status}`);
        return r.text();
      })
      .then((text) => {
        if (!this.#abort.signal.aborted) {
          this.#list = new WordList(text);
          this.#render();
        }
      })
      .catch((/** @type {Error} */ e) => this.#onError(e));
  }

  /** @param {MouseEvent} e */
  #clicked(e) {
    const b = /** @type {HTMLElement | null} */ (/** @type {Element} */ (e.target).closest?.('button'));
    if (!b || !this.element.contains(b)) return;
    const field = this.#field;
    if (b.dataset.suggestion !== undefined) {
      const s = this.#shown[Number(b.dataset.suggestion)];
      if (s && field) typeInto(field, { key: 'Unidentified', code: '', inputType: 'insertText', data: s.insert, move: null });
    } else if (b.dataset.index !== undefined) {
      const press = this.#keyboard.press(Number(b.dataset.index));
      if (field) typeInto(field, press);
    }
    this.#render();
  }

  /** The keys (as the keyboard's state shows them), the suggestions for the text before the caret, and the place. */
  #render() {
    const k = this.#keyboard;
    const rows = k.rows();
    /** @type {HTMLElement[]} */
    const lines = [];
    for (let i = 0; i < k.keyCount; i++) {
      const r = rows[i];
      if (!lines[r]) {
        lines[r] = document.createElement('div');
        lines[r].style.display = 'flex';
      }
      const b = keyButton();
      b.dataset.index = String(i);
      const kind = k.kind(i);
      b.dataset.key = kind;
      b.textContent = k.label(i);
      if (kind === 'space') b.style.flexGrow = '4';
      if ((kind === 'shift' && k.shift) || (kind === 'caps' && k.caps)) b.setAttribute('aria-pressed', 'true');
      const name = kind === 'layer' ? (k.layer === 'letters' ? 'Digits and symbols' : 'Letters') : KEY_NAMES[/** @type {keyof typeof KEY_NAMES} */ (kind)];
      if (name) b.setAttribute('aria-label', name);
      lines[r].append(b);
    }
    this.#keys.replaceChildren(...lines);
    const field = this.#field;
    this.#shown = this.#list && field ? this.#list.predict(textBefore(field), this.#suggestions) : [];
    /** @type {HTMLElement[]} */
    const slots = [];
    for (let i = 0; i < this.#suggestions; i++) {
      const b = keyButton();
      b.className = 'fm-keyboard-suggestion';
      b.dataset.suggestion = String(i);
      b.style.background = '#24476b';
      const s = this.#shown[i];
      b.textContent = s ? s.word : '';
      b.disabled = !s;
      slots.push(b);
    }
    this.#row.replaceChildren(...slots);
    this.#place();
  }

  /** Along the bottom, or the top when the field would be covered (Keyboard.placement). */
  #place() {
    if (!this.#ownsPlace || this.element.hidden) return;
    const r = this.#field?.getBoundingClientRect();
    const side = r ? Keyboard.placement(r.top, r.bottom, innerHeight, this.element.offsetHeight) : 'bottom';
    this.element.dataset.placement = side;
    Object.assign(this.element.style, side === 'top' ? { top: '0', bottom: '' } : { top: '', bottom: '0' });
  }
}
