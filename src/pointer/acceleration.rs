//! [`AccelerationConfig`]: pointer acceleration, a gain factor that grows
//! with the tip's speed (relative mapping only).

use super::check::check_f32;
use crate::error::Error;

/// Pointer acceleration for [`Mapping::Relative`]: the gain is multiplied by
/// a factor that rises smoothly (a logistic curve) from `slow_factor` at low
/// speed to `fast_factor` at high speed, centred on `mid_speed`:
///
/// ```text
/// factor(v) = slow + (fast − slow) / (1 + exp(−(v − mid_speed) / speed_width))
/// ```
///
/// with `v` the tip's speed in camera px per second. Defaults: `slow_factor =
/// 0.6`, `fast_factor = 2.0`, `mid_speed = 200` px/s, `speed_width = 60` px/s.
/// Since `fast_factor ≥ slow_factor` is required, the factor never decreases
/// with speed.
///
/// [`Mapping::Relative`]: crate::pointer::Mapping::Relative
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccelerationConfig {
    /// Factor for slow motion (`acceleration.slowFactor`, > 0, ≤ 100).
    pub slow_factor: f32,
    /// Factor for fast motion (`acceleration.fastFactor`, ≥ `slow_factor`,
    /// ≤ 100).
    pub fast_factor: f32,
    /// Speed half-way between the two, camera px/s
    /// (`acceleration.midSpeed`, ≥ 0).
    pub mid_speed: f32,
    /// Width of the transition, camera px/s (`acceleration.speedWidth`, > 0).
    pub speed_width: f32,
}

impl Default for AccelerationConfig {
    fn default() -> Self {
        AccelerationConfig {
            slow_factor: 0.6,
            fast_factor: 2.0,
            mid_speed: 200.0,
            speed_width: 60.0,
        }
    }
}

impl AccelerationConfig {
    /// The gain factor at `speed` camera px/s. A NaN speed counts as 0.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::AccelerationConfig;
    /// let a = AccelerationConfig::default();
    /// assert!((a.factor(200.0) - 1.3).abs() < 1e-6); // half-way
    /// assert!(a.factor(0.0) < a.factor(100.0) && a.factor(100.0) < a.factor(1000.0));
    /// ```
    pub fn factor(&self, speed: f32) -> f32 {
        let v = if speed.is_nan() { 0.0 } else { speed as f64 };
        let z = (v - self.mid_speed as f64) / self.speed_width as f64;
        let s = 1.0 / (1.0 + libm::exp(-z));
        let s = if s.is_nan() { 0.0 } else { s };
        let lo = self.slow_factor as f64;
        let hi = self.fast_factor as f64;
        (lo + (hi - lo) * s) as f32
    }

    /// Checks every field; errors name it as `acceleration.slowFactor` etc.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] for the first field that is not finite or
    /// out of its range: `slowFactor` in `(0, 100]`, `fastFactor` from
    /// `slowFactor` to 100, `midSpeed` in `[0, 1e6]` and `speedWidth` in
    /// `(0, 1e6]` camera px/s.
    pub fn validate(&self) -> Result<(), Error> {
        check_f32(
            "acceleration.slowFactor",
            self.slow_factor,
            self.slow_factor > 0.0 && self.slow_factor <= 100.0,
            "a number greater than 0 and at most 100",
        )?;
        check_f32(
            "acceleration.fastFactor",
            self.fast_factor,
            self.fast_factor >= self.slow_factor && self.fast_factor <= 100.0,
            "a number at least acceleration.slowFactor and at most 100",
        )?;
        check_f32(
            "acceleration.midSpeed",
            self.mid_speed,
            self.mid_speed >= 0.0 && self.mid_speed <= 1.0e6,
            "a speed in camera px/s from 0 to 1000000",
        )?;
        check_f32(
            "acceleration.speedWidth",
            self.speed_width,
            self.speed_width > 0.0 && self.speed_width <= 1.0e6,
            "a speed in camera px/s greater than 0 and at most 1000000",
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pointer::test_support::{DT, SCALE, close, pointer};

    #[test]
    fn acceleration_gain_is_monotonic_in_speed() {
        let a = AccelerationConfig::default();
        let mut prev = a.factor(0.0);
        assert!(close(prev, 0.6, 0.05)); // 0.648: the curve's tail at v = 0
        for v in 1..=5000 {
            let f = a.factor(v as f32);
            assert!(f >= prev, "factor({v})");
            prev = f;
        }
        assert!(close(prev, 2.0, 1e-6));
        assert_eq!(a.factor(f32::NAN), a.factor(0.0));
        assert!(a.factor(f32::INFINITY).is_finite() && a.factor(f32::NEG_INFINITY) > 0.0);

        // Through the pointer: page px per camera px at constant speeds.
        let mut last = 0.0;
        for step in [2.0f32, 4.0, 6.0, 8.0, 12.0, 20.0, 40.0] {
            let mut p = pointer(|c| c.acceleration = Some(a));
            p.recenter_to(0.0, 0.0).unwrap();
            for i in 0..8 {
                p.update(Some((100.0 + step * i as f32, 240.0)), i as f64 * DT);
            }
            let x0 = p.position().0;
            p.update(Some((100.0 + step * 8.0, 240.0)), 8.0 * DT);
            let ratio = (p.position().0 - x0) / step;
            let want = SCALE * a.factor(step / 0.04);
            assert!(close(ratio, want, 1e-3), "step {step}: {ratio} vs {want}");
            assert!(ratio > last, "step {step}");
            last = ratio;
        }
    }
}
