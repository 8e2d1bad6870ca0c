//! YUV4MPEG2 (`.y4m`) reading and writing, 8-bit 4:2:0 only.
//!
//! The writer makes clips for Chromium's fake webcam
//! (`--use-fake-device-for-media-stream --use-file-for-fake-video-capture=clip.y4m`;
//! the synthetic scenes' clips are written by the `finger-mouse-scenes`
//! crate through it); the reader feeds recorded or synthetic clips to the
//! CLI.
//!
//! Colour: BT.601, limited ("studio") range: Y from 16 to 235, Cb and Cr from
//! 16 to 240, which is what Chromium assumes for y4m input. Chroma is the
//! average of each 2×2 block of pixels, i.e. sited at the block's centre; the
//! writer therefore tags streams `C420jpeg` (the 4:2:0 variant with centred
//! chroma, and what ffmpeg writes for `yuv420p`), which Chromium's y4m parser
//! accepts. The reader accepts `C420`, `C420jpeg`, `C420mpeg2` and
//! `C420paldv` (and no `C` tag, which means 4:2:0) and upsamples chroma by
//! repeating each sample over its 2×2 block, whatever the siting.
//!
//! Neither side allocates per frame: plane buffers are sized on the first
//! frame and reused. The reader reads header and `FRAME` lines byte by byte,
//! so give it a buffered reader (`std::io::BufReader`) when reading a file.

use crate::error::Error;
use crate::frame::check_dimensions;
use std::io::{ErrorKind, Read, Write};

const MAGIC: &str = "YUV4MPEG2";
/// Longest header or frame-header line accepted, in bytes.
const MAX_LINE: usize = 4096;

#[inline]
fn to_u8(v: f32) -> u8 {
    (v + 0.5) as u8
}

/// RGB (0–255) to limited-range BT.601 Y.
#[inline]
fn luma(r: f32, g: f32, b: f32) -> f32 {
    16.0 + (65.481 * r + 128.553 * g + 24.966 * b) / 255.0
}

/// Writes RGBA frames as a YUV4MPEG2 4:2:0 stream.
///
/// ```
/// use finger_mouse::y4m::{Reader, Writer};
/// let mut out = Vec::new();
/// let mut w = Writer::new(&mut out, 4, 2, 30, 1).unwrap();
/// w.write_rgba(&[128u8; 4 * 2 * 4]).unwrap();
/// drop(w);
/// assert!(out.starts_with(b"YUV4MPEG2 W4 H2 F30:1 Ip A1:1 C420jpeg\nFRAME\n"));
/// let mut r = Reader::new(&out[..]).unwrap();
/// let mut rgba = [0u8; 32];
/// assert!(r.read_rgba_mut(&mut rgba).unwrap());
/// assert!(rgba.chunks(4).all(|p| p == [128, 128, 128, 255]));
/// assert!(!r.read_rgba_mut(&mut rgba).unwrap());
/// ```
#[derive(Debug)]
pub struct Writer<W: Write> {
    inner: W,
    width: u32,
    height: u32,
    planes: Vec<u8>,
    frames: u64,
}

impl<W: Write> Writer<W> {
    /// Writes the stream header for `width`×`height` frames at
    /// `fps_num / fps_den` frames per second. Width and height must be even
    /// (4:2:0 without odd edges) and within [`check_dimensions`].
    ///
    /// # Errors
    ///
    /// [`Error::Dimensions`] for a size out of range, [`Error::Y4m`] for an
    /// odd one, [`Error::InvalidParameter`] for a zero frame-rate term, and
    /// [`Error::Io`] when the header cannot be written.
    pub fn new(
        mut inner: W,
        width: u32,
        height: u32,
        fps_num: u32,
        fps_den: u32,
    ) -> Result<Writer<W>, Error> {
        check_dimensions(width, height)?;
        if !width.is_multiple_of(2) || !height.is_multiple_of(2) {
            return Err(Error::Y4m(format!(
                "frame size {width}×{height} is odd: 4:2:0 output needs an even width and height"
            )));
        }
        if fps_num == 0 || fps_den == 0 {
            return Err(Error::InvalidParameter {
                name: "fps",
                expected: "a ratio of two whole numbers above 0",
                value: format!("{fps_num}:{fps_den}"),
            });
        }
        writeln!(
            inner,
            "{MAGIC} W{width} H{height} F{fps_num}:{fps_den} Ip A1:1 C420jpeg"
        )?;
        Ok(Writer {
            inner,
            width,
            height,
            planes: Vec::new(),
            frames: 0,
        })
    }

