//! Pixel checks shared by the figure and replay tests: decode a PNG and measure how
//! much is drawn on it.

use std::collections::HashSet;
use std::path::Path;

/// What a decoded image holds.
pub struct ImageStats {
    /// Width (px).
    pub width: u32,
    /// Height (px).
    pub height: u32,
    /// Distinct RGB colours.
    pub distinct_colours: usize,
    /// Fraction of pixels that are not near-white.
    pub inked_fraction: f64,
}

/// Decodes the PNG at `path` (panics with the path if it does not decode) and measures
/// the rectangle `region` = `(x, y, width, height)`, or the whole image.
pub fn png_stats(path: &Path, region: Option<(u32, u32, u32, u32)>) -> ImageStats {
    let image = decode(path);
    let (x0, y0, w, h) = region.unwrap_or((0, 0, image.width(), image.height()));
    let mut colours = HashSet::new();
    let mut inked = 0u64;
    for y in y0..(y0 + h).min(image.height()) {
        for x in x0..(x0 + w).min(image.width()) {
            let p = image.get_pixel(x, y).0;
            colours.insert(p);
            if p.iter().any(|&c| c < 235) {
                inked += 1;
            }
        }
    }
    ImageStats {
        width: image.width(),
        height: image.height(),
        distinct_colours: colours.len(),
        inked_fraction: inked as f64 / (w as f64 * h as f64),
    }
}

/// Number of pixels within `tolerance` (per channel) of `rgb`.
pub fn pixels_near(path: &Path, rgb: (u8, u8, u8), tolerance: u8) -> usize {
    let target = [rgb.0, rgb.1, rgb.2];
    decode(path)
        .pixels()
        .filter(|p| {
            p.0.iter()
                .zip(target)
                .all(|(&c, t)| c.abs_diff(t) <= tolerance)
        })
        .count()
}

fn decode(path: &Path) -> image::RgbImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{} does not decode as an image: {e}", path.display()))
        .to_rgb8()
}
