// Reading a camera frame into a tracker's frame buffer (browsers only): the
// whole frame while searching, and only the region the tracker reads next
// (`tracker.nextRegion()`) while tracking, so that the cost of a frame does
// not grow with the camera's resolution (issue 12).
//
// Two ways, tried in this order:
//
//   'videoframe'  new VideoFrame(video).copyTo(dest, { rect, layout, format: 'RGBA' }):
//                 the browser converts (I420/NV12 → RGBA) and writes only the
//                 region's rows, each at its place in the full-size buffer
//                 (layout: offset of the region's first pixel, the frame's
//                 stride). One copy, straight into wasm memory. For an I420
//                 frame (BT.601 limited range, what Chromium assumes without a
//                 colour space) and a region of at most a quarter of the
//                 frame, the region is copied as I420 into the tracker's
//                 i420Buffer() and converted in Rust (tracker.writeI420): at
//                 1280×720 the browser's RGBA conversion of a 164×168 region
//                 took 0.265 ms, the I420 copy 0.004 ms.
//   'canvas'      drawImage of the region alone into a canvas of the frame's
//                 size, getImageData of the region, and one set() a row.
//
// The bytes outside the region are left as they were: the tracker reads none
// of them (crates/wasm: `track(rgba)` copies the same rows from a JS array).

/**
 * A region `{x, y, width, height}` clipped to a `width × height` frame, in
 * whole pixels, its top-left corner moved to even coordinates (reading more
 * is harmless; VideoFrame.copyTo of an I420 frame from an odd corner gave
 * other colours than the whole frame's conversion, measured in headless
 * Chromium 148: chroma is sampled per 2×2 block); null for the whole frame.
 */
export function clipRegion(rect, width, height) {
  if (!rect) return null;
  const x = Math.max(0, Math.floor(rect.x)) & ~1;
  const y = Math.max(0, Math.floor(rect.y)) & ~1;
  const right = Math.min(width, Math.ceil(rect.x + rect.width));
  const bottom = Math.min(height, Math.ceil(rect.y + rect.height));
  if (right <= x || bottom <= y) return { x: 0, y: 0, width: 0, height: 0 };
  if (x === 0 && y === 0 && right === width && bottom === height) return null;
  return { x, y, width: right - x, height: bottom - y };
}

/** Copies the rows of `rect` from `src` (a `rect.width × rect.height` RGBA block) into `dest` (a `width`-wide frame). */
export function copyRows(dest, src, rect, width) {
  const stride = width * 4;
  const row = rect.width * 4;
  for (let r = 0; r < rect.height; r++) {
    dest.set(src.subarray(r * row, r * row + row), (rect.y + r) * stride + rect.x * 4);
  }
}

/**
 * The region widened to even sides, when `frame` is I420 in BT.601 limited
 * range and the region is at most a quarter of the frame (the whole frame
 * converts faster in the browser); otherwise null.
 */
function i420Box(frame, region, width, height) {
  const cs = frame.colorSpace;
  const bt601 = (cs?.matrix ?? 'smpte170m') === 'smpte170m' || cs?.matrix === 'bt470bg';
  if (frame.format !== 'I420' || !bt601 || cs?.fullRange === true || frame.visibleRect?.x || frame.visibleRect?.y) return null;
  const w = Math.min(width - region.x, region.width + (region.width % 2));
  const h = Math.min(height - region.y, region.height + (region.height % 2));
  if (w % 2 || h % 2 || w * h * 4 > width * height) return null;
  return { x: region.x, y: region.y, width: w, height: h };
}

/** The I420 way: the region's planes into `tracker.i420Buffer()`, converted by `tracker.writeI420`. */
async function readI420(frame, tracker, box) {
  const buffer = tracker.i420Buffer();
  const [y, u, v] = await frame.copyTo(buffer, { rect: box });
  if (buffer.byteLength === 0) return false;
  tracker.writeI420(box.x, box.y, box.width, box.height, y.offset, y.stride, u.offset, u.stride, v.offset, v.stride);
  // i420Buffer()'s first allocation may have grown wasm memory: the view
  // trackBuffer() checks is made again (the same one when nothing moved).
  tracker.frameBuffer();
  return true;
}

