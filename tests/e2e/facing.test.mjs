// A webcam facing the person who points (issue 26): the fake camera plays a
// facing scene of the report side (point/light, seed 201: a room, a face
// with its lips, clothes, the taped finger raised in front), the page is
// opened with ?start&init=auto, and the marker finder must start on the
// tape by itself and the tips follow it, each against its own frame's
// truth (the clip's frames are stamped).
//
// The `red` look (a shirt, lipstick and a mug of the tape's red), on which
// init=auto must not start by itself but ask for the circle and say the
// tape is too close to the shirt: calibration.test.mjs.

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { clip as writeClip, median, problems, tipsOnOneFile } from './helpers.mjs';

let tmp;
let clip;

before(() => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-facing-'));
  clip = writeClip(tmp, 'point/light', { seed: 201 });
});

after(() => {
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

test('a webcam facing the person: init=auto starts on the tape by itself, and the tips follow it', async () => {
  const { errors, unknown, log } = await tipsOnOneFile(clip, 90);
  const med = median(errors);
  const far = errors.filter((e) => e > 10).length;
  console.log(`# point/light (seed 201) on the fake camera, init=auto: ${errors.length} tips, median error ${med.toFixed(2)} px, ${far} more than 10 px off`);
  assert.equal(unknown, 0, 'every tracked frame carries its stamp');
  assert.ok(errors.length >= 60, `${errors.length} tips scored`);
  assert.ok(med <= 1.5, `median error ${med} px > 1.5 px`);
  assert.ok(far <= errors.length * 0.05, `${far} of ${errors.length} tips more than 10 px off`);
  assert.deepEqual(problems(log), []);
});
