//! Finding the marker without a hand-drawn box: automatic initialisation
//! (the largest compact region of marker colour in the frame) and
//! click-to-initialise (the marker region around a clicked pixel).
//!
//! The thesis has the user draw the first window by hand, 1–2 px wider than
//! the tape (ch. 4.1). These functions return such a window, so that the
//! page can start tracking from a frame alone or from one click.

use crate::error::{Error, check_range, check_unit};
use crate::frame::{Frame, Rect};
use crate::tracking::color::rgb_to_hsv;

/// What counts as the marker's colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerColor {
    /// Hue of the marker, 0–1 (red: 0).
    pub hue: f32,
    /// Largest hue difference accepted, 0–0.5 (default 0.05).
    pub hue_tolerance: f32,
    /// Least saturation accepted, 0–1 (default 0.55: skin, whose hue is
    /// near red, stays below it).
    pub min_saturation: f32,
    /// Least value (brightness) accepted, 0–1 (default 0.25).
    pub min_value: f32,
}

impl Default for MarkerColor {
    /// [`MarkerColor::RED`].
    fn default() -> Self {
        MarkerColor::RED
    }
}

impl MarkerColor {
    /// The red tape of the index fingertip (the default).
    pub const RED: MarkerColor = MarkerColor {
        hue: 0.0,
        hue_tolerance: 0.05,
        min_saturation: 0.55,
        min_value: 0.25,
    };

    /// Blue tape (the thumb's default): hue 0.62 ± 0.06, saturation at
    /// least 0.5 (the desk and the skin are far below), value at least 0.2.
    pub const BLUE: MarkerColor = MarkerColor {
        hue: 0.62,
        hue_tolerance: 0.06,
        min_saturation: 0.5,
        min_value: 0.2,
    };

    /// Green tape: hue 0.36 ± 0.07, saturation at least 0.45, value at
    /// least 0.2.
    pub const GREEN: MarkerColor = MarkerColor {
        hue: 0.36,
        hue_tolerance: 0.07,
        min_saturation: 0.45,
        min_value: 0.2,
    };

    /// The names [`MarkerColor::parse`] takes besides `R,G,B`.
    pub const NAMES: &'static [&'static str] = &["red", "blue", "green"];

    /// The marker colour around an RGB colour: its hue ± 0.05, at least
    /// 60 % of its saturation and half its value (the tape's shading and
    /// noise), with the saturation floor at least 0.35 (the skin's and
    /// the desk's stay below it for a saturated tape).
    ///
    /// ```
    /// use finger_mouse::tracking::MarkerColor;
    /// let c = MarkerColor::from_rgb(30, 72, 190);
    /// assert!((c.hue - 0.625).abs() < 0.01);
    /// assert!(c.matches(30, 72, 190) && !c.matches(214, 158, 126));
    /// ```
    pub fn from_rgb(r: u8, g: u8, b: u8) -> MarkerColor {
        let (h, s, v) = rgb_to_hsv(r, g, b);
        MarkerColor {
            hue: h.clamp(0.0, 1.0),
            hue_tolerance: 0.05,
            min_saturation: (0.6 * s).max(0.35).min(s),
            min_value: 0.5 * v,
        }
    }

    /// `red`, `blue`, `green` (the presets) or `R,G,B` (three numbers
    /// 0–255, [`MarkerColor::from_rgb`]).
    ///
    /// ```
    /// use finger_mouse::tracking::MarkerColor;
    /// assert_eq!(MarkerColor::parse("blue").unwrap(), MarkerColor::BLUE);
    /// assert_eq!(MarkerColor::parse("40,150,60").unwrap(), MarkerColor::from_rgb(40, 150, 60));
    /// assert!(MarkerColor::parse("purple").is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// [`Error::UnknownName`] for anything else.
    pub fn parse(text: &str) -> Result<MarkerColor, Error> {
        match text {
            "red" => return Ok(MarkerColor::RED),
            "blue" => return Ok(MarkerColor::BLUE),
            "green" => return Ok(MarkerColor::GREEN),
            _ => {}
        }
        let mut parts = text.split(',').map(|p| p.trim().parse::<u8>());
        match (parts.next(), parts.next(), parts.next(), parts.next()) {
            (Some(Ok(r)), Some(Ok(g)), Some(Ok(b)), None) => Ok(MarkerColor::from_rgb(r, g, b)),
            _ => Err(Error::UnknownName {
                kind: "marker colour (or R,G,B)",
                name: text.to_string(),
                known: MarkerColor::NAMES,
            }),
        }
    }

    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first field out of range:
    /// `hue`, `minSaturation` or `minValue` outside 0–1, or
    /// `hueTolerance` outside 0–0.5.
    pub fn validate(&self) -> Result<(), Error> {
        check_unit("hue", self.hue)?;
        check_range(
            "hueTolerance",
            self.hue_tolerance,
            0.0,
            0.5,
            "a number from 0 to 0.5",
        )?;
        check_unit("minSaturation", self.min_saturation)?;
        check_unit("minValue", self.min_value)?;
        Ok(())
    }

    /// Whether an RGB colour is the marker's.
    #[inline]
    pub fn matches(&self, r: u8, g: u8, b: u8) -> bool {
        let (h, s, v) = rgb_to_hsv(r, g, b);
        self.matches_hsv(h, s, v)
    }

    /// Whether a colour given as hue, saturation and value
    /// ([`rgb_to_hsv`]) is the marker's.
    #[inline]
    pub fn matches_hsv(&self, h: f32, s: f32, v: f32) -> bool {
        let d = (h - self.hue).abs();
        let d = d.min(1.0 - d);
        d <= self.hue_tolerance && s >= self.min_saturation && v >= self.min_value
    }
}

