//! A report for every preset has no empty or misleading figure (issue 11, items 9-13): every
//! inline figure draws data, no heading says "gait gait", and a figure that cannot be drawn is
//! replaced by a sentence saying why.

use std::path::PathBuf;
use std::process::Command;

fn ambler(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ambler")).args(args).output().expect("runs")
}

/// Every built-in model, from `ambler models`.
fn models() -> Vec<String> {
    let o = ambler(&["models"]);
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .filter(|l| l.chars().next().is_some_and(|c| c.is_ascii_lowercase()))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect()
}

/// The inline `<figure>` blocks of a page, with their captions.
fn figures(html: &str) -> Vec<(String, String)> {
    html.split("<figure>")
        .skip(1)
        .map(|f| {
            let body = f.split("</figure>").next().unwrap_or("");
            let caption = body
                .split("<figcaption>")
                .nth(1)
                .and_then(|c| c.split("</figcaption>").next())
                .unwrap_or("")
                .to_string();
            (caption, body.to_string())
        })
        .collect()
}

/// Whether a figure draws any data: a line with at least two points, a marker, or map cells.
fn draws_data(svg: &str) -> bool {
    let series_drawn = svg.split("class=\"series\"").skip(1).any(|g| {
        let group = g.split("</g>").next().unwrap_or("");
        group.contains("<circle") || group.contains(" L ") || group.contains(" L")
    });
    series_drawn || svg.contains("class=\"cell\"") || svg.contains("class=\"cells\"")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ambler-issue11-reports-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn every_preset_report_draws_every_figure() {
    let models = models();
    assert!(models.len() >= 13, "models: {models:?}");
    let mut problems = Vec::new();
    for m in &models {
        let dir = scratch(m);
        let o = ambler(&["report", m, "--steps", "3", "--out", dir.to_str().unwrap()]);
        if !o.status.success() {
            problems.push(format!("{m}: report failed: {}", String::from_utf8_lossy(&o.stderr)));
            continue;
        }
        let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        if html.contains("gait gait") {
            problems.push(format!("{m}: the report says 'gait gait'"));
        }
        for (caption, svg) in figures(&html) {
            if !draws_data(&svg) {
                problems.push(format!("{m}: figure '{caption}' draws no data"));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
