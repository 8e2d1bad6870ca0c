//! The start a person can trust (issue 26, item 4): before a tracker is
//! started by itself (`init=auto`), what the view holds of the tape's
//! colour, and whether it is safe to start on it.
//!
//! The thesis starts from a window the user draws (ch. 4.1), and the marker
//! finder's rule ("the largest compact region of marker colour that skin
//! touches", [`MarkerFinder::find`]) describes lipstick lips, a red mug and
//! a red shirt as well as it describes the tape. So [`Calibration::see`]
//! looks at every region of the marker's colour in a frame, the tape's
//! halves joined ([`Group`]), and gives a [`Verdict`]:
//!
//! - one region of the colour, and it moved like a hand (at least its own
//!   size from where it was first seen): [`Verdict::Clear`] on the first
//!   frame it then moves slowly on ([`SETTLED`]), start there;
//!   one that has not moved yet: [`Verdict::Waiting`] (lips stay where they
//!   are, the head's sway is a few px; a finger raised to the camera
//!   moves. Nothing still tells them apart on the tune side's facing
//!   scenes: the shape (lips 1.0–5.6 times as wide as tall, the tape
//!   0.3–2.8), the share of skin round them, and skin on all four sides
//!   (the tape 0–4 sides, lips 1–4) all overlap);
//! - more than one (lips, a mug beside the tape) or one that is not
//!   tape-shaped: [`Verdict::LookAlikes`];
//! - one larger than any tape can be ([`TOO_CLOSE_SHARE`] of the frame: a
//!   shirt): [`Verdict::TooClose`], with the marker colour that the view
//!   holds least of;
//! - nothing of the colour: [`Verdict::NoMarker`].
//!
//! After a look-alike, or a lone region that stays still for
//! [`STILL_FRAMES`], the calibration *asks*; once it has seen a look-alike
//! (since [`Calibration::reset`]) only the circle starts, not a lone region
//! that moves later (in the tune side's dim H.264 clips a speckle of the
//! hair, alone for a moment, jumped its own size): it places a [`Circle`] where
//! the view holds least of the colour ([`Calibration::circle`]) and waits
//! for the tape to fill it steadily for [`HOLD_FRAMES`] frames:
//! [`Verdict::Held`], with the window of the tape inside the circle, from
//! which the tracker learns its reference (the thesis's hand-drawn window,
//! drawn by holding still instead).
//!
//! The mask of what the finder takes for the tape, on a coarse grid, is
//! written into a caller's buffer ([`Calibration::write_mask`]), for a live
//! overlay on the preview. Nothing here allocates per frame once its lists
//! have grown to the view's number of regions.

use crate::error::Error;
use crate::frame::{Frame, Rect};
use crate::tracking::color::rgb_to_hsv;
use crate::tracking::marker_finder::{MarkerColor, MarkerFinder, MarkerRegion};

/// Least area of a region that is looked at, in full-frame pixels (4 ×
/// [`MIN_MARKER_AREA`](crate::tracking::marker_finder::MIN_MARKER_AREA)):
/// below it the speckle of dark skin and of a noisy room (16–60 px in the
/// tune side's `dark` and `dim-h264` facing scenes).
pub const MIN_GROUP_AREA: u32 = 64;

/// A group is a look-alike only when its area is at least this share of
/// the largest group's: smaller ones can never win the finder's
/// "largest region" and fill too little of a tracker's window to hold it
/// (the tune side's `backlit` lips, 130–180 px beside a tape of 600–900).
pub const LOOK_ALIKE_SHARE: f32 = 0.25;

/// A group larger than this share of the frame is more than any tape can
/// be (a tape is 0.2–0.4 % of the frame at each of the split's sizes): a
/// shirt or a wall of the tape's colour, which a tape in front of it cannot
/// be told from.
pub const TOO_CLOSE_SHARE: f32 = 0.02;

/// Frames a lone region may stay without moving before the calibration
/// asks for the circle (a second at 30 fps).
pub const STILL_FRAMES: u32 = 30;

/// Once a lone region has moved, it is started on the first frame it moves
/// less than this share of its size since the frame before (not on a
/// smear).
pub const SETTLED: f32 = 0.5;

