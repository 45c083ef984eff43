//! report.html in headless Chromium: each kind of page (pedestrian,
//! occupant, run, study, certify, manoeuvre) loads without script errors; on the pages
//! with an animated view the slider moves the view, and the screenshot shows
//! the bodies where channels.csv puts them (the head CG marker within a pixel
//! of the recorded head_cg channel). Skipped, with a message, when Chromium
//! is not installed (`.ci/run` installs it).

use std::path::{Path, PathBuf};
use std::process::Command;

/// The Chromium binary, if there is one.
fn chromium() -> Option<PathBuf> {
    let names = ["chromium", "chromium-browser", "google-chrome"];
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .flat_map(|d| names.iter().map(move |n| d.join(n)))
            .find(|p| p.is_file())
    })
}

const WINDOW: (u32, u32) = (1500, 3200);

fn browser(chromium: &Path, extra: &[String], url: &str) -> (String, String) {
    let out = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=3000",
            &format!("--window-size={},{}", WINDOW.0, WINDOW.1),
        ])
        .args(extra)
        .arg(url)
        .output()
        .expect("chromium runs");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The text of the element `<tag id="id" …>…</tag>` in the dumped DOM.
fn element_text<'a>(dom: &'a str, tag: &str, id: &str) -> Option<&'a str> {
    let start = dom.find(&format!("id=\"{id}\""))?;
    let open_end = start + dom[start..].find('>')? + 1;
    let close = open_end + dom[open_end..].find(&format!("</{tag}>"))?;
    Some(&dom[open_end..close])
}

/// The head CG at `time` from channels.csv: (x, y, z), m.
fn head_cg(dir: &Path, time: f64) -> [f64; 3] {
    let mut r = csv::Reader::from_path(dir.join("channels.csv")).unwrap();
    let header = r.headers().unwrap().clone();
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let (cx, cy, cz) = (
        col("head_cg_x (m)"),
        col("head_cg_y (m)"),
        col("head_cg_z (m)"),
    );
    let row = r
        .records()
        .map(|r| r.unwrap())
        .min_by(|a, b| {
            let d = |r: &csv::StringRecord| (r[0].parse::<f64>().unwrap() - time).abs();
            d(a).total_cmp(&d(b))
        })
        .unwrap();
    [cx, cy, cz].map(|c| row[c].parse().unwrap())
}

/// Loads `page` and checks that its scripts ran without errors; returns the DOM.
fn check_plain_page(chromium: &Path, page: &Path) -> String {
    let url = format!("file://{}", page.display());
    let (dom, log) = browser(chromium, &["--dump-dom".into()], &url);
    assert!(
        !log.contains("Uncaught") && !log.contains(":ERROR:CONSOLE"),
        "{}: console errors:\n{log}",
        page.display()
    );
    let errors = element_text(&dom, "pre", "page-errors").expect("the error box");
    assert!(
        errors.trim().is_empty(),
        "{}: page errors: {errors}",
        page.display()
    );
    dom
}

