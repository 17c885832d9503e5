//! Where a ray from outside first meets an obstacle: closed form for circles, ellipses,
//! rectangles, capsules and polygons, Newton's method for superellipses.

use glam::DVec2;

use super::obstacle::Obstacle;
use super::shape::Shape;
use super::superellipse::Superellipse;

/// Newton's last step on a superellipse hit, in the ray parameter (m for a unit
/// direction); convergence is quadratic, so the error left is far smaller.
pub const SUPERELLIPSE_RAY_TOLERANCE: f64 = 1e-12;

impl Obstacle {
    /// The distance `t` in `[0, max_distance]` at which the ray `origin + t direction`
    /// (`direction` a unit vector) first meets the obstacle's boundary, if it does.
    ///
    /// `origin` must be outside the obstacle. Hits are exact up to rounding, except on
    /// superellipses, where the root is found to [`SUPERELLIPSE_RAY_TOLERANCE`].
    pub fn ray_distance(&self, origin: DVec2, direction: DVec2, max_distance: f64) -> Option<f64> {
        let inverse = DVec2::new(self.rotation.x, -self.rotation.y);
        let o = self.to_local(origin);
        let d = inverse.rotate(direction);
        let t = match &self.shape {
            Shape::Circle(c) => disk_entry(o, d, c.radius),
            Shape::Ellipse(e) => {
                // The map x -> x / semi_axes turns the ellipse into the unit circle and
                // keeps the ray parameter.
                let s = e.semi_axes;
                quadratic_entry(o / s, d / s)
            }
            Shape::Rectangle(r) => box_entry(o, d, r.half_extents).map(|(t, _)| t),
            Shape::Capsule(c) => {
                let end = DVec2::new(c.half_length, 0.0);
                [
                    box_entry(o, d, DVec2::new(c.half_length, c.radius)).map(|(t, _)| t),
                    disk_entry(o - end, d, c.radius),
                    disk_entry(o + end, d, c.radius),
                ]
                .into_iter()
                .flatten()
                .reduce(f64::min)
            }
            Shape::Polygon(p) => polygon_entry(o, d, p.vertices()),
            Shape::Superellipse(s) => superellipse_entry(s, o, d, max_distance),
        }?;
        (t <= max_distance).then_some(t)
    }
}

/// First `t >= 0` with `|o + t d| = r`.
fn disk_entry(o: DVec2, d: DVec2, r: f64) -> Option<f64> {
    quadratic_entry(o / r, d / r)
}

/// First `t >= 0` with `|o + t d| = 1`, for `o` outside the unit circle.
fn quadratic_entry(o: DVec2, d: DVec2) -> Option<f64> {
    let a = d.length_squared();
    let b = o.dot(d);
    let c = o.length_squared() - 1.0;
    if b >= 0.0 && c > 0.0 {
        return None; // pointing away from a circle it is outside of
    }
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    // The smaller root, in the form that does not cancel: t = c / (-b + sqrt(disc)).
    let t = c / (-b + disc.sqrt());
    Some(t.max(0.0))
}

/// The parameter interval `[t_in, t_out]` of the ray inside the box `|x| <= h`, with
/// `t_in >= 0`, if the ray meets it.
fn box_entry(o: DVec2, d: DVec2, h: DVec2) -> Option<(f64, f64)> {
    let mut t_in = 0.0f64;
    let mut t_out = f64::INFINITY;
    for (o, d, h) in [(o.x, d.x, h.x), (o.y, d.y, h.y)] {
        if d == 0.0 {
            if o.abs() > h {
                return None;
            }
            continue;
        }
        let (a, b) = ((-h - o) / d, (h - o) / d);
        t_in = t_in.max(a.min(b));
        t_out = t_out.min(a.max(b));
    }
    (t_in <= t_out).then_some((t_in, t_out))
}

/// First `t >= 0` at which the ray enters a convex polygon with counter-clockwise
/// vertices (Cyrus-Beck clipping against every edge's half-plane).
fn polygon_entry(o: DVec2, d: DVec2, vertices: &[DVec2]) -> Option<f64> {
    let n = vertices.len();
    let mut t_in = 0.0f64;
    let mut t_out = f64::INFINITY;
    for i in 0..n {
        let a = vertices[i];
        let edge = vertices[(i + 1) % n] - a;
        // Outward normal of a counter-clockwise edge.
        let normal = DVec2::new(edge.y, -edge.x);
        let distance = normal.dot(o - a); // > 0 outside this edge
        let rate = normal.dot(d);
        if rate == 0.0 {
            if distance > 0.0 {
                return None;
            }
            continue;
        }
        let t = -distance / rate;
        if rate < 0.0 {
            t_in = t_in.max(t);
        } else {
            t_out = t_out.min(t);
        }
        if t_in > t_out {
            return None;
        }
    }
    Some(t_in)
}