/// Smallest marker region accepted, in pixels of the full frame.
pub const MIN_MARKER_AREA: u32 = 16;

/// Pixels of margin around the marker region in the returned window (the
/// thesis's "1–2 pixels wider than the fingertip").
pub const MARGIN: u32 = 1;

/// Reusable buffers for [`MarkerFinder`]: sized for one frame size, so that
/// searching again allocates nothing.
#[derive(Debug, Clone)]
pub struct MarkerFinder {
    color: MarkerColor,
    step: u32,
    cols: u32,
    rows: u32,
    mask: Vec<bool>,
    labels: Vec<u32>,
    queue: Vec<u32>,
}

/// A region of marker colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerRegion {
    /// The window to track: the region's bounding box plus [`MARGIN`].
    pub window: Rect,
    /// Pixels of marker colour in the region (full-frame pixels).
    pub area: u32,
    /// Area over bounding-box area, 0–1: 1 for a filled rectangle.
    pub fill: f32,
    /// Whether skin-coloured pixels touch the region: a marker on a finger
    /// does, a red object on the desk does not.
    pub on_skin: bool,
}

/// Whether an RGB colour looks like skin: an orange hue (0.04–0.13, which
/// leaves out the pinkish blend at the edge of a red object, hue < 0.035),
/// moderately saturated (0.25–0.65: a beige desk is less), not dark. A broad
/// rule: it only has to tell a taped finger from a red object on a desk.
#[inline]
pub fn is_skin(r: u8, g: u8, b: u8) -> bool {
    let (h, s, v) = rgb_to_hsv(r, g, b);
    (0.04..=0.13).contains(&h) && (0.25..=0.65).contains(&s) && v >= 0.15
}