/// Loads `dir/report.html` at `time`, checks it and returns the time shown.
fn check_page(chromium: &Path, dir: &Path, time: f64) -> f64 {
    let url = format!("file://{}#t={time}", dir.join("report.html").display());
    let (dom, log) = browser(chromium, &["--dump-dom".into()], &url);
    assert!(
        !log.contains("Uncaught") && !log.contains(":ERROR:CONSOLE"),
        "console errors:\n{log}"
    );
    let errors = element_text(&dom, "pre", "page-errors").expect("the error box");
    assert!(errors.trim().is_empty(), "page errors: {errors}");
    let probe: serde_json::Value = serde_json::from_str(
        &element_text(&dom, "pre", "viewer-probe")
            .expect("the viewer ran")
            .replace("&amp;", "&"),
    )
    .unwrap();
    let shown = probe["time"].as_f64().unwrap();
    assert!(
        (shown - time).abs() <= 0.0005 + 1e-9,
        "slider moved to {shown} s, asked {time} s"
    );
    // The head CG marker of each view within a pixel of channels.csv.
    let scale = probe["scale"].as_f64().unwrap();
    let p = head_cg(dir, shown);
    let screenshot = dir.join("screenshot.png");
    browser(
        chromium,
        &[format!("--screenshot={}", screenshot.display())],
        &url,
    );
    let img = image::open(&screenshot).unwrap().to_rgb8();
    for (view, (a, b)) in [("side", (0, 2)), ("front", (1, 2)), ("top", (0, 1))] {
        let v = &probe["views"][view];
        let f = |k: &str, i: usize| v[k][i].as_f64().unwrap();
        let expected = ((p[a] - f("lo", 0)) * scale, (f("hi", 1) - p[b]) * scale);
        let marker = &v["markers"]["head_cg"];
        let drawn = (
            marker[0].as_f64().expect("a head_cg marker"),
            marker[1].as_f64().expect("a head_cg marker"),
        );
        assert!(
            (drawn.0 - expected.0).abs() <= 1.0 && (drawn.1 - expected.1).abs() <= 1.0,
            "{view}: head CG drawn at {drawn:?}, channels.csv puts it at {expected:?}"
        );
        // On the screenshot: the marker's magenta at that pixel, and bodies drawn.
        let (left, top) = (v["left"].as_f64().unwrap(), v["top"].as_f64().unwrap());
        let (px, py) = ((left + drawn.0) as u32, (top + drawn.1) as u32);
        assert!(py < WINDOW.1, "{view} view below the screenshot ({py} px)");
        let magenta = (px - 1..=px + 1)
            .flat_map(|x| (py - 1..=py + 1).map(move |y| (x, y)))
            .any(|(x, y)| {
                let c = img.get_pixel(x, y).0;
                c[0] > 200 && c[1] < 40 && c[2] > 200
            });
        assert!(
            magenta,
            "{view}: no head CG marker at ({px}, {py}) on the screenshot"
        );
        let body = (0..400)
            .flat_map(|dx| (0..400).map(move |dy| (dx, dy)))
            .filter(|&(dx, dy)| {
                let (x, y) = (left as u32 + dx, top as u32 + dy);
                x < img.width() && y < img.height() && img.get_pixel(x, y).0 == [92, 130, 180]
            })
            .count();
        assert!(body > 500, "{view}: only {body} body-coloured pixels");
    }
    shown
}

fn run(args: &[&str], out: &Path) {
    let status = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .arg("--out")
        .arg(out)
        .status()
        .unwrap();
    assert!(status.success(), "{args:?}");
}

#[test]
fn report_pages_load_move_and_show_the_bodies_where_the_channels_put_them() {
    let Some(chromium) = chromium() else {
        println!("SKIPPED report_html: Chromium not found on PATH (install the Debian package `chromium`; .ci/run does)");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let pedestrian = dir.path().join("pedestrian");
    run(
        &["pedestrian", "--speed", "30", "--offset", "0.3"],
        &pedestrian,
    );
    // Before contact and near the head impact: the slider moves the head.
    check_page(&chromium, &pedestrian, 0.0);
    check_page(&chromium, &pedestrian, 0.087);
    let occupant = dir.path().join("occupant");
    run(
        &[
            "occupant",
            "--speed",
            "30",
            "--seat",
            "driver",
            "--belt",
            "lap-shoulder",
        ],
        &occupant,
    );
    check_page(&chromium, &occupant, 0.08);
    let drop = dir.path().join("run");
    run(&["run", "cases/examples/head_drop.toml"], &drop);
    check_page(&chromium, &drop, 0.2);
    let cert = dir.path().join("certify");
    run(&["certify", "head_drop"], &cert);
    let dom = check_plain_page(&chromium, &cert.join("head_drop/report.html"));
    assert!(dom.contains("49 CFR 572.32"));
    let study = dir.path().join("study.toml");
    std::fs::write(
        &study,
        "base = \"pedestrian\"\n[factors]\nspeed = 20\nduration = 0.08\n[padding.windshield]\nsurfaces = [\"windshield\"]\nscale = [0.5, 1.0]\n",
    )
    .unwrap();
    let out = dir.path().join("study");
    run(&["study", study.to_str().unwrap(), "--reports"], &out);
    let dom = check_plain_page(&chromium, &out.join("report.html"));
    assert!(dom.contains("href=\"runs/0/report.html\""));
    let manoeuvre = dir.path().join("manoeuvre");
    run(
        &["manoeuvre", "j-turn", "--passengers", "2", "--speed", "9"],
        &manoeuvre,
    );
    let dom = check_plain_page(&chromium, &manoeuvre.join("report.html"));
    assert!(dom.contains("lift time") && dom.contains("wheel_forces.png"));
}
