//! The one rule for physical sizes and masses, shared by the scenario loader and every
//! plugin: a length (a radius, a side, a thickness, a spacing) lies in
//! [`MIN_LENGTH`, `MAX_LENGTH`] m and a mass in [`MIN_MASS`, `MAX_MASS`] kg. Each
//! caller wraps the rule's text in its own error, which names the file, key and value.

/// Shortest allowed length (m). The coordinate bound is 1e9 m, where f64's spacing is
/// 1.2e-7 m: a body of 1e-6 m spans only eight representable positions there, and a
/// smaller one cannot be placed or measured. It is also 1000 times the 1e-9 m at which
/// two bodies count as touching, so "touching" stays a small fraction of any size. Below
/// it the contact solver loses the body: a 1e-7 m robot driven at a 1e-7 m post passes
/// through it.
pub const MIN_LENGTH: f64 = 1e-6;

/// Largest allowed length (m): radii, semi-axes, sensing range, spacings, gaps.
pub const MAX_LENGTH: f64 = 1e6;

/// Lightest allowed mass (kg), 1 ug. A 1e-300 kg payload with 1 N s/m of drag holds its
/// four robots still (its drag acceleration is 1e300 times its speed); masses from 1e-9
/// kg up move as the same assembly does at 2 kg.
pub const MIN_MASS: f64 = 1e-9;

/// Heaviest allowed mass (kg). Forces are bounded by 1e9 N, so a heavier body barely
/// responds to any of them; and the contact solver fails at about 1e21 kg (such a robot
/// at 0.1 m/s drives through a fixed post).
pub const MAX_MASS: f64 = 1e9;

/// Why `value` is not a length, or `None` when it is one: finite, at least
/// [`MIN_LENGTH`], at most [`MAX_LENGTH`].
pub fn length_rule(value: f64) -> Option<String> {
    if !(value.is_finite() && value > 0.0) {
        Some("must be a finite number greater than zero".to_string())
    } else if value < MIN_LENGTH {
        Some(format!(
            "too small: lengths must be at least {MIN_LENGTH:e} m (f64 resolves only 1.2e-7 m at the 1e9 m coordinate bound, and the contact solver loses smaller bodies)"
        ))
    } else if value > MAX_LENGTH {
        Some(format!(
            "too large: lengths are limited to {MAX_LENGTH:e} m"
        ))
    } else {
        None
    }
}

/// Why `value` is not a mass, or `None` when it is one: finite, at least [`MIN_MASS`],
/// at most [`MAX_MASS`].
pub fn mass_rule(value: f64) -> Option<String> {
    if !(value.is_finite() && value > 0.0) {
        Some("must be a finite number greater than zero".to_string())
    } else if !(MIN_MASS..=MAX_MASS).contains(&value) {
        Some(format!(
            "out of range: masses must be between {MIN_MASS:e} kg and {MAX_MASS:e} kg (beyond them drag and contacts lose the body: a 1e21 kg robot drives through a fixed post)"
        ))
    } else {
        None
    }
}
