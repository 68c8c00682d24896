//! # kingpin-report
//!
//! Plots and reports. [`chart`] draws line charts as SVG (our own writer: axes with nice ticks,
//! unit labels, legends, gaps at NaN); [`html`] assembles self-contained HTML pages (charts
//! inlined, the bundled font embedded, no script or network). What each job's report shows (the
//! tyre, fit, DOE, steering, EPS, rig and study reports) is built in the `kingpin` crate's
//! `report` module; this crate only draws.
//!
//! ## What it is for, and not for
//! For reports a person reads on a laptop and numbers a script reads beside them (every chart's
//! data is written as CSV next to it). Not an interactive plotting library: no zoom, no
//! JavaScript. PNG output (feature `png`, on by default) rasterises the same SVG with resvg and
//! the bundled TrueType font.
//!
//! Why not `plotters`: its 0.3 release draws text only through system fonts (`font-kit`), which
//! a report must not depend on; SVG text in the embedded font needs no font at build time.

pub mod chart;
pub mod html;
mod png;

pub use chart::{Chart, Series};
pub use html::{Report, ReportError, Section, Table};