/// Frames the tape has to fill the circle, steadily, before it is learnt
/// (a third of a second at 30 fps).
pub const HOLD_FRAMES: u32 = 10;

/// Least share of the circle's disc that the tape's colour must fill.
pub const HOLD_FILL: f32 = 0.4;

/// The circle's radius as a share of the frame's shorter side: a tape's
/// half width at the split's sizes (16, 32, 48 px at 240, 480, 720 rows).
pub const CIRCLE_RADIUS: f32 = 0.0375;

/// Pixels the boxes of two regions may lie apart and still be one group
/// (the tape's two halves either side of its shading).
const JOIN_GAP: i32 = 2;

/// Where the circle may go, as shares of the frame (x, y), best first:
/// beside the head at the height of a raised hand, then higher, then lower.
const CIRCLE_PLACES: [(f32, f32); 6] = [
    (0.78, 0.4),
    (0.22, 0.4),
    (0.85, 0.22),
    (0.15, 0.22),
    (0.78, 0.62),
    (0.22, 0.62),
];

/// Columns of the mask [`Calibration::write_mask`] writes, at most.
pub const MASK_COLUMNS: u32 = 160;

/// A marker colour a person can buy: the presets of [`MarkerColor`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TapeColor {
    /// [`MarkerColor::RED`].
    Red,
    /// [`MarkerColor::BLUE`].
    Blue,
    /// [`MarkerColor::GREEN`].
    Green,
}

impl TapeColor {
    /// Every preset.
    pub const ALL: [TapeColor; 3] = [TapeColor::Red, TapeColor::Blue, TapeColor::Green];

    /// Its colour range.
    pub fn marker(self) -> MarkerColor {
        match self {
            TapeColor::Red => MarkerColor::RED,
            TapeColor::Blue => MarkerColor::BLUE,
            TapeColor::Green => MarkerColor::GREEN,
        }
    }

    /// `red`, `blue` or `green`, as [`MarkerColor::parse`] takes it.
    pub fn name(self) -> &'static str {
        match self {
            TapeColor::Red => "red",
            TapeColor::Blue => "blue",
            TapeColor::Green => "green",
        }
    }

    /// The preset whose hue is nearest to `color`'s.
    fn nearest(color: &MarkerColor) -> TapeColor {
        let distance = |t: TapeColor| {
            let d = (t.marker().hue - color.hue).abs();
            d.min(1.0 - d)
        };
        let mut best = TapeColor::Red;
        for t in TapeColor::ALL {
            if distance(t) < distance(best) {
                best = t;
            }
        }
        best
    }
}

/// A third of the frame across and down, where a region lies: `column` 0
/// (left in the picture, unmirrored), 1, 2; `row` 0 (top), 1, 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Place {
    /// 0, 1 or 2, from the picture's left.
    pub column: u8,
    /// 0, 1 or 2, from the top.
    pub row: u8,
}

impl Place {
    /// The third of a `width × height` frame that holds `(x, y)`.
    pub fn of(x: f32, y: f32, width: u32, height: u32) -> Place {
        let third = |v: f32, side: u32| ((3.0 * v / side as f32).max(0.0) as u8).min(2);
        Place {
            column: third(x, width),
            row: third(y, height),
        }
    }
}

/// The circle the person is asked to hold the tape in, in frame pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre, column.
    pub x: f32,
    /// Centre, row.
    pub y: f32,
    /// Radius.
    pub radius: f32,
}

/// Regions of the marker's colour taken together: the tape's halves, or a
/// shirt's patches, whose boxes touch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Group {
    /// The box round every region of the group (with the finder's margin).
    pub window: Rect,
    /// Pixels of marker colour in it (full-frame pixels).
    pub area: u32,
    /// Whether skin touches any of its regions.
    pub on_skin: bool,
}

impl Group {
    fn of(r: &MarkerRegion) -> Group {
        Group {
            window: r.window,
            area: r.area,
            on_skin: r.on_skin,
        }
    }

    fn touches(&self, r: &Rect) -> bool {
        let w = &self.window;
        let grow = |a: &Rect| {
            Rect::new(
                a.x - JOIN_GAP,
                a.y - JOIN_GAP,
                a.width + 2 * JOIN_GAP as u32,
                a.height + 2 * JOIN_GAP as u32,
            )
        };
        grow(w).intersection(r).width > 0 && grow(w).intersection(r).height > 0
    }

