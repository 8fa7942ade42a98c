//! Drawing layer of Ambler: figures, basin maps, stick-figure animations and
//! self-contained HTML reports.
//!
//! Physics-agnostic: everything takes plain numbers. Output formats are
//! hand-written SVG (stable, testable structure), PNG (the same SVG
//! rasterised by `resvg` with an embedded DejaVu Sans font, so no system
//! fonts or libraries are needed), animated GIF, and single-file HTML with
//! an inline JavaScript player.
//!
//! * [`plot`]: [`Figure`] → SVG ([`plot::to_svg`]); PNG and saving through [`Picture`].
//! * [`heatmap`]: [`CellMap`] (basins of attraction) → SVG / PNG.
//! * [`scene`]: [`Shape`], [`Frame`], [`Animation`] and the camera;
//!   [`gif::to_gif`], [`html::to_html`], [`html::save_animation`].
//! * [`report`]: [`Report`] / [`Section`] → one HTML file.
//!
//! Colours are indices into one shared [`palette`], so the same index means
//! the same colour in every output. All `save*` functions choose the format
//! by file extension and write atomically (temporary file + rename).

pub mod error;
pub mod gif;
pub mod heatmap;
pub mod html;
pub mod io;
pub mod palette;
pub mod picture;
pub mod plot;
pub mod raster;
pub mod report;
pub mod scene;
pub mod svgutil;
pub mod ticks;

pub use error::VizError;
pub use heatmap::CellMap;
pub use html::save_animation;
pub use picture::Picture;
pub use plot::{Annotation, Figure, LineStyle, Series};
pub use report::{Report, Section, html_escape, table_html};
pub use scene::{Animation, Frame, Panel, Shape};
