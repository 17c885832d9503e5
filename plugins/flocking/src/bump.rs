//! Olfati-Saber's bump function `rho_h`: 1 on `[0, h)`, a half cosine down to 0 on `[h, 1]`.

/// `rho_h(z)`: 1 for `z < h`, `(1 + cos(pi (z - h) / (1 - h))) / 2` on `[h, 1]`, 0 after.
///
/// It is `C^1` (its slope is 0 at both ends of the cosine), so terms it scales fade in
/// and out smoothly at the edge of the interaction range.
pub fn bump(z: f64, h: f64) -> f64 {
    if z < h {
        1.0
    } else if z <= 1.0 {
        0.5 * (1.0 + (std::f64::consts::PI * (z - h) / (1.0 - h)).cos())
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_hand_computed_values() {
        assert_eq!(bump(0.0, 0.2), 1.0);
        assert_eq!(bump(0.19, 0.2), 1.0);
        assert_eq!(bump(0.2, 0.2), 1.0);
        // Midway through the cosine: (1 + cos(pi / 2)) / 2 = 1/2.
        assert!((bump(0.6, 0.2) - 0.5).abs() < 1e-15);
        // A quarter of the way: (1 + cos(pi / 4)) / 2 = 0.853553390593...
        assert!((bump(0.4, 0.2) - 0.853_553_390_593_273_7).abs() < 1e-15);
        assert!(bump(1.0, 0.2).abs() < 1e-15);
        assert_eq!(bump(1.0001, 0.2), 0.0);
        // h = 0.9 (Olfati-Saber's obstacle bump): cos(pi * 0.05 / 0.1) = 0 at z = 0.95.
        assert!((bump(0.95, 0.9) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn is_non_increasing_and_continuous() {
        let mut last = 1.0;
        for i in 0..=1200 {
            let z = i as f64 / 1000.0;
            let v = bump(z, 0.2);
            assert!(v <= last + 1e-15 && (last - v) < 0.01, "z {z}");
            last = v;
        }
    }
}