impl MarkerFinder {
    /// A finder for `width × height` frames. Frames larger than 400 px on a
    /// side are sampled every second pixel (every fourth above 1000).
    ///
    /// # Errors
    ///
    /// [`Error::Dimensions`] for a frame size out of range, and
    /// [`MarkerColor::validate`]'s.
    pub fn new(width: u32, height: u32, color: MarkerColor) -> Result<Self, Error> {
        crate::frame::check_dimensions(width, height)?;
        color.validate()?;
        let side = width.max(height);
        let step = if side > 1000 {
            4
        } else if side > 400 {
            2
        } else {
            1
        };
        let cols = width.div_ceil(step);
        let rows = height.div_ceil(step);
        let n = (cols * rows) as usize;
        Ok(MarkerFinder {
            color,
            step,
            cols,
            rows,
            mask: vec![false; n],
            labels: vec![0; n],
            queue: Vec::with_capacity(n),
        })
    }

    /// The largest compact region of marker colour that skin touches, or
    /// failing that the largest compact one: at least [`MIN_MARKER_AREA`]
    /// pixels, filling at least 35 % of its bounding box, no more than 4 : 1
    /// in aspect, and no larger than a quarter of the frame. `None` when
    /// there is none.
    ///
    /// ```
    /// use finger_mouse::tracking::marker_finder::{MarkerColor, MarkerFinder};
    /// use finger_mouse::{Frame, Rect};
    /// let (w, h) = (80u32, 60u32);
    /// let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
    /// for y in 20..36 {
    ///     for x in 30..46 {
    ///         let i = ((y * w + x) * 4) as usize;
    ///         px[i..i + 3].copy_from_slice(&[200, 25, 35]);
    ///     }
    /// }
    /// let mut finder = MarkerFinder::new(w, h, MarkerColor::default()).unwrap();
    /// let found = finder.find(&Frame::new(&px, w, h).unwrap()).unwrap().unwrap();
    /// assert_eq!(found.window, Rect::new(29, 19, 18, 18));
    /// ```
    ///
    /// # Errors
    ///
    /// [`Error::FrameSizeChanged`] when `frame` is not of the size the
    /// finder was made for.
    pub fn find(&mut self, frame: &Frame) -> Result<Option<MarkerRegion>, Error> {
        self.fill_mask(frame)?;
        self.labels.fill(0);
        let mut best: Option<MarkerRegion> = None;
        let mut label = 0u32;
        for start in 0..self.mask.len() {
            if !self.mask[start] || self.labels[start] != 0 {
                continue;
            }
            label += 1;
            if let Some(region) = self.grow(start as u32, label, frame) {
                if !self.is_compact(&region, frame) {
                    continue;
                }
                let better =
                    best.is_none_or(|b| (region.on_skin, region.area) > (b.on_skin, b.area));
                if better {
                    best = Some(region);
                }
            }
        }
        Ok(best)
    }

    /// Every region of marker colour of at least [`MIN_MARKER_AREA`]
    /// pixels, compact or not, into `out` (cleared first; its capacity is
    /// kept, so that a caller that keeps `out` allocates nothing once it
    /// has grown). [`MarkerFinder::mask`] holds the frame's marker pixels
    /// afterwards.
    ///
    /// # Errors
    ///
    /// As [`MarkerFinder::find`].
    pub fn regions(&mut self, frame: &Frame, out: &mut Vec<MarkerRegion>) -> Result<(), Error> {
        out.clear();
        self.fill_mask(frame)?;
        self.labels.fill(0);
        let mut label = 0u32;
        for start in 0..self.mask.len() {
            if !self.mask[start] || self.labels[start] != 0 {
                continue;
            }
            label += 1;
            if let Some(region) = self.grow(start as u32, label, frame) {
                out.push(region);
            }
        }
        Ok(())
    }

    /// Which cells of the finder's grid (`cols × rows`, a cell every
    /// [`MarkerFinder::step`] pixels, row by row) were of marker colour in
    /// the frame last searched.
    pub fn mask(&self) -> &[bool] {
        &self.mask
    }

    /// The grid's columns and rows.
    pub fn grid(&self) -> (u32, u32) {
        (self.cols, self.rows)
    }

    /// Pixels between the grid's cells: 1, 2 or 4 ([`MarkerFinder::new`]).
    pub fn step(&self) -> u32 {
        self.step
    }

