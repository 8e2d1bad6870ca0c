//! The sizes the crate accepts, which its errors name.

/// Largest width or height accepted (8192 pixels).
pub const MAX_DIMENSION: u32 = 8192;

/// Smallest window side accepted (3 pixels).
pub const MIN_WINDOW: u32 = 3;
