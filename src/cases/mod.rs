//! Ready-made cases: commands that are sugar over case files (pedestrian)
//! and standard test set-ups (the Part 572 certification tests).

pub mod certification;
pub mod padding;
pub mod pedestrian;
pub mod pedestrian_report;
pub mod pedestrian_results;
pub mod results;
