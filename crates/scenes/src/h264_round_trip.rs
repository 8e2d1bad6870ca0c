//! [`H264Clip`]: a scene's clip through a real H.264 encoder and decoder
//! ([`SceneConfig::h264_kbps`](super::SceneConfig::h264_kbps)), Cisco's
//! OpenH264 built from its C++ source (crate `openh264`, feature
//! `source`): only with the `real-h264` feature, which the native tools and
//! the tests enable and the wasm module does not.
//!
//! An H.264 stream is a chain: each frame is coded against the ones before
//! it, and the rate control spreads the bitrate over the clip. So the clip
//! has one encoder, which sees the frames in order, once: a frame asked
//! for is encoded with every frame before it that was not yet (its bits
//! kept, a few kB a frame), and decoded by one decoder that goes forward
//! from the last frame it decoded, or from the first frame when a frame
//! before that is asked for. Asked for in order, as a tracker reads a
//! clip, every frame costs one encode and one decode; the memory is the
//! bitstream and two frames.
//!
//! The colours go to Y′CbCr by BT.601 in limited range (16–235, as a
//! webcam's and a video call's 4:2:0 are) and back, by this module's own
//! arithmetic, so that the result does not depend on the machine's SIMD.

use finger_mouse::Error;
use openh264::OpenH264API;
use openh264::Timestamp;
use openh264::decoder::{Decoder, DecoderConfig};
use openh264::encoder::{
    BitRate, Complexity, Encoder, EncoderConfig, FrameRate, RateControlMode, UsageType,
};
use openh264::formats::{YUVSlices, YUVSource};
use std::sync::{Mutex, PoisonError};

/// A clip's H.264 round trip at a bitrate, frame by frame.
#[derive(Debug)]
pub(super) struct H264Clip {
    kbps: u32,
    fps: f32,
    state: Mutex<State>,
}

impl Clone for H264Clip {
    /// The same codec settings, with nothing encoded yet.
    fn clone(&self) -> Self {
        H264Clip::new(self.kbps, self.fps)
    }
}

/// The codec's state over the clip.
#[derive(Default)]
struct State {
    encoder: Option<Encoder>,
    /// The coded bits of each frame encoded so far.
    bits: Vec<Vec<u8>>,
    decoder: Option<Decoder>,
    /// The next frame the decoder would decode.
    next: usize,
    /// The last picture decoded, RGBA, and its frame.
    last: Option<(usize, Vec<u8>)>,
    /// A raw frame (RGBA) and its I420 planes.
    raw: Vec<u8>,
    yuv: Vec<u8>,
}

impl std::fmt::Debug for State {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("State")
            .field("encoded", &self.bits.len())
            .field("next", &self.next)
            .finish_non_exhaustive()
    }
}

/// A codec failure, which well-formed frames never cause.
fn codec_error(what: &str, e: impl std::fmt::Display) -> Error {
    Error::Io(format!("H.264 round trip: {what}: {e}"))
}

impl H264Clip {
    /// The round trip at `kbps` kbit/s for a clip of `fps` frames a second.
    pub(super) fn new(kbps: u32, fps: f32) -> H264Clip {
        H264Clip {
            kbps,
            fps,
            state: Mutex::new(State::default()),
        }
    }

    /// The bytes of the first `frames` frames' bitstream, encoding them if
    /// need be with `raw` (as [`H264Clip::frame`]).
    ///
    /// # Errors
    ///
    /// As [`H264Clip::frame`].
    #[cfg(test)]
    pub(super) fn encoded_bytes(
        &self,
        frames: usize,
        size: (usize, usize),
        raw: impl FnMut(usize, &mut [u8]) -> Result<(), Error>,
    ) -> Result<usize, Error> {
        let mut s = self.state.lock().unwrap_or_else(PoisonError::into_inner);
        self.encode_to(&mut s, frames, size, raw)?;
        Ok(s.bits[..frames].iter().map(Vec::len).sum())
    }

