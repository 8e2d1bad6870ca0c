//! Seeded random streams: every random part of a scene (path jitter, desk,
//! sensor noise, training strokes) draws from its own stream, a pure
//! function of the scene's seed and the part's stream number.
//!
//! `Xoshiro256PlusPlus` gives the same stream on 32- and 64-bit targets
//! (`SmallRng` does not), so native and wasm renders agree.

use rand::SeedableRng;
use rand::rngs::Xoshiro256PlusPlus;

/// Mixes two 64-bit values into a well-spread seed (splitmix64 finaliser).
fn mix(a: u64, b: u64) -> u64 {
    let mut z = a ^ b.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The generator of stream `stream` of the scene seeded with `seed`.
pub(super) fn rng(seed: u64, stream: u64) -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(mix(seed, stream))
}
