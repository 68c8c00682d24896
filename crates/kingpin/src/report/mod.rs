//! The report builders of every job, beside each other: what each report shows. How a report is
//! drawn (charts, HTML, PNG) is `kingpin-report`'s.

pub mod fit;