    /// The marker's colour.
    pub fn color(&self) -> MarkerColor {
        self.color
    }

    /// The tape's colour as learnt from a window drawn round it, when it is
    /// not the finder's colour: the mean RGB of the window's most common
    /// saturated hue (saturation at least 0.35, value at least 0.2, skin
    /// left out; the hue in 24 bins, the peak and its neighbours), which
    /// must cover at least a fifth of the window. `None` when the window
    /// holds too little of one colour, or when that colour is already the
    /// finder's ([`MarkerColor::matches`]). Its `R,G,B` is what
    /// [`MarkerColor::parse`] takes, for a finder of the learnt colour.
    ///
    /// ```
    /// use finger_mouse::tracking::marker_finder::{MarkerColor, MarkerFinder};
    /// use finger_mouse::{Frame, Rect};
    /// let (w, h) = (40u32, 30u32);
    /// let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
    /// for y in 10..20 {
    ///     for x in 10..20 {
    ///         let i = ((y * w + x) * 4) as usize;
    ///         px[i..i + 3].copy_from_slice(&[230, 200, 20]); // yellow tape
    ///     }
    /// }
    /// let f = Frame::new(&px, w, h).unwrap();
    /// let red = MarkerFinder::new(w, h, MarkerColor::RED).unwrap();
    /// assert_eq!(red.learnt_color(&f, &Rect::new(9, 9, 12, 12)), Some([230, 200, 20]));
    /// let yellow = MarkerFinder::new(w, h, MarkerColor::from_rgb(230, 200, 20)).unwrap();
    /// assert_eq!(yellow.learnt_color(&f, &Rect::new(9, 9, 12, 12)), None);
    /// ```
    pub fn learnt_color(&self, frame: &Frame, window: &Rect) -> Option<[u8; 3]> {
        const BINS: usize = 24;
        let area = window.intersection(&frame.bounds());
        let total = area.width * area.height;
        if total == 0 {
            return None;
        }
        let bin_of = |r: u8, g: u8, b: u8| {
            let (h, s, v) = rgb_to_hsv(r, g, b);
            (s >= 0.35 && v >= 0.2 && !is_skin(r, g, b))
                .then(|| ((h * BINS as f32) as usize).min(BINS - 1))
        };
        let pixels = || {
            (area.y..area.y + area.height as i32).flat_map(move |y| {
                (area.x..area.x + area.width as i32).map(move |x| frame.pixel(x as u32, y as u32))
            })
        };
        let mut counts = [0u32; BINS];
        for p in pixels() {
            if let Some(b) = bin_of(p[0], p[1], p[2]) {
                counts[b] += 1;
            }
        }
        let near = |b: usize, peak: usize| {
            let d = b.abs_diff(peak);
            d.min(BINS - d) <= 1
        };
        let peak = (0..BINS).max_by_key(|&b| counts[b])?;
        let (mut sum, mut n) = ([0u64; 3], 0u64);
        for p in pixels() {
            if bin_of(p[0], p[1], p[2]).is_some_and(|b| near(b, peak)) {
                for k in 0..3 {
                    sum[k] += p[k] as u64;
                }
                n += 1;
            }
        }
        if n * 5 < total as u64 {
            return None;
        }
        let rgb = sum.map(|c| ((c + n / 2) / n) as u8);
        (!self.color.matches(rgb[0], rgb[1], rgb[2])).then_some(rgb)
    }