    fn join(&mut self, r: &MarkerRegion) {
        let w = &self.window;
        let x0 = w.x.min(r.window.x);
        let y0 = w.y.min(r.window.y);
        let x1 = (w.x + w.width as i32).max(r.window.x + r.window.width as i32);
        let y1 = (w.y + w.height as i32).max(r.window.y + r.window.height as i32);
        self.window = Rect::new(x0, y0, (x1 - x0) as u32, (y1 - y0) as u32);
        self.area += r.area;
        self.on_skin |= r.on_skin;
    }

    fn center(&self) -> (f32, f32) {
        self.window.center()
    }

    /// As a finder's region, for [`MarkerFinder::is_compact`].
    fn region(&self, step: u32) -> MarkerRegion {
        // The box's area in grid cells, as the finder's fill counts them.
        let cells = |side: u32| (side / step).max(1);
        let fill = self.area as f32
            / (step * step * cells(self.window.width) * cells(self.window.height)) as f32;
        MarkerRegion {
            window: self.window,
            area: self.area,
            fill: fill.min(1.0),
            on_skin: self.on_skin,
        }
    }
}

/// What a frame says about starting on the marker's colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    /// Nothing of the marker's colour in view.
    NoMarker,
    /// One tape-shaped region of the colour, not yet seen moving: it may be
    /// lips; wait.
    Waiting {
        /// Its window.
        window: Rect,
    },
    /// One tape-shaped region, which moved: start the tracker on `window`.
    Clear {
        /// The window to track.
        window: Rect,
    },
    /// More than one region of the colour could be the tape (or the one
    /// is not tape-shaped): the circle is asked for.
    LookAlikes {
        /// How many.
        count: u32,
        /// Where the largest that is not in the circle lies.
        place: Place,
    },
    /// Something in view of the marker's colour is larger than any tape:
    /// the tape in front of it cannot be told from it. The circle is asked
    /// for all the same.
    TooClose {
        /// Where it lies.
        place: Place,
        /// The preset the view holds least of (never the marker's own).
        suggest: TapeColor,
        /// The other preset, when the view holds next to none of it either.
        also: Option<TapeColor>,
    },
    /// The tape filled the circle for [`HOLD_FRAMES`]: start the tracker
    /// on `window` (the tape inside the circle).
    Held {
        /// The window to track.
        window: Rect,
    },
}

/// A lone region followed over frames, to see it move.
#[derive(Debug, Clone, Copy)]
struct Lone {
    first: (f32, f32),
    last: (f32, f32),
    frames: u32,
    moved: bool,
}

/// The calibration of one frame size and marker colour (see the module
/// docs): reusable buffers, and what it has seen over the frames since
/// [`Calibration::reset`].
#[derive(Debug, Clone)]
pub struct Calibration {
    finder: MarkerFinder,
    width: u32,
    height: u32,
    regions: Vec<MarkerRegion>,
    groups: Vec<Group>,
    lone: Option<Lone>,
    /// Whether a look-alike (or a group too large for a tape) was seen
    /// since the last reset: then only the circle starts.
    look_alikes: bool,
    circle: Option<Circle>,
    held: u32,
    last_hold: Option<(f32, f32)>,
}

impl Calibration {
    /// A calibration for `width × height` frames and the marker `color`.
    ///
    /// # Errors
    ///
    /// As [`MarkerFinder::new`].
    pub fn new(width: u32, height: u32, color: MarkerColor) -> Result<Self, Error> {
        Ok(Calibration {
            finder: MarkerFinder::new(width, height, color)?,
            width,
            height,
            regions: Vec::new(),
            groups: Vec::new(),
            lone: None,
            look_alikes: false,
            circle: None,
            held: 0,
            last_hold: None,
        })
    }

    /// Forgets what it has seen: no circle, no lone region followed.
    pub fn reset(&mut self) {
        self.lone = None;
        self.look_alikes = false;
        self.circle = None;
        self.held = 0;
        self.last_hold = None;
    }

