//! The finger-mouse command line.
fn main() {}