    /// The marker region that holds the pixel `(x, y)`, or the nearest such
    /// region within 12 px of it (a click that falls just off the tape).
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] when `x` or `y` is not finite, and
    /// [`Error::FrameSizeChanged`] when `frame` is not of the size the
    /// finder was made for.
    pub fn find_at(
        &mut self,
        frame: &Frame,
        x: f32,
        y: f32,
    ) -> Result<Option<MarkerRegion>, Error> {
        if !(x.is_finite() && y.is_finite()) {
            return Err(Error::InvalidParameter {
                name: "point",
                expected: "finite pixel coordinates",
                value: crate::error::point_text(x, y),
            });
        }
        self.fill_mask(frame)?;
        self.labels.fill(0);
        let (gx, gy) = (
            (x.max(0.0) as u32 / self.step).min(self.cols - 1) as i64,
            (y.max(0.0) as u32 / self.step).min(self.rows - 1) as i64,
        );
        let reach = (12 / self.step).max(1) as i64;
        let mut nearest: Option<(i64, u32)> = None;
        for dy in -reach..=reach {
            for dx in -reach..=reach {
                let (cx, cy) = (gx + dx, gy + dy);
                if cx < 0 || cy < 0 || cx >= self.cols as i64 || cy >= self.rows as i64 {
                    continue;
                }
                let i = (cy * self.cols as i64 + cx) as u32;
                let d = dx * dx + dy * dy;
                if self.mask[i as usize] && nearest.is_none_or(|(bd, _)| d < bd) {
                    nearest = Some((d, i));
                }
            }
        }
        Ok(nearest.and_then(|(_, i)| self.grow(i, 1, frame)))
    }

    fn fill_mask(&mut self, frame: &Frame) -> Result<(), Error> {
        if frame.width().div_ceil(self.step) != self.cols
            || frame.height().div_ceil(self.step) != self.rows
        {
            return Err(Error::FrameSizeChanged {
                expected: (self.cols * self.step, self.rows * self.step),
                actual: (frame.width(), frame.height()),
            });
        }
        for gy in 0..self.rows {
            let row = frame.row(gy * self.step);
            for gx in 0..self.cols {
                let p = &row[(gx * self.step * 4) as usize..];
                self.mask[(gy * self.cols + gx) as usize] = self.color.matches(p[0], p[1], p[2]);
            }
        }
        Ok(())
    }

    /// Flood fill (4-connected) from `start`, labelling with `label`.
    fn grow(&mut self, start: u32, label: u32, frame: &Frame) -> Option<MarkerRegion> {
        let (cols, rows) = (self.cols, self.rows);
        self.queue.clear();
        self.queue.push(start);
        self.labels[start as usize] = label;
        let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0u32, 0u32);
        let mut count = 0u32;
        let mut head = 0;
        while head < self.queue.len() {
            let i = self.queue[head];
            head += 1;
            count += 1;
            let (x, y) = (i % cols, i / cols);
            x0 = x0.min(x);
            y0 = y0.min(y);
            x1 = x1.max(x);
            y1 = y1.max(y);
            let visit = |j: u32, labels: &mut Vec<u32>, queue: &mut Vec<u32>| {
                if self.mask[j as usize] && labels[j as usize] == 0 {
                    labels[j as usize] = label;
                    queue.push(j);
                }
            };
            if x > 0 {
                visit(i - 1, &mut self.labels, &mut self.queue);
            }
            if x + 1 < cols {
                visit(i + 1, &mut self.labels, &mut self.queue);
            }
            if y > 0 {
                visit(i - cols, &mut self.labels, &mut self.queue);
            }
            if y + 1 < rows {
                visit(i + cols, &mut self.labels, &mut self.queue);
            }
        }
        let s = self.step;
        let area = count * s * s;
        if area < MIN_MARKER_AREA {
            return None;
        }
        let bx0 = (x0 * s).saturating_sub(MARGIN);
        let by0 = (y0 * s).saturating_sub(MARGIN);
        let bx1 = ((x1 + 1) * s - 1 + MARGIN).min(frame.width() - 1);
        let by1 = ((y1 + 1) * s - 1 + MARGIN).min(frame.height() - 1);
        let (bw, bh) = (x1 - x0 + 1, y1 - y0 + 1);
        let window = Rect::new(bx0 as i32, by0 as i32, bx1 - bx0 + 1, by1 - by0 + 1);
        Some(MarkerRegion {
            window,
            area,
            fill: count as f32 / (bw * bh) as f32,
            on_skin: touches_skin(frame, &window),
        })
    }

    /// Whether a region is compact enough to be the tape, as
    /// [`MarkerFinder::find`] asks: filling at least 35 % of its box, no
    /// more than 4 : 1, no larger than a quarter of the frame.
    pub fn is_compact(&self, r: &MarkerRegion, frame: &Frame) -> bool {
        let (w, h) = (r.window.width as f32, r.window.height as f32);
        let aspect = w.max(h) / w.min(h).max(1.0);
        let quarter = frame.width() as u64 * frame.height() as u64 / 4;
        r.fill >= 0.35 && aspect <= 4.0 && (r.area as u64) <= quarter
    }
}

