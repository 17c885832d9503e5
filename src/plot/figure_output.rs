//! Writing one figure as PNG, SVG or both, from a single drawing routine.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::{
    BitMapBackend, DrawingArea, DrawingAreaErrorKind, DrawingBackend, IntoDrawingArea, SVGBackend,
};

use super::figure_font::register_bundled_font;
use super::plot_error::PlotError;

/// Which image files to write.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum FigureFormat {
    /// PNG only.
    #[default]
    Png,
    /// SVG only.
    Svg,
    /// PNG and SVG.
    Both,
}

impl FigureFormat {
    /// The file extensions this format writes.
    pub fn extensions(self) -> &'static [&'static str] {
        match self {
            FigureFormat::Png => &["png"],
            FigureFormat::Svg => &["svg"],
            FigureFormat::Both => &["png", "svg"],
        }
    }
}

/// A drawing failure, reduced to its message so that one error type serves every
/// backend.
#[derive(Debug)]
pub struct DrawFailure(pub String);

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for DrawFailure {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        DrawFailure(e.to_string())
    }
}

/// A figure that can draw itself on any plotters backend.
pub trait Figure {
    /// File name without extension, e.g. `trajectory`.
    fn file_stem(&self) -> &'static str;
    /// Size in pixels.
    fn size(&self) -> (u32, u32);
    /// Draws the whole figure on `root`, which has [`Figure::size`].
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), DrawFailure>;
}

/// Writes `figure` into `dir` in `format`; returns the files written.
pub fn write_figure(
    figure: &impl Figure,
    dir: &Path,
    format: FigureFormat,
) -> Result<Vec<PathBuf>, PlotError> {
    write_figure_as(figure, dir, figure.file_stem(), format)
}

/// [`write_figure`] under the file name `stem` instead of the figure's own.
pub fn write_figure_as(
    figure: &impl Figure,
    dir: &Path,
    stem: &str,
    format: FigureFormat,
) -> Result<Vec<PathBuf>, PlotError> {
    register_bundled_font();
    let mut written = Vec::new();
    for extension in format.extensions() {
        let path = dir.join(format!("{stem}.{extension}"));
        let failure = |e: DrawFailure| PlotError::Draw {
            path: path.clone(),
            message: e.0,
        };
        if *extension == "png" {
            let root = BitMapBackend::new(&path, figure.size()).into_drawing_area();
            figure.draw(&root).map_err(failure)?;
            root.present().map_err(|e| failure(e.into()))?;
        } else {
            let root = SVGBackend::new(&path, figure.size()).into_drawing_area();
            figure.draw(&root).map_err(failure)?;
            root.present().map_err(|e| failure(e.into()))?;
        }
        written.push(path);
    }
    Ok(written)
}
