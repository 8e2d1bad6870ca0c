//! [`PointerConfig`]: everything the pointer can be told, and its checks.

use super::check::check_f32;
use super::{AccelerationConfig, DwellConfig, Mapping, OneEuroConfig, Region};
use crate::error::{Error, check_range};
use glam::DVec2;

/// Largest [`PointerConfig::average_frames`] accepted (64).
pub const MAX_AVERAGE_FRAMES: usize = 64;

/// Largest page side accepted, in CSS pixels (1 000 000).
pub const MAX_PAGE_SIZE: f32 = 1.0e6;

/// Everything the pointer can be told. See the [module docs](crate::pointer)
/// for the exact rules.
///
/// `PointerConfig::default()` is for a 640×480 camera and a 1280×720 page:
/// relative mapping, `average_frames = 1` and `dead_zone = 0` (no averaging,
/// no dead zone), the one-euro filter with [`OneEuroConfig::default`]
/// (`min_cutoff = 1` Hz, `beta = 0.05`, `d_cutoff = 1` Hz), `gain = 1` (a
/// sweep across the valid region's width crosses the page), no
/// acceleration, the whole frame as valid region, no mirroring, no dwell
/// clicks. On the pointer evaluation's held-out scenes (`finger-mouse
/// eval-pointer`, docs/results.md, "Pointer") these settings keep the jitter
/// at rest at 0.02 page px RMS with 0.5 frames of lag; the thesis rule as
/// published ([`Self::thesis`]: 4 frames averaged, 1.5 px dead zone, no
/// filter) holds the cursor still at rest but lags 1.5 frames and swallows
/// slow motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointerConfig {
    /// Relative (default, as in the thesis) or absolute.
    pub mapping: Mapping,
    /// `N`, the number of frames averaged (`averageFrames`, 1 to
    /// [`MAX_AVERAGE_FRAMES`]; default 1, the thesis 4).
    pub average_frames: usize,
    /// Dead zone in camera px (`deadZone`, 0 to 1000; default 0, the thesis
    /// 1.5). With the thesis's 4 frames, ±1 px tracker noise averages to at
    /// most 0.71 px.
    pub dead_zone: f32,
    /// Gain, dimensionless (`gain`, > 0, ≤ 100; default 1): 1 means the valid
    /// region's width maps onto the page's width. Relative mapping only.
    pub gain: f32,
    /// Pointer acceleration (relative mapping only); `None`: constant gain.
    pub acceleration: Option<AccelerationConfig>,
    /// Where the tip must be for the cursor to move (`validRegion`), camera
    /// px; must lie within `[0, cameraWidth] × [0, cameraHeight]`, at least 1
    /// px a side. `None`: the whole frame.
    pub valid_region: Option<Region>,
    /// Camera frame width, px (`cameraWidth`, 2 to 8192; default 640).
    pub camera_width: u32,
    /// Camera frame height, px (`cameraHeight`, 2 to 8192; default 480).
    pub camera_height: u32,
    /// Page width, CSS px (`pageWidth`, 1 to 1000000; default 1280).
    pub page_width: f32,
    /// Page height, CSS px (`pageHeight`, 1 to 1000000; default 720).
    pub page_height: f32,
    /// Mirror horizontally: x on the page runs against x in the camera image
    /// (for a user-facing camera). Default `false`.
    pub mirror: bool,
    /// One-euro smoothing of the tip (either mapping); default
    /// [`OneEuroConfig::default`], `None`: off (the thesis).
    pub one_euro: Option<OneEuroConfig>,
    /// Optional dwell clicking; `None` (default): never clicks.
    pub dwell: Option<DwellConfig>,
}

impl Default for PointerConfig {
    fn default() -> Self {
        PointerConfig::new(640, 480, 1280.0, 720.0)
    }
}

impl PointerConfig {
    /// The default settings (see [`PointerConfig`]) for a given camera frame
    /// size (px) and page size (CSS px). Not checked until [`Pointer::new`]
    /// (or [`Self::validate`]).
    ///
    /// [`Pointer::new`]: crate::pointer::Pointer::new
    pub fn new(camera_width: u32, camera_height: u32, page_width: f32, page_height: f32) -> Self {
        PointerConfig {
            mapping: Mapping::Relative,
            average_frames: 1,
            dead_zone: 0.0,
            gain: 1.0,
            acceleration: None,
            valid_region: None,
            camera_width,
            camera_height,
            page_width,
            page_height,
            mirror: false,
            one_euro: Some(OneEuroConfig::default()),
            dwell: None,
        }
    }

    /// The thesis rule as published (Zhu 2011, ch. 4.2.3) for a given camera
    /// frame size (px) and page size (CSS px): relative mapping, `N = 4`
    /// frames averaged, a 1.5 camera px dead zone, no one-euro filter; the
    /// rest as [`Self::new`].
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::PointerConfig;
    /// let c = PointerConfig::thesis(640, 480, 1280.0, 720.0);
    /// assert_eq!((c.average_frames, c.dead_zone, c.one_euro), (4, 1.5, None));
    /// ```
    pub fn thesis(
        camera_width: u32,
        camera_height: u32,
        page_width: f32,
        page_height: f32,
    ) -> Self {
        PointerConfig {
            mapping: Mapping::Relative,
            average_frames: 4,
            dead_zone: 1.5,
            one_euro: None,
            ..PointerConfig::new(camera_width, camera_height, page_width, page_height)
        }
    }

