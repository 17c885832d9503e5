//! A root of a continuous function on a sign-changing bracket, by the Illinois method.

/// Finds `x` in `[lo, hi]` with `f(x) = 0`, given `f(lo)` and `f(hi)` of opposite signs
/// (or one of them zero).
///
/// Regula falsi with the Illinois modification converges superlinearly and never leaves
/// the bracket; a bisection step replaces any secant step that would. It stops when the
/// bracket is below `tolerance` or the function hits zero exactly.
pub fn bracketed_root(
    f: impl Fn(f64) -> f64,
    mut lo: f64,
    mut hi: f64,
    mut f_lo: f64,
    mut f_hi: f64,
    tolerance: f64,
) -> f64 {
    if f_lo == 0.0 {
        return lo;
    }
    if f_hi == 0.0 {
        return hi;
    }
    debug_assert!((f_lo < 0.0) != (f_hi < 0.0), "bracket does not change sign");
    let mut last_side = 0i8;
    // Illinois needs a handful of passes; the bound only guards against a pathological f.
    for _ in 0..200 {
        if hi - lo <= tolerance {
            break;
        }
        let mut x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        if !(x > lo && x < hi) {
            x = 0.5 * (lo + hi);
        }
        let fx = f(x);
        if fx == 0.0 {
            return x;
        }
        if (fx < 0.0) == (f_lo < 0.0) {
            lo = x;
            f_lo = fx;
            if last_side == -1 {
                f_hi *= 0.5;
            }
            last_side = -1;
        } else {
            hi = x;
            f_hi = fx;
            if last_side == 1 {
                f_lo *= 0.5;
            }
            last_side = 1;
        }
    }
    if f_lo.abs() < f_hi.abs() { lo } else { hi }
}

#[cfg(test)]
mod tests {
    use super::bracketed_root;

    #[test]
    fn finds_roots_of_rising_and_falling_functions() {
        let r = bracketed_root(|x| x * x - 2.0, 0.0, 2.0, -2.0, 2.0, 1e-14);
        assert!((r - 2f64.sqrt()).abs() < 1e-13);
        let r = bracketed_root(|x| x.cos(), 0.0, 3.0, 1.0, 3f64.cos(), 1e-14);
        assert!((r - std::f64::consts::FRAC_PI_2).abs() < 1e-13);
    }

    #[test]
    fn handles_flat_functions_near_the_root() {
        let f = |x: f64| (x - 0.3).powi(5);
        let r = bracketed_root(f, 0.0, 1.0, f(0.0), f(1.0), 1e-14);
        assert!((r - 0.3).abs() < 1e-2, "{r}");
        assert!(f(r).abs() < 1e-12);
    }
}
