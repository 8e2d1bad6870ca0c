//! [`Side`]: one side of the pointer evaluation (tune or report), every
//! variant tallied per scene and pooled.

use super::{Tally, TipSequence, Variant, measure_all};
use finger_mouse::error::Error;

/// One side of the evaluation (tune or report): per scene and pooled, a
/// [`Tally`] per variant.
#[derive(Debug, Clone)]
pub struct Side {
    /// `"tune"` or `"report"`.
    pub name: &'static str,
    /// The scenes, in table order
    /// ([`TUNE_SCENES`](super::TUNE_SCENES) or
    /// [`REPORT_SCENES`](super::REPORT_SCENES)).
    pub scenes: &'static [&'static str],
    /// The seeds used.
    pub seeds: Vec<u64>,
    /// Per scene (same order), one tally per variant.
    pub per_scene: Vec<Vec<Tally>>,
    /// All scenes pooled, one tally per variant.
    pub pooled: Vec<Tally>,
}

impl Side {
    /// Tallies every variant on already tracked sequences
    /// (`sequences[scene][seed]` over `scenes`, as from
    /// [`track_all`](super::track_all)).
    ///
    /// # Errors
    ///
    /// As [`measure_all`].
    pub fn measure(
        name: &'static str,
        scenes: &'static [&'static str],
        seeds: &[u64],
        sequences: &[Vec<TipSequence>],
        variants: &[Variant],
    ) -> Result<Side, Error> {
        let mut per_scene = Vec::new();
        let mut pooled = vec![Tally::default(); variants.len()];
        for seqs in sequences {
            let mut row = Vec::new();
            for (v, pool) in variants.iter().zip(&mut pooled) {
                let t = measure_all(seqs, &v.config)?;
                pool.merge(&t);
                row.push(t);
            }
            per_scene.push(row);
        }
        Ok(Side {
            name,
            scenes,
            seeds: seeds.to_vec(),
            per_scene,
            pooled,
        })
    }

    /// The tally of the variant at index `variant` (of
    /// [`Report::variants`](super::Report::variants)) for scene `scene`, or
    /// pooled for `None`.
    pub fn tally(&self, scene: Option<&str>, variant: usize) -> Option<&Tally> {
        match scene {
            None => self.pooled.get(variant),
            Some(s) => {
                let i = self.scenes.iter().position(|n| *n == s)?;
                self.per_scene.get(i)?.get(variant)
            }
        }
    }
}
