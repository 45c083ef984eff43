//! Ready-made cases: commands that are sugar over case files (pedestrian,
//! occupant) and standard test set-ups (the Part 572 certification tests).

pub mod case_report;
pub mod certification;
pub mod occupant;
pub mod occupant_report;
pub mod occupant_results;
pub mod padding;
pub mod pedestrian;
pub mod pedestrian_report;
pub mod pedestrian_results;
pub mod plots;
pub mod results;
pub mod run;