/**
 * Reads camera frames into RGBA frame buffers, whole or by region: the
 * current frame of a `<video>` (main thread), or a `VideoFrame` (a Worker's,
 * from a MediaStreamTrackProcessor or transferred from the page).
 */
export class FrameReader {
  #kind;
  #ctx;

  /**
   * `ctx`: a 2D context (willReadFrequently) of a canvas or an
   * OffscreenCanvas, for the canvas way (sized to each frame here);
   * `kind`: 'videoframe' to try VideoFrame.copyTo first (where the browser
   * has it), 'canvas' to use the canvas only.
   */
  constructor(ctx, kind = typeof VideoFrame === 'function' ? 'videoframe' : 'canvas') {
    this.#ctx = ctx;
    this.#kind = kind === 'videoframe' && typeof VideoFrame === 'function' ? 'videoframe' : 'canvas';
  }

  /** 'videoframe' or 'canvas' (after a VideoFrame failure the reader stays on the canvas). */
  get kind() {
    return this.#kind;
  }

  /**
   * Writes the frame of `source` (`width × height`: a `<video>`'s current
   * frame, or a VideoFrame, which stays open: its owner closes it) into
   * `dest` (`width × height × 4` bytes, such as `tracker.frameBuffer()`),
   * only `rect` of it when given (clipped to the frame); `tracker`, when
   * `dest` is its frame buffer, allows the I420 way. Resolves to false when
   * nothing could be written (a buffer was detached meanwhile: wasm memory
   * grew).
   * @param {HTMLVideoElement | VideoFrame} source
   * @param {Uint8Array} dest
   * @param {number} width
   * @param {number} height
   * @param {import('./index.js').Box | null} [rect]
   * @param {import('./index.js').Tracker | import('./index.js').HandTracker | null} [tracker]
   * @returns {Promise<boolean>}
   */
  async read(source, dest, width, height, rect = null, tracker = null) {
    const region = clipRegion(rect, width, height);
    if (region && (region.width === 0 || region.height === 0)) return dest.byteLength !== 0;
    if (this.#kind === 'videoframe') {
      const given = source instanceof VideoFrame;
      /** @type {VideoFrame | null} */
      let f = null;
      try {
        f = given ? source : new VideoFrame(source);
        const v = f.visibleRect;
        if (v && (v.width !== width || v.height !== height)) throw new Error('size');
        if (dest.byteLength === 0) return false;
        const i420 = tracker && region && i420Box(f, region, width, height);
        if (i420) return await readI420(f, tracker, i420);
        const r = region ?? { x: 0, y: 0, width, height };
        // Relative to the visible rectangle, which is where copyTo's rect is measured from.
        const rectInFrame = { x: (v?.x ?? 0) + r.x, y: (v?.y ?? 0) + r.y, width: r.width, height: r.height };
        await f.copyTo(dest, { rect: rectInFrame, layout: [{ offset: (r.y * width + r.x) * 4, stride: width * 4 }], format: 'RGBA' });
        return true;
      } catch {
        // A buffer detached while copying says nothing against VideoFrame.
        if (dest.byteLength === 0) return false;
        this.#kind = 'canvas';
      } finally {
        if (!given) f?.close();
      }
    }
    const ctx = this.#ctx;
    if (ctx.canvas.width !== width || ctx.canvas.height !== height) [ctx.canvas.width, ctx.canvas.height] = [width, height];
    if (!region) {
      ctx.drawImage(source, 0, 0, width, height);
      const pixels = ctx.getImageData(0, 0, width, height).data;
      if (dest.byteLength === 0) return false;
      dest.set(pixels);
      return true;
    }
    const { x, y, width: w, height: h } = region;
    ctx.drawImage(source, x, y, w, h, x, y, w, h);
    const pixels = ctx.getImageData(x, y, w, h).data;
    if (dest.byteLength === 0) return false;
    copyRows(dest, pixels, region, width);
    return true;
  }
}