    /// The circle the tape is asked to be held in, once asked for.
    pub fn circle(&self) -> Option<Circle> {
        self.circle
    }

    /// The groups of the marker's colour in the frame last seen (those of
    /// at least [`MIN_GROUP_AREA`]), the largest first, the rest in no
    /// order.
    pub fn groups(&self) -> &[Group] {
        &self.groups
    }

    /// Looks at one frame (see the module docs).
    ///
    /// # Errors
    ///
    /// [`Error::FrameSizeChanged`] when `frame` is not of the size the
    /// calibration was made for.
    pub fn see(&mut self, frame: &Frame) -> Result<Verdict, Error> {
        self.finder.regions(frame, &mut self.regions)?;
        self.group();
        if let Some(window) = self.hold() {
            return Ok(Verdict::Held { window });
        }
        let frame_area = self.width as f32 * self.height as f32;
        let largest = self.groups.first().copied();
        let Some(largest) = largest else {
            self.lone = None;
            return Ok(Verdict::NoMarker);
        };
        if largest.area as f32 >= TOO_CLOSE_SHARE * frame_area {
            self.look_alikes = true;
            self.ask();
            let (x, y) = largest.center();
            let (suggest, also) = self.suggestion(frame);
            return Ok(Verdict::TooClose {
                place: Place::of(x, y, self.width, self.height),
                suggest,
                also,
            });
        }
        let step = self.finder.step();
        let compact = self.finder.is_compact(&largest.region(step), frame);
        if self.groups.len() > 1 || !compact || !largest.on_skin {
            self.look_alikes = true;
            self.ask();
            let (x, y) = self.outside_circle().center();
            return Ok(Verdict::LookAlikes {
                count: self.groups.len() as u32,
                place: Place::of(x, y, self.width, self.height),
            });
        }
        let (x, y) = largest.center();
        let reach = largest.window.width.max(largest.window.height) as f32;
        let lone = match self.lone {
            // The same region if it is within twice its size of where it
            // was last.
            Some(l) if libm::hypotf(x - l.last.0, y - l.last.1) <= 2.0 * reach => l,
            _ => Lone {
                first: (x, y),
                last: (x, y),
                frames: 0,
                moved: false,
            },
        };
        let moved = lone.moved || libm::hypotf(x - lone.first.0, y - lone.first.1) >= reach;
        let step = libm::hypotf(x - lone.last.0, y - lone.last.1);
        self.lone = Some(Lone {
            last: (x, y),
            frames: lone.frames + 1,
            moved,
            ..lone
        });
        // Started once it has moved, on a frame it moves slowly on: a
        // window round a smear would teach the tracker the smear.
        if moved && step <= SETTLED * reach && !self.look_alikes {
            return Ok(Verdict::Clear {
                window: largest.window,
            });
        }
        if lone.frames + 1 >= STILL_FRAMES {
            self.ask();
        }
        Ok(Verdict::Waiting {
            window: largest.window,
        })
    }

    /// The regions of at least [`MIN_GROUP_AREA`] joined where their boxes
    /// touch, those of at least [`LOOK_ALIKE_SHARE`] of the largest kept,
    /// largest first.
    fn group(&mut self) {
        self.groups.clear();
        for r in self.regions.iter().filter(|r| r.area >= MIN_GROUP_AREA) {
            match self.groups.iter_mut().find(|g| g.touches(&r.window)) {
                Some(g) => g.join(r),
                None => self.groups.push(Group::of(r)),
            }
        }
        // A join can bring two groups together: join until none touch.
        let mut i = 0;
        while i < self.groups.len() {
            let mut j = i + 1;
            while j < self.groups.len() {
                if self.groups[i].touches(&self.groups[j].window) {
                    let g = self.groups.swap_remove(j);
                    let r = g.region(1);
                    self.groups[i].join(&r);
                    j = i + 1;
                } else {
                    j += 1;
                }
            }
            i += 1;
        }
        // The largest first (no sort: a stable sort's code was 4 KB of the
        // wasm module).
        let largest = (0..self.groups.len()).max_by_key(|&i| self.groups[i].area);
        if let Some(i) = largest {
            self.groups.swap(0, i);
        }
        if let Some(largest) = self.groups.first().map(|g| g.area) {
            self.groups
                .retain(|g| g.area as f32 >= LOOK_ALIKE_SHARE * largest as f32);
        }
    }

