//! The result pages: self-contained HTML files that open from `file://` with no network.
//!
//! - [`experiment_pages`]: `index.html` of an experiment's output folder (summary table from
//!   `summary.json`, the figures, the settings, one row per trial linking to its replay) and
//!   the replays under `replay/` (wheeled: one page per trial and task with every setup of that
//!   trial side by side; hand: one page per trial and setup).
//! - [`sweep_page`]: `index.html` of a sweep folder (the table of `sweep.csv`, the figure, a
//!   link to every point's page).
//! - [`signal_page`]: the signal viewer of one or more result CSVs (`master simulate --report`,
//!   `master report`).
//!
//! Browsers refuse `fetch` of local files, so every page carries its data in a `<script
//! type="application/json">` block; the script and style are this project's files
//! (`page.css`, `player.js` with `replay.js` or `hand.js`, `viewer.js`), compiled in with
//! `include_str!`. A page is derived only from the folder's files (never a time, a host or an
//! absolute path), so a merged run's pages are byte for byte those of a one-process run.

mod csvdata;
mod experiment;
mod html;
mod replay;
mod viewer;

pub use csvdata::CsvData;
pub use experiment::{experiment_pages, sweep_page};
pub use viewer::{report_csvs, signal_page, ViewerRun};
