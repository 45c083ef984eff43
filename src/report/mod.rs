//! Output files: channel time histories as CSV, line plots and kinematics
//! figures as PNG, the injury summary as CSV and terminal table — all
//! written atomically.

mod atomic;
mod canvas;
mod channels_csv;
mod error;
mod heatmap;
mod kinematics;
mod kinematics_draw;
mod plot;
mod plot_draw;
pub mod projection;
mod summary;

pub use atomic::write_atomically;
pub use channels_csv::write_channels;
pub use error::ReportError;
pub use heatmap::{write_heatmap_png, HeatMap};
pub use kinematics::{
    write_kinematics_png, PlacedSurface, Snapshot, SnapshotRecorder, WorldShape, KINEMATICS_SIZE,
    SNAPSHOT_INTERVAL,
};
pub use plot::{write_grid_png, write_png, Corridor, Limit, Plot, Series, Shade, PLOT_SIZE};
pub use summary::{format_table, write_summary_csv, SummaryRow, SUMMARY_COLUMNS};