    /// Places the circle, once: where the view holds least of the
    /// marker's colour round it.
    fn ask(&mut self) {
        if self.circle.is_some() {
            return;
        }
        let radius = (CIRCLE_RADIUS * self.width.min(self.height) as f32).max(4.0);
        let (cols, rows) = self.finder.grid();
        let step = self.finder.step() as f32;
        let mask = self.finder.mask();
        let mut best: Option<(u32, Circle)> = None;
        for (fx, fy) in CIRCLE_PLACES {
            let c = Circle {
                x: fx * self.width as f32,
                y: fy * self.height as f32,
                radius,
            };
            // The marker's colour within three radii of the centre.
            let reach = 3.0 * radius;
            let (gx0, gx1) = (
                ((c.x - reach) / step).max(0.0) as u32,
                (((c.x + reach) / step) as u32).min(cols - 1),
            );
            let (gy0, gy1) = (
                ((c.y - reach) / step).max(0.0) as u32,
                (((c.y + reach) / step) as u32).min(rows - 1),
            );
            let mut count = 0u32;
            for gy in gy0..=gy1 {
                for gx in gx0..=gx1 {
                    count += mask[(gy * cols + gx) as usize] as u32;
                }
            }
            if best.is_none_or(|(b, _)| count < b) {
                best = Some((count, c));
            }
        }
        self.circle = best.map(|(_, c)| c);
        self.held = 0;
        self.last_hold = None;
    }

    /// The largest group whose centre is not in the circle (the largest
    /// when there is no circle, or when all are in it).
    fn outside_circle(&self) -> Group {
        let inside = |g: &Group| {
            self.circle.is_some_and(|c| {
                let (x, y) = g.center();
                libm::hypotf(x - c.x, y - c.y) <= c.radius
            })
        };
        *self
            .groups
            .iter()
            .filter(|g| !inside(g))
            .max_by_key(|g| g.area)
            .unwrap_or(&self.groups[0])
    }

