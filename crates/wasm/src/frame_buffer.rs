//! [`FrameBuffer`]: a buffer in wasm memory that JavaScript writes frames
//! into through a `Uint8Array` view (a tracker's or a marker finder's
//! `frameBuffer()`, a tracker's `i420Buffer()`), whose allocation only ever
//! holds frames, so that a view JavaScript still holds can never write into
//! memory that belongs to anything else.
//!
//! A `Uint8Array` view of wasm memory cannot be revoked: after `reset` to
//! another size or `free()`, a view made before still points at the same
//! bytes. So the bytes behind a view are never given back to the allocator:
//!
//! * the allocation is kept for its owner's life and sized for the largest
//!   frame seen (a `reset` to a smaller size keeps it);
//! * an allocation that is given up (a `reset` to a larger size, or the
//!   owner's `free()`) goes to a pool that only frame buffers are taken
//!   from, so that a stale view writes at worst into another frame buffer's
//!   pixels, which its owner writes before every frame. (Issue 28: the
//!   marker finder's buffer and the I420 buffer were plain allocations;
//!   writing through a view of one kept after `free()` changed another
//!   tracker's estimates and trapped.)
//!
//! That a view went stale is made visible in JavaScript (js/core.js,
//! js/extras.js): `trackBuffer()`, `writeI420()` and the finder's `find()`,
//! `findAt()` and `startTracker()` throw when the view last handed out no
//! longer is their buffer (memory grew, or a `reset` changed the size).

use finger_mouse::frame::Rect;
use js_sys::Uint8Array;
use std::cell::RefCell;

thread_local! {
    /// Allocations given up by frame buffers, to be reused only by frame
    /// buffers. wasm32 has one thread; the pool holds at most the frame
    /// buffers that were alive at once.
    static POOL: RefCell<Vec<Vec<u8>>> = const { RefCell::new(Vec::new()) };
}

/// A frame of `len` bytes (`width × height × 4` of RGBA) at the start of an
/// allocation that is only ever used for frames.
pub(crate) struct FrameBuffer {
    /// The allocation, all of it initialised (`bytes.len()` is its size).
    bytes: Vec<u8>,
    /// The frame's length, at most `bytes.len()`.
    len: usize,
}

impl FrameBuffer {
    /// A frame buffer of `len` bytes holding `frame` (`len` bytes): from the
    /// pool when an allocation there is large enough (the smallest such),
    /// else newly allocated, which may grow wasm memory.
    pub(crate) fn new(frame: &[u8]) -> FrameBuffer {
        let mut buffer = FrameBuffer {
            bytes: take(frame.len()),
            len: frame.len(),
        };
        buffer.as_mut_slice().copy_from_slice(frame);
        buffer
    }

    /// A frame buffer of `len` zero bytes, from the pool as [`Self::new`]
    /// (none at all for 0 bytes: an empty buffer owns no allocation).
    pub(crate) fn zeroed(len: usize) -> FrameBuffer {
        let mut buffer = FrameBuffer {
            bytes: if len == 0 { Vec::new() } else { take(len) },
            len,
        };
        buffer.as_mut_slice().fill(0);
        buffer
    }

    /// Makes the buffer `len` bytes long, zeroed, when it is shorter (an
    /// allocation too small swapped for one from the pool, the old one going
    /// there); a buffer at least that long is left as it is.
    pub(crate) fn grow_zeroed(&mut self, len: usize) {
        if len > self.len {
            let old = std::mem::replace(self, FrameBuffer::zeroed(len));
            drop(old);
        }
    }

    /// Makes this the frame buffer of `frame` (`frame.len()` bytes), keeping
    /// the allocation when it is large enough and otherwise swapping it for
    /// a larger one (the old one goes to the pool).
    pub(crate) fn replace(&mut self, frame: &[u8]) {
        if frame.len() > self.bytes.len() {
            let old = std::mem::replace(&mut self.bytes, take(frame.len()));
            give(old);
        }
        self.len = frame.len();
        self.as_mut_slice().copy_from_slice(frame);
    }

    /// The frame's bytes.
    pub(crate) fn as_slice(&self) -> &[u8] {
        &self.bytes[..self.len]
    }

    /// The frame's bytes, to write into.
    pub(crate) fn as_mut_slice(&mut self) -> &mut [u8] {
        &mut self.bytes[..self.len]
    }

    /// Address of the frame in wasm memory.
    pub(crate) fn ptr(&mut self) -> *mut u8 {
        self.bytes.as_mut_ptr()
    }

