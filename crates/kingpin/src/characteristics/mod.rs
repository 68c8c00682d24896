//! `analyze` and `compare`: the characteristics of tyres on the same sweeps (peaks,
//! stiffnesses, sensitivities, trail), the differences to the first, the ranking by weighted
//! criteria, and their JSON, text and reports.

mod rank;
mod report;
mod run;
mod spec;
mod text;

pub use rank::*;
pub(crate) use report::{ranking_section, sections};
pub use run::*;
pub use spec::*;
pub use text::*;