    /// While the circle is asked for: whether the tape has filled it
    /// steadily for [`HOLD_FRAMES`], and then the window of the tape in it.
    fn hold(&mut self) -> Option<Rect> {
        let c = self.circle?;
        let (cols, rows) = self.finder.grid();
        let step = self.finder.step() as f32;
        let mask = self.finder.mask();
        // The disc's cells, and the colour's in the square of 1.5 radii
        // round it (a tape a little larger than the circle).
        let reach = 1.5 * c.radius;
        let gx0 = ((c.x - reach) / step).max(0.0) as u32;
        let gx1 = (((c.x + reach) / step) as u32).min(cols - 1);
        let gy0 = ((c.y - reach) / step).max(0.0) as u32;
        let gy1 = (((c.y + reach) / step) as u32).min(rows - 1);
        let (mut disc, mut filled) = (0u32, 0u32);
        let (mut sx, mut sy, mut n) = (0.0f32, 0.0f32, 0u32);
        let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0u32, 0u32);
        for gy in gy0..=gy1 {
            for gx in gx0..=gx1 {
                let (px, py) = (gx as f32 * step, gy as f32 * step);
                let on = mask[(gy * cols + gx) as usize];
                let in_disc = libm::hypotf(px - c.x, py - c.y) <= c.radius;
                disc += in_disc as u32;
                filled += (in_disc && on) as u32;
                if on {
                    sx += px;
                    sy += py;
                    n += 1;
                    x0 = x0.min(gx);
                    y0 = y0.min(gy);
                    x1 = x1.max(gx);
                    y1 = y1.max(gy);
                }
            }
        }
        // Not a shirt passing: the colour's group over the circle is no
        // larger than a tape.
        let frame_area = self.width as f32 * self.height as f32;
        let over_shirt = self.groups.iter().any(|g| {
            g.area as f32 >= TOO_CLOSE_SHARE * frame_area && {
                let (x, y) = (c.x as i32, c.y as i32);
                x >= g.window.x
                    && y >= g.window.y
                    && x < g.window.x + g.window.width as i32
                    && y < g.window.y + g.window.height as i32
            }
        });
        if disc == 0 || (filled as f32) < HOLD_FILL * disc as f32 || over_shirt {
            self.held = 0;
            self.last_hold = None;
            return None;
        }
        let centre = (sx / n as f32, sy / n as f32);
        let steady = self
            .last_hold
            .is_none_or(|(x, y)| libm::hypotf(centre.0 - x, centre.1 - y) <= 0.5 * c.radius);
        self.held = if steady { self.held + 1 } else { 1 };
        self.last_hold = Some(centre);
        if self.held < HOLD_FRAMES {
            return None;
        }
        let s = self.finder.step();
        let m = crate::tracking::marker_finder::MARGIN;
        let bx0 = (x0 * s).saturating_sub(m);
        let by0 = (y0 * s).saturating_sub(m);
        let bx1 = ((x1 + 1) * s - 1 + m).min(self.width - 1);
        let by1 = ((y1 + 1) * s - 1 + m).min(self.height - 1);
        Some(Rect::new(
            bx0 as i32,
            by0 as i32,
            bx1 - bx0 + 1,
            by1 - by0 + 1,
        ))
    }

    /// The presets other than the marker's own, the one the view holds
    /// least of first, and the other when the view holds less than a
    /// tape's worth of it too (every eighth grid cell looked at).
    fn suggestion(&self, frame: &Frame) -> (TapeColor, Option<TapeColor>) {
        let own = TapeColor::nearest(&self.finder.color());
        let mut counts = [0u32; 3];
        let probe = 4 * self.finder.step();
        let mut cells = 0u32;
        for y in (0..self.height).step_by(probe as usize) {
            let row = frame.row(y);
            for x in (0..self.width).step_by(probe as usize) {
                let p = &row[(x * 4) as usize..];
                let (h, s, v) = rgb_to_hsv(p[0], p[1], p[2]);
                cells += 1;
                for (k, t) in TapeColor::ALL.iter().enumerate() {
                    counts[k] += t.marker().matches_hsv(h, s, v) as u32;
                }
            }
        }
        let mut others = [TapeColor::Red; 2];
        let mut n = 0;
        for t in TapeColor::ALL {
            if t != own {
                others[n] = t;
                n += 1;
            }
        }
        let count = |t: TapeColor| counts[TapeColor::ALL.iter().position(|&a| a == t).unwrap_or(0)];
        if count(others[1]) < count(others[0]) {
            others.swap(0, 1);
        }
        // Less than a tape's worth (0.2 % of the frame) of the second too.
        let scarce = (count(others[1]) as f32) < 0.002 * cells as f32;
        (others[0], scarce.then_some(others[1]))
    }

    /// The size of the mask [`Calibration::write_mask`] writes: at most
    /// [`MASK_COLUMNS`] columns, the finder's grid subsampled.
    pub fn mask_size(&self) -> (u32, u32) {
        let (cols, rows) = self.finder.grid();
        let k = cols.div_ceil(MASK_COLUMNS);
        (cols.div_ceil(k), rows.div_ceil(k))
    }

    /// Writes the mask of the frame last seen into `out` as RGBA
    /// ([`Calibration::mask_size`] × 4 bytes, row by row): `color` where a
    /// cell is of the marker's colour, transparent black elsewhere.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] when `out` is not of that length.
    pub fn write_mask(&self, out: &mut [u8], color: [u8; 4]) -> Result<(), Error> {
        let (w, h) = self.mask_size();
        if out.len() != (w * h * 4) as usize {
            return Err(Error::InvalidParameter {
                name: "mask",
                expected: "mask width × mask height × 4 bytes",
                value: out.len().to_string(),
            });
        }
        let (cols, _) = self.finder.grid();
        let k = cols.div_ceil(MASK_COLUMNS);
        let mask = self.finder.mask();
        for my in 0..h {
            for mx in 0..w {
                let on = mask[(my * k * cols + mx * k) as usize];
                let i = ((my * w + mx) * 4) as usize;
                out[i..i + 4].copy_from_slice(&if on { color } else { [0; 4] });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    const DESK: [u8; 3] = [225, 215, 195];
    const SKIN: [u8; 3] = [214, 158, 126];
    const TAPE: [u8; 3] = [200, 25, 35];

    /// A `w × h` light frame with boxes painted.
    fn frame(w: u32, h: u32, boxes: &[(u32, u32, u32, u32, [u8; 3])]) -> Vec<u8> {
        let mut px: Vec<u8> = (0..w * h)
            .flat_map(|_| [DESK[0], DESK[1], DESK[2], 255])
            .collect();
        for &(x0, y0, bw, bh, c) in boxes {
            for y in y0..(y0 + bh).min(h) {
                for x in x0..(x0 + bw).min(w) {
                    let i = ((y * w + x) * 4) as usize;
                    px[i..i + 3].copy_from_slice(&c);
                }
            }
        }
        px
    }

    /// A finger (skin) with the tape on its tip at `(x, y)`.
    fn finger(x: u32, y: u32) -> [(u32, u32, u32, u32, [u8; 3]); 2] {
        [(x - 2, y + 10, 20, 60, SKIN), (x, y, 16, 16, TAPE)]
    }

    #[test]
    fn a_lone_tape_is_clear_once_it_moves_and_not_before() {
        let (w, h) = (320u32, 240u32);
        let mut cal = Calibration::new(w, h, MarkerColor::RED).unwrap();
        let still = frame(w, h, &finger(100, 100));
        let v = cal.see(&Frame::new(&still, w, h).unwrap()).unwrap();
        assert!(matches!(v, Verdict::Waiting { .. }), "{v:?}");
        // On the move: not yet (the window would be round a smear).
        let moved = frame(w, h, &finger(130, 100));
        let v = cal.see(&Frame::new(&moved, w, h).unwrap()).unwrap();
        assert!(matches!(v, Verdict::Waiting { .. }), "{v:?}");
        // Slowed down (3 px in a frame, under half its size): started.
        let settled = frame(w, h, &finger(133, 100));
        let v = cal.see(&Frame::new(&settled, w, h).unwrap()).unwrap();
        let Verdict::Clear { window } = v else {
            panic!("{v:?}")
        };
        assert_eq!(window, Rect::new(132, 99, 18, 18));
        assert!(cal.circle().is_none());
    }

    #[test]
    fn a_lone_region_that_stays_asks_for_the_circle() {
        let (w, h) = (320u32, 240u32);
        let mut cal = Calibration::new(w, h, MarkerColor::RED).unwrap();
        let still = frame(w, h, &finger(100, 100));
        for i in 0..STILL_FRAMES {
            let v = cal.see(&Frame::new(&still, w, h).unwrap()).unwrap();
            assert!(matches!(v, Verdict::Waiting { .. }), "{i}: {v:?}");
            assert_eq!(cal.circle().is_some(), i + 1 >= STILL_FRAMES, "{i}");
        }
        // A move still starts it (lips do not move their own size).
        let moved = frame(w, h, &finger(125, 100));
        let v = cal.see(&Frame::new(&moved, w, h).unwrap()).unwrap();
        assert!(matches!(v, Verdict::Waiting { .. }), "{v:?}");
        let v = cal.see(&Frame::new(&moved, w, h).unwrap()).unwrap();
        assert!(matches!(v, Verdict::Clear { .. }), "{v:?}");
        cal.reset();
        assert!(cal.circle().is_none());
    }

    #[test]
    fn two_regions_are_look_alikes_and_the_circle_learns_the_held_tape() {
        let (w, h) = (320u32, 240u32);
        let mut cal = Calibration::new(w, h, MarkerColor::RED).unwrap();
        // Lips in the middle, the tape lower left.
        let mut boxes = vec![(140, 80, 40, 14, TAPE), (120, 60, 80, 60, SKIN)];
        boxes.swap(0, 1);
        boxes.extend(finger(40, 150));
        let px = frame(w, h, &boxes);
        let v = cal.see(&Frame::new(&px, w, h).unwrap()).unwrap();
        let Verdict::LookAlikes { count, .. } = v else {
            panic!("{v:?}")
        };
        assert_eq!(count, 2);
        let c = cal.circle().unwrap();
        assert_eq!(c.radius, 9.0);
        // The circle goes where nothing is of the colour: not over the lips.
        assert!((c.x - 160.0).abs() > 3.0 * c.radius || (c.y - 87.0).abs() > 3.0 * c.radius);
        // The tape held in the circle, steadily.
        let (tx, ty) = (c.x as u32 - 8, c.y as u32 - 8);
        let mut held = boxes.clone();
        held.truncate(2);
        held.extend(finger(tx, ty));
        let px = frame(w, h, &held);
        for i in 1..=HOLD_FRAMES {
            let v = cal.see(&Frame::new(&px, w, h).unwrap()).unwrap();
            if i < HOLD_FRAMES {
                assert!(!matches!(v, Verdict::Held { .. }), "{i}: {v:?}");
            } else {
                assert_eq!(
                    v,
                    Verdict::Held {
                        window: Rect::new(tx as i32 - 1, ty as i32 - 1, 18, 18)
                    }
                );
            }
        }
    }

    #[test]
    fn a_shirt_of_the_tapes_colour_is_too_close_and_blue_or_green_is_suggested() {
        let (w, h) = (320u32, 240u32);
        let mut cal = Calibration::new(w, h, MarkerColor::RED).unwrap();
        let mut boxes = vec![(60, 170, 200, 70, TAPE)];
        boxes.extend(finger(250, 60));
        let px = frame(w, h, &boxes);
        let v = cal.see(&Frame::new(&px, w, h).unwrap()).unwrap();
        let Verdict::TooClose {
            place,
            suggest,
            also,
        } = v
        else {
            panic!("{v:?}")
        };
        assert_eq!(place, Place { column: 1, row: 2 });
        assert_eq!((suggest, also), (TapeColor::Blue, Some(TapeColor::Green)));
        // A blue tape's calibration suggests red or green.
        let green_wall = frame(w, h, &[(0, 0, 320, 120, [40, 150, 60])]);
        let mut blue = Calibration::new(w, h, MarkerColor::BLUE).unwrap();
        let wall = [(0, 0, 320, 120, [30, 72, 190])];
        let mut px = frame(w, h, &wall);
        px[..w as usize * 4 * 60].copy_from_slice(&green_wall[..w as usize * 4 * 60]);
        let v = blue.see(&Frame::new(&px, w, h).unwrap()).unwrap();
        assert!(
            matches!(
                v,
                Verdict::TooClose {
                    suggest: TapeColor::Red,
                    also: None,
                    ..
                }
            ),
            "{v:?}"
        );
    }

    #[test]
    fn the_mask_is_the_colour_on_a_coarse_grid_and_nothing_is_no_marker() {
        let (w, h) = (640u32, 480u32);
        let mut cal = Calibration::new(w, h, MarkerColor::RED).unwrap();
        let px = frame(w, h, &[(0, 0, 64, 48, TAPE)]);
        cal.see(&Frame::new(&px, w, h).unwrap()).unwrap();
        assert_eq!(cal.mask_size(), (160, 120));
        let mut out = vec![9u8; 160 * 120 * 4];
        cal.write_mask(&mut out, [0, 255, 255, 128]).unwrap();
        let on = out.chunks_exact(4).filter(|p| p[3] == 128).count();
        assert_eq!(on, 16 * 12);
        assert_eq!(&out[..4], &[0, 255, 255, 128]);
        assert_eq!(&out[(16 * 4)..(16 * 4 + 4)], &[0, 0, 0, 0]);
        assert!(cal.write_mask(&mut out[4..], [0; 4]).is_err());
        let empty = frame(w, h, &[]);
        assert_eq!(
            cal.see(&Frame::new(&empty, w, h).unwrap()).unwrap(),
            Verdict::NoMarker
        );
        let small = frame(32, 32, &[]);
        assert!(cal.see(&Frame::new(&small, 32, 32).unwrap()).is_err());
    }

    #[test]
    fn places_are_thirds() {
        assert_eq!(Place::of(0.0, 0.0, 300, 300), Place { column: 0, row: 0 });
        assert_eq!(
            Place::of(150.0, 299.0, 300, 300),
            Place { column: 1, row: 2 }
        );
        assert_eq!(
            Place::of(400.0, -5.0, 300, 300),
            Place { column: 2, row: 0 }
        );
    }
}
