// What the calibration of init=auto says (js/element_text.js,
// calibrationText): the place as the person sees it, the tape colours
// suggested, the circle asked for, and nothing when there is nothing to say.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import { calibrationText } from '../../js/element_text.js';

const mask = { width: 1, height: 1, data: new Uint8ClampedArray(4) };
const circle = { x: 500, y: 190, radius: 18 };
/** A frame event's calibration of `kind`, with `rest` over nothing. */
const cal = (kind, rest = {}) => ({ kind, box: null, count: null, place: null, suggest: null, also: null, circle: null, mask, ...rest });

test('too close: the place in thirds as the person sees it, the tapes that will work better, the circle', () => {
  const shirt = cal('tooClose', { place: { column: 0, row: 2 }, suggest: 'blue', also: 'green', circle });
  assert.equal(calibrationText(shirt, false), "Something in view (lower left) is close to the tape's colour: blue or green tape will work better. Hold the tape still in the circle for a moment.");
  // A mirrored preview shows the picture's left on the right.
  assert.match(calibrationText(shirt, true), /^Something in view \(lower right\)/);
  const one = cal('tooClose', { place: { column: 1, row: 1 }, suggest: 'green', also: null, circle });
  assert.match(calibrationText(one, false), /^Something in view \(middle\) is close to the tape's colour: green tape will work better\./);
  assert.match(calibrationText(cal('tooClose', { place: { column: 2, row: 1 }, suggest: 'red' }), false), /\(right\).*red tape will work better\.$/);
});

test('look-alikes ask for the circle; a lone marker not yet moved asks for a move; the rest say nothing', () => {
  assert.equal(calibrationText(cal('lookAlikes', { count: 2, place: { column: 1, row: 0 }, circle }), false), "Other things in view have the tape's colour. Hold the tape still in the circle for a moment.");
  assert.equal(calibrationText(cal('waiting'), false), 'Marker seen: move your taped finger a little to start.');
  assert.equal(calibrationText(cal('waiting', { circle }), false), 'Hold the tape still in the circle for a moment.');
  for (const kind of ['none', 'clear', 'held']) assert.equal(calibrationText(cal(kind), false), null, kind);
  assert.equal(calibrationText(null, false), null);
});
