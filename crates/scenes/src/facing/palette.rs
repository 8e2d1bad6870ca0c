//! [`Palette`]: the colours a facing scene's seed chooses from (clothes,
//! lipsticks), one set per side of the split, and the [`Cloth`]s they make.
//!
//! Every colour is an 8-bit sRGB reflectance (its look under D65 light, as
//! a colour chart's patch is given), chosen to span what people wear: the
//! red family (red, maroon, pink, orange, and a red close to the tape's,
//! `[200, 28, 34]`) and the rest (blues, greys, white, black, greens,
//! stripes and checks). The tune and report sides share none of their
//! chosen colours, so that tuning on one side's reds cannot learn the
//! other's.

/// What a piece of clothing looks like: one colour, or two in a pattern.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cloth {
    /// The main colour, 8-bit sRGB.
    pub colour: [f32; 3],
    /// The pattern and its second colour.
    pub pattern: Pattern,
}

/// A cloth's pattern.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pattern {
    /// One colour.
    Solid,
    /// Horizontal stripes of the two colours, this many design px a pair.
    Stripes([f32; 3], f32),
    /// A check of the two colours, this many design px a square pair.
    Check([f32; 3], f32),
}

/// Which side's colours a seed chooses from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Palette {
    /// The tune side's.
    Tune,
    /// The report side's.
    Report,
}

const fn solid(colour: [f32; 3]) -> Cloth {
    Cloth {
        colour,
        pattern: Pattern::Solid,
    }
}

/// The tune side's red-family clothes: red, maroon, pink, orange, a red
/// and white check.
const TUNE_RED_CLOTHES: &[Cloth] = &[
    solid([184.0, 32.0, 42.0]),
    solid([104.0, 26.0, 36.0]),
    solid([226.0, 128.0, 158.0]),
    solid([224.0, 108.0, 40.0]),
    Cloth {
        colour: [176.0, 30.0, 38.0],
        pattern: Pattern::Check([226.0, 222.0, 214.0], 14.0),
    },
];

/// The report side's red-family clothes: scarlet (the tape's red within a
/// few levels), burgundy, hot pink, coral, red and navy stripes.
const REPORT_RED_CLOTHES: &[Cloth] = &[
    solid([198.0, 30.0, 36.0]),
    solid([118.0, 20.0, 46.0]),
    solid([220.0, 60.0, 128.0]),
    solid([230.0, 98.0, 80.0]),
    Cloth {
        colour: [192.0, 34.0, 40.0],
        pattern: Pattern::Stripes([38.0, 44.0, 82.0], 10.0),
    },
];

/// The tune side's other clothes: navy, mid grey, white, black, bottle
/// green, denim, navy and white stripes.
const TUNE_CLOTHES: &[Cloth] = &[
    solid([36.0, 46.0, 82.0]),
    solid([128.0, 128.0, 130.0]),
    solid([228.0, 228.0, 224.0]),
    solid([28.0, 28.0, 30.0]),
    solid([48.0, 96.0, 62.0]),
    solid([72.0, 96.0, 132.0]),
    Cloth {
        colour: [36.0, 46.0, 82.0],
        pattern: Pattern::Stripes([226.0, 226.0, 222.0], 9.0),
    },
];

/// The report side's other clothes: royal blue, charcoal, cream, black,
/// teal, olive, a grey and white check.
const REPORT_CLOTHES: &[Cloth] = &[
    solid([46.0, 72.0, 152.0]),
    solid([60.0, 60.0, 64.0]),
    solid([230.0, 222.0, 200.0]),
    solid([20.0, 20.0, 22.0]),
    solid([30.0, 110.0, 116.0]),
    solid([96.0, 96.0, 56.0]),
    Cloth {
        colour: [112.0, 112.0, 116.0],
        pattern: Pattern::Check([224.0, 224.0, 220.0], 12.0),
    },
];

/// The tune side's lipsticks: cherry, brick, rose, berry.
const TUNE_LIPSTICKS: &[[f32; 3]] = &[
    [166.0, 26.0, 46.0],
    [146.0, 46.0, 40.0],
    [196.0, 80.0, 106.0],
    [130.0, 30.0, 72.0],
];

/// The report side's lipsticks: scarlet (the tape's red within a few
/// levels), crimson, fuchsia, coral.
const REPORT_LIPSTICKS: &[[f32; 3]] = &[
    [196.0, 30.0, 36.0],
    [160.0, 20.0, 52.0],
    [200.0, 46.0, 122.0],
    [210.0, 86.0, 76.0],
];

impl Palette {
    /// The palette of a named scene's seed: the tune side's below
    /// [`Palette::REPORT_FROM`], the report side's from it.
    pub fn of_seed(seed: u64) -> Palette {
        if seed >= Palette::REPORT_FROM {
            Palette::Report
        } else {
            Palette::Tune
        }
    }

    /// The first seed that chooses from the report side's colours (the
    /// split's tune seeds lie below it, its report seeds above).
    pub const REPORT_FROM: u64 = 101;

    /// The clothes to choose from: the red family's, or the others.
    pub fn clothes(self, red: bool) -> &'static [Cloth] {
        match (self, red) {
            (Palette::Tune, true) => TUNE_RED_CLOTHES,
            (Palette::Tune, false) => TUNE_CLOTHES,
            (Palette::Report, true) => REPORT_RED_CLOTHES,
            (Palette::Report, false) => REPORT_CLOTHES,
        }
    }

    /// The lipsticks to choose from.
    pub fn lipsticks(self) -> &'static [[f32; 3]] {
        match self {
            Palette::Tune => TUNE_LIPSTICKS,
            Palette::Report => REPORT_LIPSTICKS,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sides_share_no_chosen_colour() {
        for red in [true, false] {
            let (t, r) = (Palette::Tune.clothes(red), Palette::Report.clothes(red));
            assert!(t.iter().all(|c| r.iter().all(|d| c.colour != d.colour)));
        }
        let (t, r) = (Palette::Tune.lipsticks(), Palette::Report.lipsticks());
        assert!(t.iter().all(|c| !r.contains(c)));
        assert_eq!(Palette::of_seed(5), Palette::Tune);
        assert_eq!(Palette::of_seed(201), Palette::Report);
    }
}
