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

use super::colour::levels;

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

/// The clothes' solid colours, `0xRRGGBB`: the tune side's red family
/// (red, maroon, pink, orange), the report side's (scarlet, the tape's red
/// within a few levels; burgundy, hot pink, coral), the tune side's others
/// (navy, mid grey, white, black, bottle green, denim), the report side's
/// (royal blue, charcoal, cream, black, teal, olive).
const SOLIDS: [u32; 20] = [
    0xB8202A, 0x681A24, 0xE2809E, 0xE06C28, 0xC61E24, 0x76142E, 0xDC3C80, 0xE66250, 0x242E52,
    0x808082, 0xE4E4E0, 0x1C1C1E, 0x30603E, 0x486084, 0x2E4898, 0x3C3C40, 0xE6DEC8, 0x141416,
    0x1E6E74, 0x606038,
];

/// Each palette's patterned cloth, `(main, second, stripes or a check,
/// design px a pair)`: a red and white check, red and navy stripes, navy
/// and white stripes, a grey and white check.
const PATTERNED: [(u32, u32, bool, f32); 4] = [
    (0xB01E26, 0xE2DED6, false, 14.0),
    (0xC02228, 0x262C52, true, 10.0),
    (0x242E52, 0xE2E2DE, true, 9.0),
    (0x707074, 0xE0E0DC, false, 12.0),
];

/// The lipsticks, `0xRRGGBB`: the tune side's (cherry, brick, rose,
/// berry), the report side's (scarlet, the tape's red within a few levels;
/// crimson, fuchsia, coral).
const LIPSTICKS: [u32; 8] = [
    0xA61A2E, 0x922E28, 0xC4506A, 0x821E48, 0xC41E24, 0xA01434, 0xC82E7A, 0xD2564C,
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

    /// The clothes to choose from: the red family's, or the others; each
    /// colour once in one colour, and the palette's patterned one.
    pub fn clothes(self, red: bool) -> Vec<Cloth> {
        let (range, k) = match (self, red) {
            (Palette::Tune, true) => (0..4, 0),
            (Palette::Report, true) => (4..8, 1),
            (Palette::Tune, false) => (8..14, 2),
            (Palette::Report, false) => (14..20, 3),
        };
        let (main, second, stripes, period) = PATTERNED[k];
        let second = levels(second);
        let pattern = if stripes {
            Pattern::Stripes(second, period)
        } else {
            Pattern::Check(second, period)
        };
        let solid = |&c: &u32| Cloth {
            colour: levels(c),
            pattern: Pattern::Solid,
        };
        let mut all: Vec<Cloth> = SOLIDS[range].iter().map(solid).collect();
        all.push(Cloth {
            colour: levels(main),
            pattern,
        });
        all
    }

    /// The lipsticks to choose from, 8-bit sRGB.
    pub fn lipsticks(self) -> Vec<[f32; 3]> {
        let half = match self {
            Palette::Tune => &LIPSTICKS[..4],
            Palette::Report => &LIPSTICKS[4..],
        };
        half.iter().map(|&c| levels(c)).collect()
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
        assert_eq!(
            (
                Palette::Tune.clothes(true).len(),
                Palette::Report.clothes(false).len()
            ),
            (5, 7)
        );
        assert_eq!(Palette::of_seed(5), Palette::Tune);
        assert_eq!(Palette::of_seed(201), Palette::Report);
    }
}