    /// Converts one tightly packed RGBA frame (`width × height × 4` bytes,
    /// alpha ignored) and writes it.
    ///
    /// # Errors
    ///
    /// [`Error::BufferLength`] when `rgba` is not `width × height × 4` bytes,
    /// [`Error::Io`] when the frame cannot be written.
    pub fn write_rgba(&mut self, rgba: &[u8]) -> Result<(), Error> {
        let (w, h) = (self.width as usize, self.height as usize);
        if rgba.len() != w * h * 4 {
            return Err(Error::BufferLength {
                expected: w * h * 4,
                actual: rgba.len(),
            });
        }
        let (cw, ch) = (w / 2, h / 2);
        self.planes.resize(w * h + 2 * cw * ch, 0);
        let (y_plane, chroma) = self.planes.split_at_mut(w * h);
        let (u_plane, v_plane) = chroma.split_at_mut(cw * ch);
        for (yp, px) in y_plane.iter_mut().zip(rgba.chunks_exact(4)) {
            *yp = to_u8(luma(px[0] as f32, px[1] as f32, px[2] as f32));
        }
        for cy in 0..ch {
            for cx in 0..cw {
                let (mut r, mut g, mut b) = (0.0, 0.0, 0.0);
                for (dy, dx) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                    let i = ((2 * cy + dy) * w + 2 * cx + dx) * 4;
                    r += rgba[i] as f32;
                    g += rgba[i + 1] as f32;
                    b += rgba[i + 2] as f32;
                }
                let (r, g, b) = (r * 0.25, g * 0.25, b * 0.25);
                let k = cy * cw + cx;
                u_plane[k] = to_u8(128.0 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255.0);
                v_plane[k] = to_u8(128.0 + (112.0 * r - 93.786 * g - 18.214 * b) / 255.0);
            }
        }
        self.inner.write_all(b"FRAME\n")?;
        self.inner.write_all(&self.planes)?;
        self.frames += 1;
        Ok(())
    }

    /// Number of frames written so far.
    pub fn frames_written(&self) -> u64 {
        self.frames
    }

    /// Flushes the underlying writer.
    ///
    /// # Errors
    ///
    /// [`Error::Io`] when the underlying writer fails.
    pub fn flush(&mut self) -> Result<(), Error> {
        self.inner.flush()?;
        Ok(())
    }

    /// Flushes and returns the underlying writer.
    ///
    /// # Errors
    ///
    /// [`Error::Io`] when the underlying writer fails to flush.
    pub fn into_inner(mut self) -> Result<W, Error> {
        self.inner.flush()?;
        Ok(self.inner)
    }
}

/// Reads a YUV4MPEG2 4:2:0 stream as RGBA frames.
#[derive(Debug)]
pub struct Reader<R: Read> {
    inner: R,
    width: u32,
    height: u32,
    fps_num: u32,
    fps_den: u32,
    planes: Vec<u8>,
    line: Vec<u8>,
    frames: u64,
}

/// Reads bytes up to and excluding `\n` into `line`. Returns `Ok(false)` if
/// the stream ends before the first byte.
fn read_line<R: Read>(r: &mut R, line: &mut Vec<u8>, what: &str) -> Result<bool, Error> {
    line.clear();
    let mut byte = [0u8; 1];
    loop {
        match r.read(&mut byte) {
            Ok(0) if line.is_empty() => return Ok(false),
            Ok(0) => {
                return Err(Error::Y4m(format!(
                    "truncated {what}: the stream ends before its end of line"
                )));
            }
            Ok(_) if byte[0] == b'\n' => return Ok(true),
            Ok(_) => {
                if line.len() >= MAX_LINE {
                    return Err(Error::Y4m(format!(
                        "{what} is longer than {MAX_LINE} bytes without an end of line"
                    )));
                }
                line.push(byte[0]);
            }
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(e) => return Err(e.into()),
        }
    }
}