    /// Encodes frames until the first `frames` are, each made by
    /// `raw(j, rgba)`.
    fn encode_to(
        &self,
        s: &mut State,
        frames: usize,
        (w, h): (usize, usize),
        mut raw: impl FnMut(usize, &mut [u8]) -> Result<(), Error>,
    ) -> Result<(), Error> {
        if s.bits.len() >= frames {
            return Ok(());
        }
        if s.encoder.is_none() {
            let config = EncoderConfig::new()
                .bitrate(BitRate::from_bps(self.kbps * 1000))
                .max_frame_rate(FrameRate::from_hz(self.fps))
                .rate_control_mode(RateControlMode::Bitrate)
                .usage_type(UsageType::CameraVideoRealTime)
                .complexity(Complexity::Medium)
                .skip_frames(false)
                .num_threads(1);
            let encoder = Encoder::with_api_config(OpenH264API::from_source(), config)
                .map_err(|e| codec_error("encoder", e))?;
            s.encoder = Some(encoder);
        }
        s.raw.resize(w * h * 4, 0);
        s.yuv.resize(w * h * 3 / 2, 0);
        while s.bits.len() < frames {
            let j = s.bits.len();
            raw(j, &mut s.raw)?;
            rgba_to_i420(&s.raw, &mut s.yuv, w, h);
            let (y, uv) = s.yuv.split_at(w * h);
            let (u, v) = uv.split_at(w * h / 4);
            let source = YUVSlices::new((y, u, v), (w, h), (w, w / 2, w / 2));
            let ms = (j as f64 * 1000.0 / self.fps as f64) as u64;
            let Some(encoder) = s.encoder.as_mut() else {
                return Err(codec_error("encoder", "missing"));
            };
            let bits = encoder
                .encode_at(&source, Timestamp::from_millis(ms))
                .map_err(|e| codec_error("encode", e))?
                .to_vec();
            s.bits.push(bits);
        }
        Ok(())
    }

    /// Writes frame `i` of the clip, after the round trip, into `rgba`
    /// (`w`×`h`, both even): encodes the frames up to it not yet encoded
    /// (each made by `raw(j, rgba)`, in order) and decodes forward to it.
    /// A frame the decoder gives no picture for shows the last picture (a
    /// video call's frozen frame).
    ///
    /// # Errors
    ///
    /// [`Error::Io`] if OpenH264 fails (it does not on frames of a checked
    /// scene), or any error of `raw`.
    pub(super) fn frame(
        &self,
        i: usize,
        rgba: &mut [u8],
        (w, h): (usize, usize),
        raw: impl FnMut(usize, &mut [u8]) -> Result<(), Error>,
    ) -> Result<(), Error> {
        let mut guard = self.state.lock().unwrap_or_else(PoisonError::into_inner);
        let s = &mut *guard;
        if let Some((j, pic)) = &s.last
            && *j == i
        {
            rgba.copy_from_slice(pic);
            return Ok(());
        }
        self.encode_to(s, i + 1, (w, h), raw)?;
        if i < s.next || s.decoder.is_none() {
            let decoder =
                Decoder::with_api_config(OpenH264API::from_source(), DecoderConfig::new())
                    .map_err(|e| codec_error("decoder", e))?;
            s.decoder = Some(decoder);
            s.next = 0;
            s.last = None;
        }
        while s.next <= i {
            let j = s.next;
            let Some(decoder) = s.decoder.as_mut() else {
                return Err(codec_error("decoder", "missing"));
            };
            let picture = decoder
                .decode(&s.bits[j])
                .map_err(|e| codec_error("decode", e))?;
            if let Some(yuv) = picture {
                let mut pic = s.last.take().map(|l| l.1).unwrap_or_default();
                pic.resize(w * h * 4, 255);
                i420_to_rgba(&yuv, &mut pic, w, h);
                s.last = Some((j, pic));
            } else if let Some(last) = &mut s.last {
                last.0 = j;
            }
            s.next += 1;
        }
        match &s.last {
            Some((_, pic)) => rgba.copy_from_slice(pic),
            None => return Err(codec_error("decode", format!("no picture up to frame {i}"))),
        }
        Ok(())
    }
}

