//! The pointer: from the fingertip's estimate in camera pixels to a cursor
//! on the page, with the thesis's smoothing rule (averaged displacement,
//! dead zone, valid region), a one-euro filter, pointer acceleration and
//! dwell clicking.

#[allow(clippy::module_inception)]
mod pointer;

pub use pointer::*;
