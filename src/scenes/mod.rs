//! Synthetic webcam scenes with exact ground truth: the tests, the
//! benchmarks, the evaluations and the page's no-camera demo all run on
//! them.

mod scene;

pub use scene::*;
