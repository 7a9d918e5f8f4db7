//! Output formats, fonts and rendering to a file.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::register_font;

use super::*;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Format {
    Svg,
    Png,
}

pub(super) fn format_of(path: &Path) -> Result<Format, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("svg") => Ok(Format::Svg),
        Some("png") => Ok(Format::Png),
        _ => Err(format!(
            "cannot plot to {}: the file name must end in .svg or .png",
            show_path(path)
        )),
    }
}

/// Checks before a long run that a plot can go to `path`: a known extension and an
/// existing folder.
pub fn check_target(path: &Path) -> Result<(), String> {
    format_of(path)?;
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => Err(format!(
            "cannot plot to {}: the folder {} does not exist",
            show_path(path),
            show_path(dir)
        )),
        _ => Ok(()),
    }
}

pub(super) const FONT_PATHS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
];
pub(super) const NO_FONT: &str = "PNG output needs a TrueType font: install fonts-dejavu-core (apt) or set DOGFIGHT_FONT, or write .svg";

/// plotters keeps registered fonts for the life of the process, so the lookup runs once.
pub(super) static FONT: OnceLock<Result<(), String>> = OnceLock::new();

pub(super) fn ensure_font() -> Result<(), String> {
    FONT.get_or_init(load_font).clone()
}

pub(super) fn prepare_text(format: Format) -> Result<(), String> {
    match format {
        Format::Png => ensure_font(),
        // A font only sharpens the text-width estimates of an SVG's layout.
        Format::Svg => {
            let _ = ensure_font();
            Ok(())
        }
    }
}

pub(super) fn load_font() -> Result<(), String> {
    // An explicit DOGFIGHT_FONT wins and is not second-guessed: falling back to another font
    // would hide a typo in the variable.
    let (path, bytes) = match std::env::var_os("DOGFIGHT_FONT").filter(|v| !v.is_empty()) {
        Some(p) => {
            let p = PathBuf::from(p);
            let bytes = std::fs::read(&p).map_err(|e| {
                format!(
                    "PNG output needs a TrueType font: DOGFIGHT_FONT={} cannot be read ({}); \
                     point it at a .ttf file, unset it, or write .svg",
                    show_path(&p),
                    one_line(&e.to_string())
                )
            })?;
            (p, bytes)
        }
        None => FONT_PATHS
            .iter()
            .find_map(|p| std::fs::read(p).ok().map(|b| (PathBuf::from(p), b)))
            .ok_or_else(|| NO_FONT.to_string())?,
    };
    register_font(FAMILY, FontStyle::Normal, leak(bytes)).map_err(|_| {
        format!(
            "PNG output needs a TrueType font: {} is not a TrueType or OpenType font; \
             set DOGFIGHT_FONT to one, or write .svg",
            show_path(&path)
        )
    })?;
    if let Some(bold) = bold_sibling(&path)
        && let Ok(bytes) = std::fs::read(bold)
    {
        // Without a bold face plotters falls back to the normal one; only titles lose weight.
        let _ = register_font(FAMILY, FontStyle::Bold, leak(bytes));
    }
    Ok(())
}

/// plotters wants `&'static` font bytes; they are read once per process (see [`FONT`]).
pub(super) fn leak(bytes: Vec<u8>) -> &'static [u8] {
    Box::leak(bytes.into_boxed_slice())
}

pub(super) fn bold_sibling(path: &Path) -> Option<PathBuf> {
    let stem = path.file_stem()?.to_str()?;
    let ext = path.extension()?.to_str()?;
    Some(path.with_file_name(format!("{stem}-Bold.{ext}")))
}

/// A figure that can be drawn on any plotters backend, so one drawing routine serves SVG
/// and PNG.
pub(super) trait Figure {
    fn size(&self) -> (u32, u32);
    /// `format` matters only where plotters' two backends draw differently (thick lines).
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        format: Format,
    ) -> Result<(), String>;
}

pub(super) fn render<F: Figure>(path: &Path, format: Format, figure: &F) -> Result<(), String> {
    let (w, h) = figure.size();
    let (w, h) = (w.clamp(200, MAX_SIDE), h.clamp(200, MAX_SIDE));
    match format {
        Format::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
                root.fill(&WHITE).map_err(draw_err)?;
                figure.draw(&root, format)?;
                root.present().map_err(draw_err)?;
            }
            std::fs::write(path, svg).map_err(|e| write_err(path, e))
        }
        Format::Png => {
            // Drawing into memory first means a failed drawing never leaves a half-made file
            // (the file backend saves itself when dropped).
            let mut pixels = vec![0u8; w as usize * h as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
                root.fill(&WHITE).map_err(draw_err)?;
                figure.draw(&root, format)?;
                root.present().map_err(draw_err)?;
            }
            // The encoder's own errors carry Rust's debug text: find out first, with the
            // operating system's words, whether the file can be written at all.
            std::fs::File::create(path).map_err(|e| write_err(path, e))?;
            let mut file = BitMapBackend::new(path, (w, h));
            file.blit_bitmap((0, 0), (w, h), &pixels)
                .map_err(draw_err)?;
            file.present()
                .map_err(|_| write_err(path, "the PNG encoder could not write it"))
        }
    }
}

pub(super) fn draw_err<E: std::fmt::Display>(e: E) -> String {
    // plotters' errors print their inner error's debug form; keep only the first part.
    let text = e.to_string();
    let cut = text.find(['(', '{']).unwrap_or(text.len());
    one_line(&format!("drawing the plot failed: {}", text[..cut].trim()))
}

pub(super) fn write_err<E: std::fmt::Display>(path: &Path, e: E) -> String {
    one_line(&format!("cannot write {}: {e}", show_path(path)))
}

pub(super) fn one_line(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_debug().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

pub(super) fn show_path(path: &Path) -> String {
    one_line(&path.display().to_string())
}

pub(super) fn quoted(label: &str) -> String {
    format!("\"{}\"", one_line(label))
}