fn parse_u32(tag: char, s: &str) -> Result<u32, Error> {
    s.parse::<u32>().map_err(|_| {
        Error::Y4m(format!(
            "header tag {tag}{s} is malformed: expected a whole number after '{tag}'"
        ))
    })
}

fn parse_ratio(tag: char, s: &str) -> Result<(u32, u32), Error> {
    let bad = || {
        Error::Y4m(format!(
            "header tag {tag}{s} is malformed: expected {tag}<n>:<d> with whole numbers"
        ))
    };
    let (n, d) = s.split_once(':').ok_or_else(bad)?;
    Ok((n.parse().map_err(|_| bad())?, d.parse().map_err(|_| bad())?))
}

impl<R: Read> Reader<R> {
    /// Reads and checks the stream header.
    ///
    /// `W` and `H` are required; `F` defaults to 30:1 and must not have a
    /// zero term; `I`, `A` and `X` are read and ignored; `C` must be a 4:2:0
    /// variant (`420`, `420jpeg`, `420mpeg2`, `420paldv`) or absent.
    ///
    /// # Errors
    ///
    /// [`Error::Io`] when the stream cannot be read, and [`Error::Y4m`] for a
    /// header that is not a YUV4MPEG2 header as described above (naming the
    /// field).
    pub fn new(mut inner: R) -> Result<Reader<R>, Error> {
        let mut line = Vec::new();
        if !read_line(&mut inner, &mut line, "header")? {
            return Err(Error::Y4m(
                "empty stream: expected a header starting with YUV4MPEG2".to_string(),
            ));
        }
        let text = std::str::from_utf8(&line)
            .map_err(|_| Error::Y4m("header is not ASCII text".to_string()))?;
        let mut tokens = text.split(' ').filter(|t| !t.is_empty());
        if tokens.next() != Some(MAGIC) {
            return Err(Error::Y4m(
                "not a YUV4MPEG2 stream: it does not start with \"YUV4MPEG2 \"".to_string(),
            ));
        }
        let (mut width, mut height) = (None, None);
        let (mut fps_num, mut fps_den) = (30, 1);
        for t in tokens {
            let mut chars = t.chars();
            let Some(tag) = chars.next() else { continue };
            let value = chars.as_str();
            match tag {
                'W' => width = Some(parse_u32('W', value)?),
                'H' => height = Some(parse_u32('H', value)?),
                'F' => {
                    let (n, d) = parse_ratio('F', value)?;
                    if n == 0 || d == 0 {
                        return Err(Error::Y4m(format!(
                            "frame rate F{value} is not allowed: both terms must be above 0"
                        )));
                    }
                    (fps_num, fps_den) = (n, d);
                }
                'A' => {
                    parse_ratio('A', value)?;
                }
                'C' => match value {
                    "420" | "420jpeg" | "420mpeg2" | "420paldv" => {}
                    _ => {
                        return Err(Error::Y4m(format!(
                            "colour space C{value} is not supported: only 8-bit 4:2:0 \
                             (C420, C420jpeg, C420mpeg2, C420paldv); convert with e.g. \
                             ffmpeg -pix_fmt yuv420p"
                        )));
                    }
                },
                'I' | 'X' => {}
                _ => {
                    return Err(Error::Y4m(format!(
                        "unknown header tag '{t}': expected W, H, F, I, A, C or X"
                    )));
                }
            }
        }
        let width = width.ok_or_else(|| Error::Y4m("header has no width (W)".to_string()))?;
        let height = height.ok_or_else(|| Error::Y4m("header has no height (H)".to_string()))?;
        check_dimensions(width, height)?;
        Ok(Reader {
            inner,
            width,
            height,
            fps_num,
            fps_den,
            planes: Vec::new(),
            line,
            frames: 0,
        })
    }