    /// The valid region in use: [`Self::valid_region`], or the whole frame.
    pub fn region(&self) -> Region {
        self.valid_region.unwrap_or(Region::new(
            0.0,
            0.0,
            self.camera_width.saturating_sub(1) as f32,
            self.camera_height.saturating_sub(1) as f32,
        ))
    }

    /// The page's bottom-right pixel, `(pageWidth − 1, pageHeight − 1)`: the
    /// largest cursor position.
    pub(super) fn page_corner(&self) -> DVec2 {
        DVec2::new(self.page_width as f64 - 1.0, self.page_height as f64 - 1.0)
    }

    /// Checks every setting. The error names the first bad one as a
    /// JavaScript user would spell it (`deadZone`, `validRegion.width`,
    /// `dwell.timeMs`, …).
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] for the first setting that is not finite
    /// or outside the range its field documents, including a valid region
    /// that does not lie within the camera frame, and the first bad field of
    /// [`Self::acceleration`], [`Self::one_euro`] or [`Self::dwell`].
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::PointerConfig;
    /// let mut c = PointerConfig::default();
    /// assert!(c.validate().is_ok());
    /// c.gain = f32::NAN;
    /// assert!(c.validate().unwrap_err().to_string().starts_with("gain = NaN"));
    /// ```
    pub fn validate(&self) -> Result<(), Error> {
        let n = self.average_frames;
        if !(1..=MAX_AVERAGE_FRAMES).contains(&n) {
            return Err(Error::InvalidParameter {
                name: "averageFrames",
                expected: "a whole number from 1 to 64",
                value: n.to_string(),
            });
        }
        check_range(
            "deadZone",
            self.dead_zone,
            0.0,
            1000.0,
            "a distance in camera px from 0 to 1000",
        )?;
        check_f32(
            "gain",
            self.gain,
            self.gain > 0.0 && self.gain <= 100.0,
            "a number greater than 0 and at most 100",
        )?;
        self.validate_camera()?;
        check_page(self.page_width, self.page_height)?;
        self.validate_region()?;
        if let Some(a) = &self.acceleration {
            a.validate()?;
        }
        if let Some(f) = &self.one_euro {
            f.validate()?;
        }
        if let Some(d) = &self.dwell {
            d.validate()?;
        }
        Ok(())
    }

    /// `cameraWidth` and `cameraHeight`: 2 to [`crate::frame::MAX_DIMENSION`].
    fn validate_camera(&self) -> Result<(), Error> {
        const CAM: &str = "a whole number of pixels from 2 to 8192";
        let max_cam = crate::frame::MAX_DIMENSION;
        for (name, v) in [
            ("cameraWidth", self.camera_width),
            ("cameraHeight", self.camera_height),
        ] {
            if !(2..=max_cam).contains(&v) {
                return Err(Error::InvalidParameter {
                    name,
                    expected: CAM,
                    value: v.to_string(),
                });
            }
        }
        Ok(())
    }

    /// `validRegion`, if set: within the camera frame, at least 1 px a side.
    fn validate_region(&self) -> Result<(), Error> {
        let Some(r) = self.valid_region else {
            return Ok(());
        };
        let (cw, ch) = (self.camera_width as f32, self.camera_height as f32);
        check_f32(
            "validRegion.x",
            r.x,
            r.x >= 0.0 && r.x < cw,
            "a camera x from 0 to below cameraWidth",
        )?;
        check_f32(
            "validRegion.y",
            r.y,
            r.y >= 0.0 && r.y < ch,
            "a camera y from 0 to below cameraHeight",
        )?;
        check_f32(
            "validRegion.width",
            r.width,
            r.width >= 1.0 && r.x + r.width <= cw,
            "at least 1 camera px, with validRegion.x + validRegion.width ≤ cameraWidth",
        )?;
        check_f32(
            "validRegion.height",
            r.height,
            r.height >= 1.0 && r.y + r.height <= ch,
            "at least 1 camera px, with validRegion.y + validRegion.height ≤ cameraHeight",
        )
    }
}

