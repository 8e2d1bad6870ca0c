//! A real baseline JPEG round trip of a frame ([`JpegCodec::Real`]), by the
//! pure-Rust `jpeg-encoder` and `jpeg-decoder`: only with the `real-jpeg`
//! feature, which the native tools and the tests enable and the wasm module
//! does not.
//!
//! The encoded bytes go to a buffer that the scene keeps, so it grows once;
//! but both codecs allocate their own working memory on every call
//! (component and coefficient buffers, the decoded image), so a frame with
//! this codec allocates, unlike every other part of
//! [`Scene::render_mut`](super::Scene::render_mut).
//!
//! [`JpegCodec::Real`]: super::JpegCodec::Real

use finger_mouse::Error;
use jpeg_encoder::{ChromaSubsamplingMethod, ColorType, Encoder, SamplingFactor};
use std::sync::{Mutex, PoisonError};

/// Encodes a frame as a baseline JPEG (4:2:0 or 4:2:2, chroma
/// box-averaged as libjpeg does) and decodes it back.
#[derive(Debug)]
pub(super) struct JpegRoundTrip {
    quality: u8,
    /// 4:2:2 rather than 4:2:0.
    s422: bool,
    /// The last frame's JPEG file, kept to reuse its memory.
    encoded: Mutex<Vec<u8>>,
}

impl Clone for JpegRoundTrip {
    /// The same codec with a buffer of its own.
    fn clone(&self) -> Self {
        JpegRoundTrip::with_chroma(self.quality, self.s422)
    }
}

/// A codec failure, which well-formed frames never cause.
fn codec_error(what: &str, e: impl std::fmt::Display) -> Error {
    Error::Io(format!("JPEG round trip: {what}: {e}"))
}

impl JpegRoundTrip {
    /// The round trip at `quality` (1 to 100), 4:2:0.
    #[cfg(test)]
    pub(super) fn new(quality: u8) -> JpegRoundTrip {
        JpegRoundTrip::with_chroma(quality, false)
    }

    /// The round trip at `quality` (1 to 100), 4:2:2 if `s422`, else 4:2:0.
    pub(super) fn with_chroma(quality: u8, s422: bool) -> JpegRoundTrip {
        JpegRoundTrip {
            quality,
            s422,
            encoded: Mutex::new(Vec::new()),
        }
    }

    /// Replaces the tightly packed `w`×`h` RGBA frame by its JPEG round
    /// trip; alpha is left as it is.
    ///
    /// # Errors
    ///
    /// [`Error::Io`] if a codec fails, or the decoded image is not
    /// `w`×`h` RGB (neither happens for a frame of a checked scene).
    pub(super) fn apply(&self, rgba: &mut [u8], w: usize, h: usize) -> Result<(), Error> {
        let mut bytes = self.encoded.lock().unwrap_or_else(PoisonError::into_inner);
        bytes.clear();
        let (wu, hu) = match (u16::try_from(w), u16::try_from(h)) {
            (Ok(a), Ok(b)) => (a, b),
            _ => return Err(codec_error("size", format!("{w}×{h}"))),
        };
        let mut encoder = Encoder::new(&mut *bytes, self.quality);
        encoder.set_sampling_factor(if self.s422 {
            SamplingFactor::R_4_2_2
        } else {
            SamplingFactor::R_4_2_0
        });
        encoder.set_chroma_subsampling_method(ChromaSubsamplingMethod::Average);
        encoder
            .encode(rgba, wu, hu, ColorType::Rgba)
            .map_err(|e| codec_error("encode", e))?;
        let mut decoder = jpeg_decoder::Decoder::new(&bytes[..]);
        let rgb = decoder.decode().map_err(|e| codec_error("decode", e))?;
        if rgb.len() != w * h * 3 {
            return Err(codec_error(
                "decode",
                format!("{} bytes for a {w}×{h} RGB image", rgb.len()),
            ));
        }
        for (px, c) in rgba.chunks_exact_mut(4).zip(rgb.chunks_exact(3)) {
            px[..3].copy_from_slice(c);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A smooth gradient with a red square and some fine texture.
    fn test_frame(w: usize, h: usize) -> Vec<u8> {
        let mut rgba = vec![255u8; w * h * 4];
        for y in 0..h {
            for x in 0..w {
                let i = (y * w + x) * 4;
                let red = (20..36).contains(&x) && (10..26).contains(&y);
                let grain = ((x * 7 + y * 13) % 5) as u8;
                rgba[i] = if red {
                    200
                } else {
                    150 + (x % 64) as u8 + grain
                };
                rgba[i + 1] = if red { 28 } else { 140 + (y % 64) as u8 };
                rgba[i + 2] = if red { 34 } else { 120 + grain * 3 };
            }
        }
        rgba
    }

    #[test]
    fn round_trip_changes_pixels_keeps_size_and_colour() {
        let (w, h) = (61, 45); // not a multiple of 16: partial macroblocks
        let orig = test_frame(w, h);
        let mut rgba = orig.clone();
        JpegRoundTrip::new(40).apply(&mut rgba, w, h).unwrap();
        assert_eq!(rgba.len(), orig.len());
        assert!(rgba.chunks_exact(4).all(|p| p[3] == 255));
        let diff: Vec<i32> = rgba
            .iter()
            .zip(&orig)
            .map(|(&a, &b)| (a as i32 - b as i32).abs())
            .collect();
        let changed = diff.iter().filter(|&&d| d > 0).count();
        assert!(
            changed * 3 > diff.len(),
            "{changed} of {} changed",
            diff.len()
        );
        let mean = diff.iter().sum::<i32>() as f32 / diff.len() as f32;
        assert!(mean > 0.5 && mean < 12.0, "mean change {mean}");
        // The red square stays red in its middle.
        let i = (18 * w + 28) * 4;
        assert!(rgba[i] > 150 && rgba[i + 1] < 80, "{:?}", &rgba[i..i + 3]);
        // Lower quality loses more; the same frame always comes out the same.
        let mut hq = orig.clone();
        let codec = JpegRoundTrip::new(95);
        codec.apply(&mut hq, w, h).unwrap();
        let err = |a: &[u8]| {
            a.iter()
                .zip(&orig)
                .map(|(&x, &y)| (x as i32 - y as i32).abs())
                .sum::<i32>()
        };
        assert!(err(&hq) < err(&rgba));
        let mut again = orig.clone();
        codec.clone().apply(&mut again, w, h).unwrap();
        assert_eq!(again, hq);
    }
}