    /// Frame width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Frame height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Frames per second (`F` numerator / denominator).
    pub fn fps(&self) -> f32 {
        (self.fps_num as f64 / self.fps_den as f64) as f32
    }

    /// The frame rate as written, `(numerator, denominator)`.
    pub fn fps_ratio(&self) -> (u32, u32) {
        (self.fps_num, self.fps_den)
    }

    /// Number of frames read so far.
    pub fn frames_read(&self) -> u64 {
        self.frames
    }

    /// Reads the next frame into `rgba` (tightly packed, `width × height × 4`
    /// bytes, alpha set to 255). Returns `Ok(false)` at a clean end of stream
    /// (no byte after the previous frame), an error on a malformed `FRAME`
    /// line or a partial frame.
    ///
    /// # Errors
    ///
    /// [`Error::BufferLength`] when `rgba` is not `width × height × 4` bytes,
    /// [`Error::Y4m`] for a malformed `FRAME` line or a frame cut short, and
    /// [`Error::Io`] for a read error.
    pub fn read_rgba_mut(&mut self, rgba: &mut [u8]) -> Result<bool, Error> {
        let (w, h) = (self.width as usize, self.height as usize);
        if rgba.len() != w * h * 4 {
            return Err(Error::BufferLength {
                expected: w * h * 4,
                actual: rgba.len(),
            });
        }
        let n = self.frames + 1;
        if !read_line(&mut self.inner, &mut self.line, "frame header")? {
            return Ok(false);
        }
        let l = &self.line;
        if !(l.starts_with(b"FRAME") && (l.len() == 5 || l[5] == b' ')) {
            let shown = String::from_utf8_lossy(&l[..l.len().min(20)]).into_owned();
            return Err(Error::Y4m(format!(
                "frame {n} does not start with \"FRAME\": found \"{shown}\""
            )));
        }
        let (cw, ch) = (w.div_ceil(2), h.div_ceil(2));
        let size = w * h + 2 * cw * ch;
        self.planes.resize(size, 0);
        let mut got = 0;
        while got < size {
            match self.inner.read(&mut self.planes[got..]) {
                Ok(0) => {
                    return Err(Error::Y4m(format!(
                        "truncated frame {n}: got {got} of {size} bytes"
                    )));
                }
                Ok(k) => got += k,
                Err(e) if e.kind() == ErrorKind::Interrupted => {}
                Err(e) => return Err(e.into()),
            }
        }
        let (y_plane, chroma) = self.planes.split_at(w * h);
        let (u_plane, v_plane) = chroma.split_at(cw * ch);
        for y in 0..h {
            let yrow = &y_plane[y * w..(y + 1) * w];
            let crow = (y / 2) * cw;
            let out = &mut rgba[y * w * 4..(y + 1) * w * 4];
            for (x, px) in out.chunks_exact_mut(4).enumerate() {
                let yy = 1.164_383 * (yrow[x] as f32 - 16.0);
                let u = u_plane[crow + x / 2] as f32 - 128.0;
                let v = v_plane[crow + x / 2] as f32 - 128.0;
                px[0] = to_u8((yy + 1.596_027 * v).clamp(0.0, 255.0));
                px[1] = to_u8((yy - 0.391_762 * u - 0.812_968 * v).clamp(0.0, 255.0));
                px[2] = to_u8((yy + 2.017_232 * u).clamp(0.0, 255.0));
                px[3] = 255;
            }
        }
        self.frames = n;
        Ok(true)
    }
}

