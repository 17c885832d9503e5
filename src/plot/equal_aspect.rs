//! World ranges that fill a plotting area with the same metres per pixel on both axes.

use glam::DVec2;

/// An axis-aligned world rectangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldBox {
    /// Corner with the smallest coordinates (m).
    pub min: DVec2,
    /// Corner with the largest coordinates (m).
    pub max: DVec2,
}

impl WorldBox {
    /// The smallest box around `points`; `None` when there are none (or none finite).
    pub fn around(points: impl IntoIterator<Item = DVec2>) -> Option<Self> {
        points
            .into_iter()
            .filter(|p| p.is_finite())
            .fold(None, |b: Option<WorldBox>, p| {
                Some(match b {
                    None => WorldBox { min: p, max: p },
                    Some(b) => WorldBox {
                        min: b.min.min(p),
                        max: b.max.max(p),
                    },
                })
            })
    }

    /// The smallest box containing both.
    pub fn union(self, other: WorldBox) -> WorldBox {
        WorldBox {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The box grown by `margin` on every side.
    pub fn grown(self, margin: f64) -> WorldBox {
        WorldBox {
            min: self.min - DVec2::splat(margin),
            max: self.max + DVec2::splat(margin),
        }
    }

    /// Width and height (m).
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }

    /// The box, centred where it was, widened in one direction so that its aspect
    /// ratio equals that of a `pixels` plotting area. Returns it with the scale
    /// (metres per pixel), equal on both axes.
    pub fn fitted_to(self, pixels: (u32, u32)) -> (WorldBox, f64) {
        let pixels = DVec2::new(pixels.0.max(1) as f64, pixels.1.max(1) as f64);
        // A degenerate box (a robot standing still, no obstacles) still needs an extent.
        let size = self.size().max(DVec2::splat(1e-3));
        let metres_per_pixel = (size / pixels).max_element();
        let half = 0.5 * pixels * metres_per_pixel;
        let center = 0.5 * (self.min + self.max);
        (
            WorldBox {
                min: center - half,
                max: center + half,
            },
            metres_per_pixel,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitted_box_has_the_area_aspect_and_contains_the_original() {
        let original = WorldBox {
            min: DVec2::new(-4.0, -1.0),
            max: DVec2::new(6.0, 1.0),
        };
        let (fitted, scale) = original.fitted_to((800, 600));
        let size = fitted.size();
        assert!((size.x / 800.0 - scale).abs() < 1e-12);
        assert!((size.y / 600.0 - scale).abs() < 1e-12);
        assert!(fitted.min.cmple(original.min).all() && fitted.max.cmpge(original.max).all());
    }
}
