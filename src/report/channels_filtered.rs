//! `channels_filtered.csv`: every column of channels.csv at the SAE J211-1
//! class `channels.json` gives it — each channel filtered alone, resultants
//! recombined from their filtered components, channels without a class
//! copied — on the same time column.

use super::channel_info::{cfc_of, ChannelList};
use crate::signal::{CfcFilter, Signal, SignalError};
use crate::simulate::Channels;

/// Why the channels could not be filtered.
#[derive(Debug, thiserror::Error)]
pub enum FilterError {
    /// The description does not fit the channels.
    #[error("channels.json describes {described} columns, channels.csv has {columns}")]
    Columns { described: usize, columns: usize },
    /// A channel could not be filtered at its class.
    #[error("channel '{name}': {source}")]
    Channel { name: String, source: SignalError },
}

/// The channels filtered as `list` describes them (same names and times).
pub fn filter_channels(channels: &Channels, list: &ChannelList) -> Result<Channels, FilterError> {
    let n = channels.names.len();
    if list.channels.len() != n {
        return Err(FilterError::Columns {
            described: list.channels.len(),
            columns: n,
        });
    }
    let rows = &channels.rows;
    let dt = match rows.as_slice() {
        [a, b, ..] => b[0] - a[0],
        _ => 0.0,
    };
    let column = |k: usize| {
        Signal::new(
            rows.first().map_or(0.0, |r| r[0]),
            dt,
            rows.iter().map(|r| r[k]).collect(),
        )
    };
    let fail = |k: usize| {
        let name = list.channels[k].name.clone();
        move |source| FilterError::Channel { name, source }
    };
    let mut out: Vec<Vec<f64>> = Vec::with_capacity(n);
    for (k, c) in list.channels.iter().enumerate() {
        let values = match c.cfc.and_then(cfc_of) {
            Some(cfc) if c.resultant_of.is_none() => {
                CfcFilter::new(cfc)
                    .apply(&column(k))
                    .map_err(fail(k))?
                    .values
            }
            _ => column(k).values,
        };
        out.push(values);
    }
    for (k, c) in list.channels.iter().enumerate() {
        let Some(parts) = &c.resultant_of else {
            continue;
        };
        let part = |name: &String| {
            let j = list.channels.iter().position(|c| &c.name == name);
            j.map(|j| Signal::new(0.0, dt, out[j].clone()))
                .ok_or(SignalError::NoComponents)
        };
        let parts = parts
            .iter()
            .map(part)
            .collect::<Result<Vec<_>, _>>()
            .map_err(fail(k))?;
        out[k] = Signal::resultant(&parts).map_err(fail(k))?.values;
    }
    Ok(Channels {
        names: channels.names.clone(),
        rows: (0..rows.len())
            .map(|i| out.iter().map(|c| c[i]).collect())
            .collect(),
        settled: channels.settled,
        peaks: channels.peaks.clone(),
    })
}
