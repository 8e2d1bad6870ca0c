// Builds the browser extension (Manifest V3, Chromium) from extension/, the
// package's js/ and the built pkg/:
//
//   dist/extension/                 the unpacked extension (developer mode:
//                                   "Load unpacked")
//   dist/finger-mouse-extension.zip the same files, for "Load unpacked" after
//                                   unzipping, or for a store upload
//
// The manifest's version is package.json's, its icons are drawn here
// (iconRgba, writePng). The content script and the page-world function are
// built by scripts/inline.mjs, which puts the modules they import into them
// (INLINED): a content script is a classic script and the page-world
// function is sent as its source text, and the extension has no
// web-accessible file a page could load instead. The zip is written with
// Node's zlib (deflateRawSync) and the small ZIP writer below: fixed
// timestamps and a sorted file order, so the same sources give the same
// bytes. readZip() reads it back (the build test checks both ways).
//
//   node scripts/extension.mjs      (after node scripts/build.mjs has built pkg/)

import { cpSync, existsSync, mkdirSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { crc32, deflateRawSync, deflateSync, inflateRawSync } from 'node:zlib';
import { inline } from './inline.mjs';
import { rewriteImports } from './layout.mjs';
import { ROOT, UserError, isEntryPoint, main, say } from './util.mjs';

const SOURCE = path.join(ROOT, 'extension');
export const EXTENSION_DIR = path.join(ROOT, 'dist', 'extension');
export const EXTENSION_ZIP = path.join(ROOT, 'dist', 'finger-mouse-extension.zip');
/** What of pkg/ the extension needs: the module's glue and the module. */
const PKG_FILES = ['finger_mouse.js', 'finger_mouse_bg.wasm'];
/** The scripts built with the modules they import inlined: the content script, and the page-world function the service worker injects. */
export const INLINED = ['content.js', 'page_world.js'];

// ---- ZIP (PKWARE APPNOTE 6.3: local headers, central directory, end record) ----

// 1980-01-01 00:00:00 in MS-DOS time and date: the same bytes on every build.
const DOS_TIME = 0;
const DOS_DATE = (0 << 9) | (1 << 5) | 1;
const UTF8 = 0x0800;

/** A ZIP archive of `files` ([{name, data}], names with '/'): deflated where that is smaller. */
export function writeZip(files) {
  const locals = [];
  const central = [];
  let offset = 0;
  for (const { name, data } of files) {
    const nameBytes = Buffer.from(name, 'utf8');
    const deflated = deflateRawSync(data, { level: 9 });
    const method = deflated.length < data.length ? 8 : 0;
    const body = method === 8 ? deflated : data;
    const crc = crc32(data);
    // The fields both records carry, from "version needed" to the name's
    // length, at `at` in each (APPNOTE 4.3.7 and 4.3.12).
    const common = (buf, at) => {
      buf.writeUInt16LE(20, at); // version needed: 2.0 (deflate)
      buf.writeUInt16LE(UTF8, at + 2);
      buf.writeUInt16LE(method, at + 4);
      buf.writeUInt16LE(DOS_TIME, at + 6);
      buf.writeUInt16LE(DOS_DATE, at + 8);
      buf.writeUInt32LE(crc, at + 10);
      buf.writeUInt32LE(body.length, at + 14);
      buf.writeUInt32LE(data.length, at + 18);
      buf.writeUInt16LE(nameBytes.length, at + 22);
    };
    const local = Buffer.alloc(30); // extra field length (28): 0
    local.writeUInt32LE(0x04034b50, 0);
    common(local, 4);
    const entry = Buffer.alloc(46);
    entry.writeUInt32LE(0x02014b50, 0);
    entry.writeUInt16LE((3 << 8) | 20, 4); // made by: Unix, 2.0
    common(entry, 6);
    // extra, comment, disk number, internal attributes: 0
    entry.writeUInt32LE((0o100644 << 16) >>> 0, 38); // external: a regular file, rw-r--r--
    entry.writeUInt32LE(offset, 42);
    locals.push(local, nameBytes, body);
    central.push(entry, nameBytes);
    offset += local.length + nameBytes.length + body.length;
  }
  const dir = Buffer.concat(central);
  const end = Buffer.alloc(22);
  end.writeUInt32LE(0x06054b50, 0);
  end.writeUInt16LE(files.length, 8);
  end.writeUInt16LE(files.length, 10);
  end.writeUInt32LE(dir.length, 12);
  end.writeUInt32LE(offset, 16);
  return Buffer.concat([...locals, dir, end]);
}

/**
 * The files of a ZIP archive ([{name, data}], in central-directory order),
 * read through the central directory and checked against each local header
 * and CRC-32; throws on anything else (this reads what writeZip writes:
 * stored or deflated, no ZIP64, no encryption).
 */
export function readZip(zip) {
  const endAt = zip.lastIndexOf(Buffer.from([0x50, 0x4b, 0x05, 0x06]));
  if (endAt < 0) throw new Error('no end of central directory record');
  const count = zip.readUInt16LE(endAt + 10);
  let p = zip.readUInt32LE(endAt + 16);
  const files = [];
  for (let i = 0; i < count; i++) {
    if (zip.readUInt32LE(p) !== 0x02014b50) throw new Error(`central directory entry ${i}: bad signature`);
    const method = zip.readUInt16LE(p + 10);
    const crc = zip.readUInt32LE(p + 16);
    const size = zip.readUInt32LE(p + 20);
    const nameLen = zip.readUInt16LE(p + 28);
    const skip = zip.readUInt16LE(p + 30) + zip.readUInt16LE(p + 32);
    const at = zip.readUInt32LE(p + 42);
    const name = zip.toString('utf8', p + 46, p + 46 + nameLen);
    if (zip.readUInt32LE(at) !== 0x04034b50) throw new Error(`${name}: bad local header`);
    if (zip.toString('utf8', at + 30, at + 30 + zip.readUInt16LE(at + 26)) !== name) throw new Error(`${name}: local name differs`);
    const start = at + 30 + zip.readUInt16LE(at + 26) + zip.readUInt16LE(at + 28);
    const body = zip.subarray(start, start + size);
    const data = method === 8 ? inflateRawSync(body) : method === 0 ? Buffer.from(body) : null;
    if (!data) throw new Error(`${name}: compression method ${method}`);
    if (crc32(data) !== crc) throw new Error(`${name}: CRC-32 mismatch`);
    files.push({ name, data });
    p += 46 + nameLen + skip;
  }
  return files;
}

// ---- the icons (PNG, drawn here: no image files in the repository) ----

/** The icon sizes the manifest names (the store needs 128; the toolbar 16 and 32). */
export const ICON_SIZES = [16, 32, 48, 128];

/** A PNG (8-bit RGBA, no interlace) of `rgba`, width × height × 4 bytes. */
export function writePng(width, height, rgba) {
  const chunk = (type, data) => {
    const head = Buffer.alloc(8);
    head.writeUInt32BE(data.length, 0);
    head.write(type, 4, 'latin1');
    const crc = Buffer.alloc(4);
    crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
    return Buffer.concat([head, data, crc]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr.set([8, 6, 0, 0, 0], 8); // depth 8, RGBA, deflate, filter 0, no interlace
  const rows = Buffer.alloc((width * 4 + 1) * height);
  for (let y = 0; y < height; y++) rgba.copy(rows, y * (width * 4 + 1) + 1, y * width * 4, (y + 1) * width * 4);
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', ihdr),
    chunk('IDAT', deflateSync(rows, { level: 9 })),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}

/**
 * The icon at `size` px: the on-page cursor (content.js) seen from above, a
 * red dot in a white ring in a black ring, anti-aliased by 4 × 4 samples per
 * pixel. Radii as the cursor's: red to 11/17, white to 14/17, black to 1.
 */
export function iconRgba(size) {
  const rings = [
    [11 / 17, [255, 0, 80]],
    [14 / 17, [255, 255, 255]],
    [1, [0, 0, 0]],
  ];
  const out = Buffer.alloc(size * size * 4);
  const r = size / 2;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const sum = [0, 0, 0, 0];
      for (let k = 0; k < 16; k++) {
        const d = Math.hypot(x + ((k % 4) + 0.5) / 4 - r, y + (Math.floor(k / 4) + 0.5) / 4 - r) / r;
        const ring = rings.find(([edge]) => d <= edge);
        if (!ring) continue;
        for (let c = 0; c < 3; c++) sum[c] += ring[1][c];
        sum[3]++;
      }
      const i = (y * size + x) * 4;
      if (sum[3] === 0) continue;
      for (let c = 0; c < 3; c++) out[i + c] = Math.round(sum[c] / sum[3]);
      out[i + 3] = Math.round((255 * sum[3]) / 16);
    }
  }
  return out;
}

// ---- the extension ----

/** Every file under `dir`, as paths relative to it with '/', sorted. */
export function listFiles(dir) {
  return readdirSync(dir, { recursive: true })
    .map((f) => f.split(path.sep).join('/'))
    .filter((f) => statSync(path.join(dir, f)).isFile())
    .sort();
}

function manifest() {
  const m = JSON.parse(readFileSync(path.join(SOURCE, 'manifest.json'), 'utf8'));
  m.version = JSON.parse(readFileSync(path.join(ROOT, 'package.json'), 'utf8')).version;
  m.icons = Object.fromEntries(ICON_SIZES.map((n) => [String(n), `icons/icon-${n}.png`]));
  m.action.default_icon = m.icons;
  return m;
}

/** Writes dist/extension/ and dist/finger-mouse-extension.zip from extension/, js/ and pkg/. */
export function buildExtension() {
  const pkg = path.join(ROOT, 'pkg');
  const missing = PKG_FILES.filter((f) => !existsSync(path.join(pkg, f)));
  if (missing.length) throw new UserError(`pkg/ lacks ${missing.join(', ')}: build the wasm package first (node scripts/build.mjs)`);
  rmSync(EXTENSION_DIR, { recursive: true, force: true });
  mkdirSync(EXTENSION_DIR, { recursive: true });
  cpSync(SOURCE, EXTENSION_DIR, { recursive: true });
  // extension/ imports ../js/… and ../pkg/…; here they are inside it.
  rewriteImports(EXTENSION_DIR);
  writeFileSync(path.join(EXTENSION_DIR, 'manifest.json'), `${JSON.stringify(manifest(), null, 2)}\n`);
  // Not the types, nor Node's entry points, nor the scenes module's (the
  // extension has no demo).
  const unused = (f) => f.endsWith('.d.ts') || ['node.js', 'scenes.js', 'scenes-node.js'].includes(path.basename(f));
  cpSync(path.join(ROOT, 'js'), path.join(EXTENSION_DIR, 'js'), { recursive: true, filter: (f) => !unused(f) });
  mkdirSync(path.join(EXTENSION_DIR, 'icons'));
  for (const n of ICON_SIZES) writeFileSync(path.join(EXTENSION_DIR, 'icons', `icon-${n}.png`), writePng(n, n, iconRgba(n)));
  mkdirSync(path.join(EXTENSION_DIR, 'pkg'));
  for (const f of PKG_FILES) cpSync(path.join(pkg, f), path.join(EXTENSION_DIR, 'pkg', f));
  // In place: their imports are the copies in dist/extension/ (js/ among them).
  const inlined = new Set();
  for (const entry of INLINED) {
    const { code, files } = inline(path.join(EXTENSION_DIR, entry));
    writeFileSync(path.join(EXTENSION_DIR, entry), code);
    for (const f of files) inlined.add(f);
  }
  // The extension's own modules that were inlined are not shipped again (the package's js/ is).
  for (const f of inlined) if (path.dirname(f) === EXTENSION_DIR && !INLINED.includes(path.basename(f))) rmSync(f);
  const names = listFiles(EXTENSION_DIR);
  const zip = writeZip(names.map((name) => ({ name, data: readFileSync(path.join(EXTENSION_DIR, name)) })));
  writeFileSync(EXTENSION_ZIP, zip);
  say(`dist/extension/: the browser extension (${names.length} files); dist/finger-mouse-extension.zip: ${(zip.length / 1024).toFixed(1)} KiB`);
}

if (isEntryPoint(import.meta.url)) main(async () => buildExtension());