    /// The frame's length in bytes.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// Copies the rows of `region` of a `width`-wide RGBA frame from `array`
    /// (a whole frame of this buffer's length) to the same place here: what
    /// a tracker's `track(rgba)` reads next, and nothing else.
    pub(crate) fn copy_region(&mut self, array: &Uint8Array, region: Rect, width: u32) {
        let stride = width as usize * 4;
        let (x, row) = (region.x as usize * 4, region.width as usize * 4);
        let buffer = self.as_mut_slice();
        for y in region.y as usize..(region.y as usize + region.height as usize) {
            let at = y * stride + x;
            array
                .subarray(at as u32, (at + row) as u32)
                .copy_to(&mut buffer[at..at + row]);
        }
    }

    /// A `Uint8Array` view of the frame in wasm memory (a tracker's or a
    /// finder's `frameBuffer()`, a tracker's `i420Buffer()`).
    pub(crate) fn view(&mut self) -> Uint8Array {
        let len = self.len;
        // SAFETY: the view aliases this allocation, which is only ever used
        // for frames (see the module docs): while its owner lives it is the
        // owner's, and afterwards a pooled frame buffer's, never another
        // object's memory. JavaScript may write into it between calls; Rust
        // reads it only inside the owner's calls, when no JavaScript runs.
        #[allow(unsafe_code)]
        unsafe {
            Uint8Array::view_mut_raw(self.ptr(), len)
        }
    }
}

impl Drop for FrameBuffer {
    fn drop(&mut self) {
        give(std::mem::take(&mut self.bytes));
    }
}

/// The smallest pooled allocation of at least `len` bytes (`len` > 0; of
/// those, the one given up last), or a new one of exactly `len` bytes.
fn take(len: usize) -> Vec<u8> {
    POOL.with_borrow_mut(|pool| {
        // The last given up first among equals: its pages are the warmest.
        let best = pool
            .iter()
            .enumerate()
            .rev()
            .filter(|(_, b)| b.len() >= len)
            .min_by_key(|(_, b)| b.len())
            .map(|(i, _)| i);
        match best {
            Some(i) => pool.swap_remove(i),
            None => vec![0u8; len],
        }
    })
}

/// Gives an allocation to the pool (empty ones are dropped: they own no
/// bytes a view could point at).
fn give(bytes: Vec<u8>) {
    if !bytes.is_empty() {
        POOL.with_borrow_mut(|pool| pool.push(bytes));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn allocations_are_kept_and_reused_only_by_frame_buffers() {
        let mut a = FrameBuffer::new(&[1; 16]);
        let first = a.ptr();
        a.replace(&[2; 8]);
        assert_eq!(
            (a.ptr(), a.as_slice()),
            (first, &[2u8; 8][..]),
            "smaller: kept"
        );
        a.replace(&[3; 32]);
        assert_ne!(a.ptr(), first, "larger: a new allocation");
        let b = FrameBuffer::new(&[4; 12]);
        assert_eq!(
            b.bytes.as_ptr(),
            first as *const u8,
            "the given-up one, from the pool"
        );
        let big = a.ptr();
        drop(a);
        let mut c = FrameBuffer::new(&[5; 20]);
        assert_eq!(
            (c.ptr(), c.len()),
            (big, 20),
            "a freed frame buffer's, from the pool"
        );
    }

    #[test]
    fn zeroed_buffers_come_from_the_pool_too_and_grow_through_it() {
        let mut empty = FrameBuffer::zeroed(0);
        assert_eq!(
            (empty.len(), empty.bytes.capacity()),
            (0, 0),
            "no allocation"
        );
        let given = FrameBuffer::new(&[9; 64]).bytes.as_ptr();
        // That one went to the pool when dropped: a zeroed buffer takes it,
        // zeroed.
        empty.grow_zeroed(40);
        assert_eq!(
            (empty.bytes.as_ptr(), empty.as_slice()),
            (given, &[0u8; 40][..])
        );
        empty.as_mut_slice().fill(7);
        empty.grow_zeroed(10);
        assert_eq!(empty.len(), 40, "a long enough buffer is left as it is");
        assert_eq!(empty.as_slice(), &[7u8; 40][..]);
        empty.grow_zeroed(100);
        assert_eq!(empty.as_slice(), &[0u8; 100][..]);
        let big = empty.bytes.as_ptr();
        let again = FrameBuffer::zeroed(50);
        assert_eq!(again.bytes.as_ptr(), given, "the smaller one, given up");
        drop(empty);
        assert_eq!(FrameBuffer::zeroed(90).bytes.as_ptr(), big);
    }
}
