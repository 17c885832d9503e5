//! Numbers as messages show them: plain for everyday magnitudes, in scientific notation
//! when huge or tiny.

/// `x` as a message shows it: plain for everyday magnitudes (`0.5`, `180`), in scientific
/// notation when huge or tiny (`1e300`, `2.5e-12`), never as hundreds of digits.
pub fn readable_number(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e5).contains(&magnitude) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}