/// Whether at least a tenth of the pixels on a ring 3 px outside `window`
/// are skin (of those inside the frame's readable bounds).
pub fn touches_skin(frame: &Frame, window: &Rect) -> bool {
    let (mut skin, mut all) = (0u32, 0u32);
    skin_ring(window, |x, y| {
        if frame.readable(x, y) {
            let p = frame.pixel(x as u32, y as u32);
            all += 1;
            skin += is_skin(p[0], p[1], p[2]) as u32;
        }
    });
    all > 0 && skin * 10 >= all
}

/// Calls `look` with each pixel (x, y) of the ring 3 px outside `window`
/// that [`touches_skin`] looks at, once each, wherever it lies.
pub(crate) fn skin_ring(window: &Rect, mut look: impl FnMut(i32, i32)) {
    let (x0, y0) = (window.x - 3, window.y - 3);
    let (x1, y1) = (
        window.x + window.width as i32 + 2,
        window.y + window.height as i32 + 2,
    );
    for x in x0..=x1 {
        look(x, y0);
        look(x, y1);
    }
    for y in y0 + 1..y1 {
        look(x0, y);
        look(x1, y);
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    #[test]
    fn nothing_red_means_none_and_bad_input_is_an_error() {
        let (w, h) = (50u32, 40u32);
        let px: Vec<u8> = (0..w * h).flat_map(|_| [200, 200, 200, 255]).collect();
        let f = Frame::new(&px, w, h).unwrap();
        let mut finder = MarkerFinder::new(w, h, MarkerColor::default()).unwrap();
        assert_eq!(finder.find(&f).unwrap(), None);
        assert_eq!(finder.find_at(&f, 10.0, 10.0).unwrap(), None);
        assert!(finder.find_at(&f, f32::NAN, 1.0).is_err());
        let small: Vec<u8> = vec![0; 4 * 10 * 10];
        assert!(finder.find(&Frame::new(&small, 10, 10).unwrap()).is_err());
        let bad = MarkerColor {
            hue_tolerance: 2.0,
            ..MarkerColor::default()
        };
        assert!(MarkerFinder::new(w, h, bad).is_err());
        assert!(MarkerFinder::new(0, h, MarkerColor::default()).is_err());
    }

    #[test]
    fn a_red_strip_is_not_compact() {
        let (w, h) = (120u32, 60u32);
        let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
        let mut paint = |x0: u32, y0: u32, x1: u32, y1: u32| {
            for y in y0..y1 {
                for x in x0..x1 {
                    let i = ((y * w + x) * 4) as usize;
                    px[i..i + 3].copy_from_slice(&[200, 25, 35]);
                }
            }
        };
        paint(0, 2, 120, 6); // a long thin strip, larger in area
        paint(50, 30, 62, 42); // the tape
        let mut finder = MarkerFinder::new(w, h, MarkerColor::default()).unwrap();
        let found = finder
            .find(&Frame::new(&px, w, h).unwrap())
            .unwrap()
            .unwrap();
        assert_eq!(found.window, Rect::new(49, 29, 14, 14));
        assert!(!found.on_skin);
    }
}
