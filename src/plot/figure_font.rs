//! The bundled font (DejaVu Sans), registered with plotters so that text renders the
//! same on every machine without system font libraries.

use std::sync::OnceLock;

use plotters::style::FontStyle;

/// DejaVu Sans, Bitstream Vera licence (see `assets/fonts/DejaVuSans-LICENSE.txt`).
static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// The family name every figure asks for.
pub const FONT_FAMILY: &str = "sans-serif";

/// Registers the bundled font as [`FONT_FAMILY`]; later calls do nothing.
pub fn register_bundled_font() {
    static REGISTERED: OnceLock<()> = OnceLock::new();
    REGISTERED.get_or_init(|| {
        // Only the regular face is bundled; plotters falls back to it for bold and italic.
        if plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, DEJAVU_SANS).is_err() {
            panic!("the bundled DejaVu Sans is a valid TrueType font");
        }
    });
}
