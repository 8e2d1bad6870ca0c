//! A frame's index written into its pixels, so that a test can tell which
//! frame of a clip a camera delivered, and score the tip the page reported
//! for it against that frame's exact truth (a fake camera exposes no frame
//! index, and drops or repeats frames; the page's demo goes through a
//! canvas stream and a `<video>`, which lag it by a frame or two). The
//! command line's `synth --stamp` writes it into a clip; the scenes
//! module's `renderInto(i, rgba, true)` into a demo frame.
//!
//! The stamp is a row of [`BLOCKS`] square blocks along the top-left edge of
//! the frame, each `width / 80` px on a side (8 px at 640×480, so that it
//! survives 4:2:0 chroma and scaling to another resolution): a white block,
//! a black one (which tell a stamped frame from another), then the index's
//! [`BITS`] bits, least significant first, white for 1. Black and white are
//! nothing like the marker's red, so the tracker ignores them.
//! `tests/e2e/helpers.mjs` reads it in the page the same way as [`read`].

/// Bits of the index: clips up to 1024 frames (the index wraps beyond).
pub const BITS: u32 = 10;
/// Blocks in the stamp: the two sync blocks and the bits.
pub const BLOCKS: u32 = BITS + 2;

/// The side of a block, px, in a frame `width` wide.
pub fn block_side(width: u32) -> u32 {
    (width / 80).max(2)
}

/// Whether block `b` of the stamp of `index` is white.
fn white(b: u32, index: u32) -> bool {
    match b {
        0 => true,
        1 => false,
        _ => (index >> (b - 2)) & 1 == 1,
    }
}

/// Writes the stamp of `index` into `rgba`, a tightly packed `width ×
/// height` RGBA frame. A frame too small for it (narrower than the blocks or
/// less than a block high) is left as it is.
pub fn stamp_mut(rgba: &mut [u8], width: u32, height: u32, index: u32) {
    let side = block_side(width);
    if side * BLOCKS > width || side > height || rgba.len() < (width * height * 4) as usize {
        return;
    }
    for y in 0..side {
        for b in 0..BLOCKS {
            let v = if white(b, index) { 255 } else { 0 };
            for x in b * side..(b + 1) * side {
                let i = ((y * width + x) * 4) as usize;
                rgba[i..i + 3].fill(v);
            }
        }
    }
}

/// The index stamped into `rgba` (`width × height` RGBA), read at the
/// middle of each block; `None` when the sync blocks are not white then
/// black (a frame with no stamp).
pub fn read(rgba: &[u8], width: u32, height: u32) -> Option<u32> {
    let side = block_side(width);
    if side * BLOCKS > width || side > height || rgba.len() < (width * height * 4) as usize {
        return None;
    }
    let bright = |b: u32| {
        let (x, y) = (b * side + side / 2, side / 2);
        let i = ((y * width + x) * 4) as usize;
        let luma = (rgba[i] as u32 + rgba[i + 1] as u32 + rgba[i + 2] as u32) / 3;
        luma > 128
    };
    if !bright(0) || bright(1) {
        return None;
    }
    Some((2..BLOCKS).fold(0, |n, b| n | (u32::from(bright(b)) << (b - 2))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_index_reads_back_at_every_size() {
        for (w, h) in [(320u32, 240u32), (352, 240), (640, 480), (1280, 720)] {
            let mut px = vec![128u8; (w * h * 4) as usize];
            assert_eq!(read(&px, w, h), None, "no stamp");
            for index in [0, 1, 2, 511, 517, 1023] {
                stamp_mut(&mut px, w, h, index);
                assert_eq!(read(&px, w, h), Some(index), "{w}×{h}");
            }
            stamp_mut(&mut px, w, h, 1024 + 7);
            assert_eq!(read(&px, w, h), Some(7), "wraps at 1024");
        }
    }

    #[test]
    fn a_frame_too_small_is_left_alone() {
        let mut px = vec![7u8; 20 * 2 * 4];
        stamp_mut(&mut px, 20, 2, 5);
        assert!(px.iter().all(|&v| v == 7));
        assert_eq!(read(&px, 20, 2), None);
    }
}