/// The frame rate as a reduced ratio of whole numbers (to 1/1000 fps), as
/// [`Writer::new`] takes it: `30` is 30/1, `29.97` is 30000/1001.
pub fn fps_ratio(fps: f32) -> (u32, u32) {
    let rounded = fps.round();
    if (fps - rounded).abs() < 1e-3 && rounded >= 1.0 {
        return (rounded as u32, 1);
    }
    if (fps * 1001.0 / 1000.0 - (fps * 1001.0 / 1000.0).round()).abs() < 1e-2 {
        // NTSC-style rates such as 29.97 = 30000/1001.
        return (((fps * 1001.0).round()) as u32, 1001);
    }
    let num = (fps * 1000.0).round().max(1.0) as u32;
    let (mut a, mut b) = (num, 1000u32);
    while b != 0 {
        (a, b) = (b, a % b);
    }
    (num / a, 1000 / a)
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;
    use rand::rngs::Xoshiro256PlusPlus;
    use rand::{Rng, RngExt, SeedableRng};

    fn encode(rgba: &[u8], w: u32, h: u32, frames: usize) -> Vec<u8> {
        let mut out = Vec::new();
        let mut wr = Writer::new(&mut out, w, h, 30, 1).unwrap();
        for _ in 0..frames {
            wr.write_rgba(rgba).unwrap();
        }
        assert_eq!(wr.frames_written(), frames as u64);
        wr.into_inner().unwrap();
        out
    }

    fn decode(bytes: &[u8]) -> (Reader<&[u8]>, Vec<u8>) {
        let r = Reader::new(bytes).unwrap();
        let n = r.width() as usize * r.height() as usize * 4;
        (r, vec![0u8; n])
    }

    #[test]
    fn header_round_trip() {
        let mut out = Vec::new();
        Writer::new(&mut out, 352, 240, 30000, 1001).unwrap();
        assert_eq!(out, b"YUV4MPEG2 W352 H240 F30000:1001 Ip A1:1 C420jpeg\n");
        let r = Reader::new(&out[..]).unwrap();
        assert_eq!((r.width(), r.height()), (352, 240));
        assert_eq!(r.fps_ratio(), (30000, 1001));
        assert!((r.fps() - 29.97).abs() < 1e-2);
        // Other tag orders, extra spaces, X tags and no C are fine.
        let r = Reader::new(&b"YUV4MPEG2 H6  W8 XYSCSS=420JPEG Ib A0:0\n"[..]).unwrap();
        assert_eq!((r.width(), r.height(), r.fps()), (8, 6, 30.0));
        for c in ["C420", "C420mpeg2", "C420paldv"] {
            let h = format!("YUV4MPEG2 W2 H2 F25:1 {c}\n");
            assert!(Reader::new(h.as_bytes()).is_ok(), "{c}");
        }
    }

    #[test]
    fn greys_have_exact_luma_and_round_trip() {
        let (w, h) = (4u32, 2u32);
        for v in 0..=255u8 {
            let rgba: Vec<u8> = [v, v, v, 255].repeat((w * h) as usize);
            let bytes = encode(&rgba, w, h, 1);
            let head = bytes.iter().position(|&b| b == b'\n').unwrap() + 1 + 6;
            let expect = (16.0 + 219.0 * v as f64 / 255.0).round() as u8;
            assert!(bytes[head..head + 8].iter().all(|&y| y == expect), "{v}");
            assert!(bytes[head + 8..].iter().all(|&c| c == 128), "{v}");
            let (mut r, mut back) = decode(&bytes);
            assert!(r.read_rgba_mut(&mut back).unwrap());
            for p in back.chunks(4) {
                assert!((p[0] as i32 - v as i32).abs() <= 1 && p[0] == p[1] && p[1] == p[2]);
                assert_eq!(p[3], 255);
            }
        }
    }

    #[test]
    fn colour_blocks_and_gradients_round_trip() {
        let (w, h) = (64u32, 32u32);
        let mut rgba = vec![0u8; (w * h * 4) as usize];
        // Left half: 8×8 flat blocks of assorted colours; right half: smooth
        // gradients.
        let colours = [
            [200, 28, 34],
            [214, 158, 126],
            [226, 216, 198],
            [20, 200, 60],
            [30, 40, 220],
            [250, 250, 10],
            [0, 0, 0],
            [255, 255, 255],
        ];
        for y in 0..h as usize {
            for x in 0..w as usize {
                let i = (y * w as usize + x) * 4;
                let c = if x < 32 {
                    colours[((y / 8) * 4 + x / 8) % colours.len()]
                } else {
                    [
                        (60 + 4 * (x - 32)) as u8,
                        (40 + 5 * y) as u8,
                        (200 - 3 * (x - 32) - y) as u8,
                    ]
                };
                rgba[i..i + 3].copy_from_slice(&c);
                rgba[i + 3] = 255;
            }
        }
        let bytes = encode(&rgba, w, h, 2);
        let (mut r, mut back) = decode(&bytes);
        for _ in 0..2 {
            assert!(r.read_rgba_mut(&mut back).unwrap());
            for (i, (a, b)) in rgba.iter().zip(&back).enumerate() {
                let x = (i / 4) % w as usize;
                let tol = if x < 32 { 3 } else { 8 };
                assert!((*a as i32 - *b as i32).abs() <= tol, "byte {i}: {a} vs {b}");
            }
        }
        assert!(!r.read_rgba_mut(&mut back).unwrap());
        assert_eq!(r.frames_read(), 2);
    }

    #[test]
    fn malformed_streams_are_errors() {
        let y4m = |e: Result<Reader<&[u8]>, Error>| matches!(e, Err(Error::Y4m(_)));
        assert!(y4m(Reader::new(&b""[..])));
        assert!(
            y4m(Reader::new(&b"YUV4MPEG2 W4 H4"[..])),
            "truncated header"
        );
        assert!(y4m(Reader::new(&b"YUV4MPEG W4 H4\n"[..])), "bad magic");
        assert!(y4m(Reader::new(&b"RIFF W4 H4\n"[..])));
        assert!(y4m(Reader::new(&b"YUV4MPEG2 H4\n"[..])), "no width");
        assert!(y4m(Reader::new(&b"YUV4MPEG2 W4\n"[..])), "no height");
        assert!(y4m(Reader::new(&b"YUV4MPEG2 W4 H4 C444\n"[..])), "C444");
        assert!(y4m(Reader::new(&b"YUV4MPEG2 W4 H4 Cmono\n"[..])));
        assert!(y4m(Reader::new(&b"YUV4MPEG2 W4 H4 C420p10\n"[..])));
        assert!(y4m(Reader::new(&b"YUV4MPEG2 W4 H4 F30:0\n"[..])));
        assert!(y4m(Reader::new(&b"YUV4MPEG2 W-4 H4\n"[..])));
        assert!(y4m(Reader::new(&b"YUV4MPEG2 W4 H4 Q1\n"[..])));
        assert!(matches!(
            Reader::new(&b"YUV4MPEG2 W0 H4\n"[..]),
            Err(Error::Dimensions { .. })
        ));
        assert!(matches!(
            Reader::new(&b"YUV4MPEG2 W100000 H4\n"[..]),
            Err(Error::Dimensions { .. })
        ));
        let long = [b"YUV4MPEG2 W4 H4 X".as_slice(), &[b'a'; 5000]].concat();
        assert!(y4m(Reader::new(&long[..])));

        // Truncated and malformed frames.
        let bytes = encode(&[90u8; 4 * 4 * 4], 4, 4, 2);
        let mut buf = [0u8; 64];
        let mut r = Reader::new(&bytes[..bytes.len() - 3]).unwrap();
        assert!(r.read_rgba_mut(&mut buf).unwrap());
        let e = r.read_rgba_mut(&mut buf).unwrap_err();
        assert!(e.to_string().contains("truncated frame 2"), "{e}");
        let head = bytes.iter().position(|&b| b == b'\n').unwrap() + 1;
        let mut bad = bytes.clone();
        bad[head + 2] = b'X';
        let mut r = Reader::new(&bad[..]).unwrap();
        assert!(matches!(r.read_rgba_mut(&mut buf), Err(Error::Y4m(_))));
        let mut r = Reader::new(&bytes[..head + 3]).unwrap();
        assert!(matches!(r.read_rgba_mut(&mut buf), Err(Error::Y4m(_))));
        let mut r = Reader::new(&bytes[..]).unwrap();
        assert!(matches!(
            r.read_rgba_mut(&mut [0u8; 10]),
            Err(Error::BufferLength { .. })
        ));
        // Frame parameters after FRAME are allowed.
        let mut with_params = bytes[..head].to_vec();
        with_params.extend_from_slice(b"FRAME Ixyz\n");
        with_params.extend_from_slice(&bytes[head + 6..]);
        let mut r = Reader::new(&with_params[..]).unwrap();
        assert!(r.read_rgba_mut(&mut buf).unwrap());
    }

    #[test]
    fn writer_rejects_bad_sizes() {
        let mut out = Vec::new();
        assert!(matches!(
            Writer::new(&mut out, 5, 4, 30, 1),
            Err(Error::Y4m(_))
        ));
        assert!(Writer::new(&mut out, 4, 3, 30, 1).is_err());
        assert!(Writer::new(&mut out, 0, 4, 30, 1).is_err());
        assert!(Writer::new(&mut out, 4, 4, 0, 1).is_err());
        let mut w = Writer::new(&mut out, 4, 4, 30, 1).unwrap();
        assert!(matches!(
            w.write_rgba(&[0u8; 63]),
            Err(Error::BufferLength { .. })
        ));
    }

    #[test]
    fn odd_sizes_can_be_read() {
        // 3×3: chroma planes are 2×2.
        let mut s = b"YUV4MPEG2 W3 H3 F30:1\nFRAME\n".to_vec();
        s.extend_from_slice(&[126u8; 9]);
        s.extend_from_slice(&[128u8; 8]);
        let (mut r, mut buf) = decode(&s);
        assert!(r.read_rgba_mut(&mut buf).unwrap());
        assert!(buf.chunks(4).all(|p| p == [128, 128, 128, 255]));
    }

    #[test]
    fn random_bytes_never_panic() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(2011);
        let valid = encode(&[77u8; 8 * 6 * 4], 8, 6, 2);
        let mut buf = Vec::new();
        for case in 0..4000 {
            let bytes: Vec<u8> = match case % 4 {
                // Pure noise, sometimes with the magic in front.
                0 | 1 => {
                    let n = rng.random_range(0..200);
                    let mut v: Vec<u8> = (0..n).map(|_| rng.random::<u8>()).collect();
                    if case % 4 == 1 {
                        v.splice(0..0, b"YUV4MPEG2 ".iter().copied());
                    }
                    v
                }
                // Random header tokens.
                2 => {
                    let toks = [
                        "W8", "H6", "W3", "H1", "F30:1", "F0:1", "C420", "C444", "Ip", "A1:1", "W",
                        "H", "F", "X=1", "W99999", "FRAME", "\n", " ", ":",
                    ];
                    let mut s = "YUV4MPEG2".to_string();
                    for _ in 0..rng.random_range(0..8) {
                        s.push(' ');
                        s.push_str(toks[rng.random_range(0..toks.len())]);
                    }
                    s.push('\n');
                    let mut v = s.into_bytes();
                    let extra = rng.random_range(0..120);
                    v.extend((0..extra).map(|_| rng.random::<u8>()));
                    v
                }
                // A valid stream with random bytes flipped or cut.
                _ => {
                    let mut v = valid.clone();
                    for _ in 0..rng.random_range(1..4) {
                        let i = rng.random_range(0..v.len());
                        v[i] = rng.random::<u8>();
                    }
                    let cut = rng.random_range(0..=v.len());
                    v.truncate(cut);
                    v
                }
            };
            if let Ok(mut r) = Reader::new(&bytes[..]) {
                buf.resize(r.width() as usize * r.height() as usize * 4, 0);
                while let Ok(true) = r.read_rgba_mut(&mut buf) {}
            }
        }
        let _ = rng.next_u64();
    }

    #[test]
    fn fps_ratios() {
        assert_eq!(fps_ratio(30.0), (30, 1));
        assert_eq!(fps_ratio(29.97), (30000, 1001));
        assert_eq!(fps_ratio(12.5), (25, 2));
    }
}
