//! Writing the whole report of the 30 km/h offset pedestrian case, the run
//! itself excluded: evaluating the criteria, summary.csv, then channels.csv,
//! the PNG plots, the kinematics filmstrip and report.html (each file on its
//! own thread). DESIGN.md budget: the whole command,
//! report included, ≤ 100 ms. Run: `cargo bench --bench report`.

use criterion::{criterion_group, criterion_main, Criterion};
use injury_sim::cases::case_report::{write_case_report, CaseReport};
use injury_sim::cases::pedestrian::PedestrianCase;
use injury_sim::cases::pedestrian_report::{charts, evaluate_case, events, summary_rows};
use injury_sim::cases::run::run_case;
use injury_sim::report;
use std::path::Path;
use std::time::Duration;

fn whole_report(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let case = PedestrianCase::new(30.0, 0.3);
    let dir = tempfile::tempdir().unwrap();
    let common = root.join("cases/common/pedestrian_three_wheeler.toml");
    let recorded = run_case(&case.to_toml(&common.to_string_lossy()), dir.path()).unwrap();
    let out = dir.path();
    let mut group = c.benchmark_group("report");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(20));
    group.bench_function("pedestrian 30 km/h offset 0.3 m, whole report", |b| {
        b.iter(|| {
            let results = evaluate_case(&case, &recorded.channels).unwrap();
            let rows = summary_rows(&results);
            report::write_summary_csv(&out.join("summary.csv"), &rows).unwrap();
            write_case_report(
                out,
                CaseReport {
                    title: case.name(),
                    facts: Vec::new(),
                    rows: &rows,
                    charts: charts(&case.name(), &results),
                    recorded: &recorded,
                    events: events(&results),
                },
            )
            .unwrap();
        })
    });
    group.finish();
}

criterion_group!(benches, whole_report);
criterion_main!(benches);