/// BT.601 limited-range Y′ of an RGB colour, and Cb, Cr.
#[inline]
fn ycbcr(r: f32, g: f32, b: f32) -> (f32, f32, f32) {
    let y = 16.0 + (65.481 * r + 128.553 * g + 24.966 * b) / 255.0;
    let cb = 128.0 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255.0;
    let cr = 128.0 + (112.0 * r - 93.786 * g - 18.214 * b) / 255.0;
    (y, cb, cr)
}

/// Rounds and clamps to a byte.
#[inline]
fn byte(v: f32) -> u8 {
    (v + 0.5).clamp(0.0, 255.0) as u8
}

/// A `w`×`h` RGBA frame (both even) as I420 planes (Y, then U and V at
/// half size, each the mean of a 2×2 block's chroma).
fn rgba_to_i420(rgba: &[u8], yuv: &mut [u8], w: usize, h: usize) {
    let (yp, uv) = yuv.split_at_mut(w * h);
    let (up, vp) = uv.split_at_mut(w * h / 4);
    for by in 0..h / 2 {
        for bx in 0..w / 2 {
            let (mut cb, mut cr) = (0.0, 0.0);
            for (dy, dx) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                let (x, y) = (2 * bx + dx, 2 * by + dy);
                let p = &rgba[(y * w + x) * 4..];
                let (l, b, r) = ycbcr(p[0] as f32, p[1] as f32, p[2] as f32);
                yp[y * w + x] = byte(l);
                cb += b;
                cr += r;
            }
            up[by * (w / 2) + bx] = byte(0.25 * cb);
            vp[by * (w / 2) + bx] = byte(0.25 * cr);
        }
    }
}

/// A decoded I420 picture into a `w`×`h` RGBA frame (alpha 255), BT.601
/// limited range.
fn i420_to_rgba(yuv: &impl YUVSource, rgba: &mut [u8], w: usize, h: usize) {
    let (sy, su, sv) = yuv.strides();
    let (yp, up, vp) = (yuv.y(), yuv.u(), yuv.v());
    for y in 0..h {
        for x in 0..w {
            let l = 1.164_383_6 * (yp[y * sy + x] as f32 - 16.0);
            let cb = up[(y / 2) * su + x / 2] as f32 - 128.0;
            let cr = vp[(y / 2) * sv + x / 2] as f32 - 128.0;
            let px = &mut rgba[(y * w + x) * 4..(y * w + x) * 4 + 4];
            px[0] = byte(l + 1.596_026_8 * cr);
            px[1] = byte(l - 0.391_762_3 * cb - 0.812_967_6 * cr);
            px[2] = byte(l + 2.017_232_1 * cb);
            px[3] = 255;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_survive_the_colour_conversion() {
        let (w, h) = (4, 2);
        for (a, b) in [
            ([200u8, 28, 34], [30u8, 72, 190]),
            ([220, 220, 220], [12, 12, 12]),
        ] {
            // The left 2×2 block one colour, the right the other.
            let frame: Vec<u8> = (0..w * h)
                .flat_map(|i| {
                    let c = if i % w < 2 { a } else { b };
                    [c[0], c[1], c[2], 255]
                })
                .collect();
            let mut yuv = vec![0u8; w * h * 3 / 2];
            rgba_to_i420(&frame, &mut yuv, w, h);
            let (yp, uv) = yuv.split_at(w * h);
            let (up, vp) = uv.split_at(w * h / 4);
            let slices = YUVSlices::new((yp, up, vp), (w, h), (w, w / 2, w / 2));
            let mut back = vec![0u8; w * h * 4];
            i420_to_rgba(&slices, &mut back, w, h);
            for (x, y) in frame.iter().zip(&back) {
                assert!((*x as i32 - *y as i32).abs() <= 2, "{frame:?} {back:?}");
            }
        }
    }
}
