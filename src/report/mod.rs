//! Output files: channel time histories as CSV, raw and CFC-filtered (described in
//! `channels.json`, exported as ISO-MME), line plots and the
//! kinematics filmstrip as PNG, the injury summary as CSV and terminal
//! table, and the report page `report.html` with its animated view — all
//! written atomically.

mod animation;
mod atomic;
mod canvas;
pub mod channel_info;
mod channels_csv;
mod channels_filtered;
mod error;
pub mod folder;
mod gltf;
mod heatmap;
mod html;
mod impact_map;
pub mod iso_mme;
mod kinematics;
mod kinematics_draw;
mod plot;
mod plot_draw;
pub mod projection;
mod summary;

pub use animation::animation_json;
pub use atomic::write_atomically;
pub(crate) use canvas::{render_png, Area, FONT};
pub use channel_info::ChannelList;
pub use channels_csv::write_channels;
pub use channels_filtered::{filter_channels, FilterError};
pub use error::ReportError;
pub use gltf::write_glb;
pub use heatmap::{write_heatmap_png, HeatMap};
pub use html::{escape, render_html, write_html, Cell, Figure, Page, Section};
pub use impact_map::{write_impact_map_png, ImpactMap, MapCell, Swatch};
pub use kinematics::{
    write_kinematics_png, Event, PlacedSurface, Scene, Snapshot, SnapshotRecorder, WorldShape,
    SNAPSHOT_INTERVAL, TOUCH_N,
};
pub use plot::{write_grid_png, write_png, Corridor, Limit, Plot, Series, Shade, PLOT_SIZE};
pub use summary::{
    aligned, exact_time, format_table, short, write_events_csv, write_summary_csv, SummaryRow,
    SUMMARY_COLUMNS,
};