/// `pageWidth` and `pageHeight`: 1 to [`MAX_PAGE_SIZE`] CSS px.
pub(super) fn check_page(width: f32, height: f32) -> Result<(), Error> {
    const E: &str = "a number of CSS px from 1 to 1000000";
    check_range("pageWidth", width, 1.0, MAX_PAGE_SIZE, E)?;
    check_range("pageHeight", height, 1.0, MAX_PAGE_SIZE, E)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pointer::Pointer;
    use crate::pointer::test_support::{SCALE, close, dwell};

    #[test]
    fn defaults_are_valid_and_documented_values() {
        let c = PointerConfig::default();
        assert_eq!(c, PointerConfig::new(640, 480, 1280.0, 720.0));
        assert_eq!(c.mapping, Mapping::Relative);
        assert_eq!(c.average_frames, 1);
        assert_eq!(c.dead_zone, 0.0);
        assert_eq!(c.gain, 1.0);
        assert_eq!(c.one_euro, Some(OneEuroConfig::default()));
        assert!(c.acceleration.is_none() && c.dwell.is_none());
        assert!(!c.mirror);
        assert_eq!(c.region(), Region::new(0.0, 0.0, 639.0, 479.0));
        let p = Pointer::new(c).unwrap();
        assert_eq!(p.position(), (639.5, 359.5));
        assert!(close(p.pixel_gain(), SCALE, 1e-6));
        // The thesis rule as published: the defaults but for the smoothing.
        let t = PointerConfig::thesis(640, 480, 1280.0, 720.0);
        assert_eq!((t.average_frames, t.dead_zone, t.one_euro), (4, 1.5, None));
        assert_eq!(
            PointerConfig {
                average_frames: 1,
                dead_zone: 0.0,
                one_euro: c.one_euro,
                ..t
            },
            c
        );
    }

    type Edit = Box<dyn Fn(&mut PointerConfig)>;

    /// Each edit of the defaults is refused by `Pointer::new` with an error
    /// that names the parameter.
    fn assert_refused_naming(cases: Vec<(&str, Edit)>) {
        for (name, edit) in cases {
            let mut c = PointerConfig::default();
            edit(&mut c);
            let e = Pointer::new(c).unwrap_err();
            match &e {
                Error::InvalidParameter { name: n, .. } => assert_eq!(*n, name),
                other => panic!("{other:?}"),
            }
            assert!(e.to_string().starts_with(&format!("{name} = ")), "{e}");
        }
    }

    #[test]
    fn bad_configs_name_the_parameter() {
        let region = |r| move |c: &mut PointerConfig| c.valid_region = Some(r);
        assert_refused_naming(vec![
            ("gain", Box::new(|c| c.gain = f32::NAN)),
            ("gain", Box::new(|c| c.gain = 0.0)),
            ("averageFrames", Box::new(|c| c.average_frames = 0)),
            ("averageFrames", Box::new(|c| c.average_frames = 65)),
            ("deadZone", Box::new(|c| c.dead_zone = -0.1)),
            ("cameraWidth", Box::new(|c| c.camera_width = 0)),
            ("cameraHeight", Box::new(|c| c.camera_height = 9000)),
            ("pageWidth", Box::new(|c| c.page_width = 0.0)),
            ("pageHeight", Box::new(|c| c.page_height = f32::NAN)),
            (
                "validRegion.width",
                Box::new(region(Region::new(10.0, 10.0, 0.0, 50.0))),
            ),
            (
                "validRegion.height",
                Box::new(region(Region::new(10.0, 10.0, 50.0, 0.0))),
            ),
            (
                "validRegion.width",
                Box::new(region(Region::new(600.0, 10.0, 50.0, 50.0))),
            ),
            (
                "validRegion.x",
                Box::new(region(Region::new(-1.0, 10.0, 50.0, 50.0))),
            ),
            (
                "validRegion.y",
                Box::new(region(Region::new(1.0, f32::NAN, 50.0, 50.0))),
            ),
        ]);
        // The whole-frame region given explicitly is fine.
        let c = PointerConfig {
            valid_region: Some(Region::new(0.0, 0.0, 640.0, 480.0)),
            ..Default::default()
        };
        assert!(Pointer::new(c).is_ok());
    }

    #[test]
    fn bad_nested_configs_name_the_parameter() {
        assert_refused_naming(vec![
            (
                "dwell.timeMs",
                Box::new(|c| c.dwell = Some(dwell(-1.0, 0.0, 0.0))),
            ),
            (
                "dwell.cooldownMs",
                Box::new(|c| c.dwell = Some(dwell(1.0, -5.0, 0.0))),
            ),
            (
                "dwell.stableMs",
                Box::new(|c| c.dwell = Some(dwell(1.0, 0.0, f64::INFINITY))),
            ),
            (
                "dwell.radius",
                Box::new(|c| {
                    c.dwell = Some(DwellConfig {
                        radius: 0.0,
                        ..Default::default()
                    })
                }),
            ),
            (
                "oneEuro.minCutoff",
                Box::new(|c| {
                    c.one_euro = Some(OneEuroConfig {
                        min_cutoff: -1.0,
                        ..Default::default()
                    })
                }),
            ),
            (
                "acceleration.fastFactor",
                Box::new(|c| {
                    c.acceleration = Some(AccelerationConfig {
                        fast_factor: 0.1,
                        ..Default::default()
                    })
                }),
            ),
            (
                "acceleration.speedWidth",
                Box::new(|c| {
                    c.acceleration = Some(AccelerationConfig {
                        speed_width: 0.0,
                        ..Default::default()
                    })
                }),
            ),
        ]);
    }
}