/// First `t` in `[0, max_distance]` with `|x/a|^n + |y/b|^n = 1` on the ray.
///
/// The level function `F(t) - 1` along the ray is convex (the shape is convex) and at
/// least 0 where the ray enters the bounding box. Newton's method from there never
/// overshoots the first root of a convex function it approaches from the left (the
/// tangent lies below the graph), so every iterate is outside the shape; the ray misses
/// when an iterate finds the function rising, or leaves the box, before the root.
fn superellipse_entry(s: &Superellipse, o: DVec2, d: DVec2, max_distance: f64) -> Option<f64> {
    let (t0, t1) = box_entry(o, d, s.semi_axes)?;
    let t1 = t1.min(max_distance);
    if t0 > t1 {
        return None;
    }
    let n = s.exponent;
    let z0 = o / s.semi_axes;
    let dz = d / s.semi_axes;
    // F(t) - 1 and F'(t), sharing the powers: |z|^n = |z|^(n-1) |z|.
    let level_and_slope = |t: f64| {
        let z = z0 + t * dz;
        let a = z.abs();
        let (px, py) = (a.x.powf(n - 1.0), a.y.powf(n - 1.0));
        (
            px * a.x + py * a.y - 1.0,
            n * (px.copysign(z.x) * dz.x + py.copysign(z.y) * dz.y),
        )
    };
    let mut t = t0;
    for _ in 0..SUPERELLIPSE_MAX_ITERATIONS {
        let (f, slope) = level_and_slope(t);
        if f <= 0.0 {
            return Some(t);
        }
        if slope >= 0.0 {
            return None; // the level rises from above the boundary: no root ahead
        }
        let step = -f / slope;
        let next = t + step;
        if next > t1 {
            return None;
        }
        if step <= SUPERELLIPSE_RAY_TOLERANCE {
            return Some(next);
        }
        t = next;
    }
    // Only a ray grazing the boundary converges this slowly (a double root): it touches.
    Some(t)
}

/// Iteration cap of the superellipse hit: Newton converges quadratically except on a
/// grazing ray, where it still gains a bit per pass.
const SUPERELLIPSE_MAX_ITERATIONS: usize = 64;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Capsule, Circle, ConvexPolygon, Ellipse, Rectangle};

    fn assert_hit(o: &Obstacle, origin: DVec2, direction: DVec2, expected: Option<f64>) {
        let got = o.ray_distance(origin, direction.normalize(), 100.0);
        match (got, expected) {
            (Some(g), Some(e)) => assert!((g - e).abs() < 1e-10, "{g} vs {e}"),
            (None, None) => {}
            _ => panic!("{got:?} vs {expected:?}"),
        }
    }

    #[test]
    fn rays_meet_each_flat_and_round_shape_where_expected() {
        let circle = Obstacle::new(Shape::Circle(Circle { radius: 1.0 }), DVec2::ZERO, 0.0);
        assert_hit(&circle, DVec2::new(-3.0, 0.0), DVec2::X, Some(2.0));
        assert_hit(&circle, DVec2::new(-3.0, 0.0), -DVec2::X, None);
        assert_hit(&circle, DVec2::new(-3.0, 1.5), DVec2::X, None);
        let ellipse = Obstacle::new(
            Shape::Ellipse(Ellipse {
                semi_axes: DVec2::new(2.0, 1.0),
            }),
            DVec2::new(1.0, 1.0),
            std::f64::consts::FRAC_PI_2,
        );
        // Rotated a quarter turn: the long axis is vertical.
        assert_hit(&ellipse, DVec2::new(1.0, -3.0), DVec2::Y, Some(2.0));
        assert_hit(&ellipse, DVec2::new(-3.0, 1.0), DVec2::X, Some(3.0));
        let rect = Obstacle::new(
            Shape::Rectangle(Rectangle {
                half_extents: DVec2::new(1.0, 0.5),
            }),
            DVec2::ZERO,
            0.0,
        );
        assert_hit(&rect, DVec2::new(0.3, 2.0), -DVec2::Y, Some(1.5));
        assert_hit(
            &rect,
            DVec2::new(3.0, 3.0),
            DVec2::new(-1.0, -1.0),
            Some(2.5 * 2f64.sqrt()),
        );
        let capsule = Obstacle::new(
            Shape::Capsule(Capsule {
                half_length: 1.0,
                radius: 0.5,
            }),
            DVec2::ZERO,
            0.0,
        );
        assert_hit(&capsule, DVec2::new(3.0, 0.0), -DVec2::X, Some(1.5));
        assert_hit(&capsule, DVec2::new(0.0, 2.0), -DVec2::Y, Some(1.5));
        let (poly, center) = ConvexPolygon::from_world_vertices(&[
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(0.0, 2.0),
        ])
        .unwrap();
        let tri = Obstacle::new(Shape::Polygon(poly), center, 0.0);
        assert_hit(
            &tri,
            DVec2::new(3.0, 3.0),
            DVec2::new(-1.0, -1.0),
            Some(2f64.sqrt() * 2.0),
        );
        assert_hit(&tri, DVec2::new(-1.0, 0.5), DVec2::X, Some(1.0));
        assert_hit(&tri, DVec2::new(-1.0, 2.5), DVec2::X, None);
    }

    #[test]
    fn superellipse_hits_lie_on_the_boundary() {
        let s = Superellipse {
            semi_axes: DVec2::new(1.5, 1.0),
            exponent: 4.0,
        };
        let o = Obstacle::new(Shape::Superellipse(s), DVec2::new(0.5, -0.2), 0.3);
        for i in 0..360 {
            let origin = o.center + 3.0 * DVec2::from_angle(i as f64 * 0.0175);
            for j in -20..=20 {
                let dir = (o.center - origin).normalize();
                let dir = DVec2::from_angle(j as f64 * 0.03).rotate(dir);
                if let Some(t) = o.ray_distance(origin, dir, 10.0) {
                    let p = o.to_local(origin + t * dir);
                    assert!((s.level(p) - 1.0).abs() < 1e-9, "{}", s.level(p));
                    // Nothing nearer along the ray is inside.
                    assert!(!o.contains(origin + (t - 1e-9) * dir));
                }
            }
        }
        // Straight through the centre along the long axis.
        assert_hit(
            &o,
            o.center - 3.0 * DVec2::from_angle(0.3),
            DVec2::from_angle(0.3),
            Some(1.5),
        );
    }
}
