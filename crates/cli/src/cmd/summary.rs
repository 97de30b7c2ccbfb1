//! `lidarfuse summary`: one row per drive from the `<cloud>.report.json` files of many
//! `process` runs, and the totals, as a table, CSV or JSON. A report that cannot be read is
//! named and skipped (a counted warning), so that one broken run does not hide a fleet's day.

use std::path::{Path, PathBuf};

use serde::Serialize;
use serde_json::Value;

use crate::args::SummaryArgs;

/// One drive: what its report says.
#[derive(Clone, Debug, Default, Serialize)]
struct Row {
    /// The report file read.
    report: PathBuf,
    /// The cloud it describes (its file name) and the capture it came from.
    output: String,
    capture: String,
    /// The LiDAR's overlap with the trajectory, seconds.
    duration_s: Option<f64>,
    /// Points written.
    points: Option<u64>,
    /// Points the verdict calls survey grade, and their share of those written, percent.
    survey_points: Option<u64>,
    survey_grade_pct: Option<f64>,
    /// Spans the verdict names as not survey grade.
    spans_not_survey: Option<u64>,
    /// 5 s spans the self-consistency flags.
    flagged_spans: Option<u64>,
    /// GNSS epochs the LiDAR contradicted, left out.
    gnss_rejected: Option<u64>,
    /// Points lost (not decoded or not placed), and of how many, and their share, percent.
    lost_points: Option<u64>,
    lost_of: Option<u64>,
    lost_pct: Option<f64>,
    /// The run's wall-clock seconds, and those of its first pass (the poses) and pipeline.
    seconds: Option<f64>,
    first_pass_s: Option<f64>,
    pipeline_s: Option<f64>,
}

/// The reports' rows summed: shares weighted by points.
#[derive(Clone, Debug, Default, Serialize)]
struct Totals {
    drives: usize,
    duration_s: f64,
    points: u64,
    survey_grade_pct: Option<f64>,
    spans_not_survey: u64,
    flagged_spans: u64,
    gnss_rejected: u64,
    lost_pct: Option<f64>,
    seconds: f64,
}

/// Runs `lidarfuse summary`.
pub fn run(a: &SummaryArgs) -> anyhow::Result<()> {
    let files = report_files(&a.reports)?;
    let mut rows = Vec::new();
    let mut skipped = Vec::new();
    for f in &files {
        match read_row(f) {
            Ok(r) => rows.push(r),
            Err(e) => skipped.push(e),
        }
    }
    for e in &skipped {
        eprintln!("lidarfuse: warning: skipped {e}");
    }
    if rows.is_empty() {
        anyhow::bail!(
            "no report could be read ({} given, {} skipped)",
            files.len(),
            skipped.len()
        );
    }
    let totals = totals(&rows);
    if let Some(out) = &a.output {
        write(out, &rows, &totals)?;
    }
    if a.json {
        say!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "rows": rows,
                "totals": totals,
                "skipped": skipped,
            }))?
        );
    } else {
        print_table(&rows, &totals);
        if !skipped.is_empty() {
            say!("{} report(s) skipped (see the warnings)", skipped.len());
        }
    }
    Ok(())
}

/// The report files: each given file, and each `*.report.json` of each given folder (sorted).
fn report_files(given: &[PathBuf]) -> anyhow::Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for p in given {
        if p.is_dir() {
            let mut inside: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|e| anyhow::anyhow!("{}: {e}", p.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| f.to_string_lossy().ends_with(".report.json"))
                .collect();
            if inside.is_empty() {
                anyhow::bail!("{}: no *.report.json in this folder", p.display());
            }
            inside.sort();
            files.extend(inside);
        } else {
            files.push(p.clone());
        }
    }
    Ok(files)
}

/// A report's row, or why it cannot be read (naming the file).
fn read_row(path: &Path) -> Result<Row, String> {
    let text = super::read_text(path).map_err(|e| e.to_string())?;
    let v: Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", path.display()))?;
    if !v["points"].is_object() || !v["verdict"].is_object() {
        return Err(format!(
            "{}: not a report of `lidarfuse process` (no points or verdict)",
            path.display()
        ));
    }
    let f = |v: &Value| v.as_f64();
    let u = |v: &Value| v.as_u64();
    let points = u(&v["points"]["written"]);
    let survey_points = u(&v["verdict"]["survey_grade"]["points"]);
    Ok(Row {
        report: path.to_path_buf(),
        output: v["output"].as_str().unwrap_or_default().to_owned(),
        capture: v["capture_file"].as_str().unwrap_or_default().to_owned(),
        duration_s: f(&v["time_sync"]["overlap_s"]),
        points,
        survey_points,
        survey_grade_pct: f(&v["verdict"]["survey_grade"]["share"]).map(|s| 100.0 * s),
        spans_not_survey: u(&v["verdict"]["span_count"]),
        flagged_spans: u(&v["points"]["consistency"]["flagged_spans"]),
        gnss_rejected: u(&v["poses"]["gnss_rejected"]),
        lost_points: u(&v["lost"]["points"]),
        lost_of: u(&v["lost"]["of"]),
        lost_pct: f(&v["lost"]["share"]).map(|s| 100.0 * s),
        seconds: f(&v["seconds"]),
        first_pass_s: f(&v["seconds_by_phase"]["first pass"]),
        pipeline_s: f(&v["seconds_by_phase"]["pipeline"]),
    })
}

fn totals(rows: &[Row]) -> Totals {
    let sum_u = |g: fn(&Row) -> Option<u64>| rows.iter().filter_map(g).sum::<u64>();
    let sum_f = |g: fn(&Row) -> Option<f64>| rows.iter().filter_map(g).sum::<f64>();
    let points = sum_u(|r| r.points);
    let graded: u64 = (rows.iter())
        .filter(|r| r.survey_points.is_some())
        .filter_map(|r| r.points)
        .sum();
    let lost_of = sum_u(|r| r.lost_of);
    Totals {
        drives: rows.len(),
        duration_s: sum_f(|r| r.duration_s),
        points,
        survey_grade_pct: (graded > 0)
            .then(|| 100.0 * sum_u(|r| r.survey_points) as f64 / graded as f64),
        spans_not_survey: sum_u(|r| r.spans_not_survey),
        flagged_spans: sum_u(|r| r.flagged_spans),
        gnss_rejected: sum_u(|r| r.gnss_rejected),
        lost_pct: (lost_of > 0).then(|| 100.0 * sum_u(|r| r.lost_points) as f64 / lost_of as f64),
        seconds: sum_f(|r| r.seconds),
    }
}

/// The CSV's columns, in order.
const CSV_HEADER: &str = "report,output,capture,duration_s,points,survey_points,survey_grade_pct,spans_not_survey,flagged_spans,gnss_rejected,lost_points,lost_of,lost_pct,seconds,first_pass_s,pipeline_s";

/// A CSV field: quoted where it holds a comma, a quote or a line break.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

fn opt<T: ToString>(v: Option<T>) -> String {
    v.map(|v| v.to_string()).unwrap_or_default()
}

fn csv_line(r: &Row) -> String {
    [
        field(&r.report.to_string_lossy()),
        field(&r.output),
        field(&r.capture),
        opt(r.duration_s.map(|v| format!("{v:.3}"))),
        opt(r.points),
        opt(r.survey_points),
        opt(r.survey_grade_pct.map(|v| format!("{v:.2}"))),
        opt(r.spans_not_survey),
        opt(r.flagged_spans),
        opt(r.gnss_rejected),
        opt(r.lost_points),
        opt(r.lost_of),
        opt(r.lost_pct.map(|v| format!("{v:.3}"))),
        opt(r.seconds.map(|v| format!("{v:.3}"))),
        opt(r.first_pass_s.map(|v| format!("{v:.3}"))),
        opt(r.pipeline_s.map(|v| format!("{v:.3}"))),
    ]
    .join(",")
}

/// Writes the rows (CSV: one line per drive; JSON: rows and totals) to `out`, staged and
/// renamed on success.
fn write(out: &Path, rows: &[Row], totals: &Totals) -> anyhow::Result<()> {
    let ext = out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let json = match ext.as_deref() {
        Some("csv") => false,
        Some("json") => true,
        _ => anyhow::bail!("{}: the output must end in .csv or .json", out.display()),
    };
    let inputs: Vec<&Path> = rows.iter().map(|r| r.report.as_path()).collect();
    let mut tx = lidarfuse::output::Transaction::begin(&[out], &inputs)?;
    lidarfuse::output::fill(&mut tx, out, |w| {
        use std::io::Write;
        if json {
            serde_json::to_writer_pretty(
                &mut *w,
                &serde_json::json!({ "rows": rows, "totals": totals }),
            )?;
            writeln!(w)?;
        } else {
            writeln!(w, "{CSV_HEADER}")?;
            for r in rows {
                writeln!(w, "{}", csv_line(r))?;
            }
        }
        Ok(())
    })?;
    tx.commit()?;
    Ok(())
}

fn print_table(rows: &[Row], t: &Totals) {
    let num = |v: Option<f64>, d: usize| v.map_or("-".to_owned(), |v| format!("{v:.d$}"));
    let int = |v: Option<u64>| v.map_or("-".to_owned(), |v| v.to_string());
    // A drive by its cloud's file name, else its report's.
    let name = |r: &Row| {
        let path = if r.output.is_empty() {
            r.report.clone()
        } else {
            PathBuf::from(&r.output)
        };
        path.file_name()
            .map_or_else(|| path.to_string_lossy(), |n| n.to_string_lossy())
            .into_owned()
    };
    let width = (rows.iter().map(|r| name(r).len()).max().unwrap_or(0)).clamp(5, 40);
    say!(
        "{:<width$}  {:>9}  {:>11}  {:>7}  {:>5}  {:>7}  {:>8}  {:>6}  {:>8}  {:>8}",
        "drive",
        "seconds",
        "points",
        "survey%",
        "spans",
        "flagged",
        "rejected",
        "lost%",
        "pass 1 s",
        "pass 2 s"
    );
    for r in rows {
        say!(
            "{:<width$}  {:>9}  {:>11}  {:>7}  {:>5}  {:>7}  {:>8}  {:>6}  {:>8}  {:>8}",
            name(r),
            num(r.duration_s, 1),
            int(r.points),
            num(r.survey_grade_pct, 1),
            int(r.spans_not_survey),
            int(r.flagged_spans),
            int(r.gnss_rejected),
            num(r.lost_pct, 2),
            num(r.first_pass_s, 1),
            num(r.pipeline_s, 1)
        );
    }
    say!(
        "{:<width$}  {:>9}  {:>11}  {:>7}  {:>5}  {:>7}  {:>8}  {:>6}  {:>8.1} s in all",
        format!("{} drives", t.drives),
        format!("{:.1}", t.duration_s),
        t.points,
        num(t.survey_grade_pct, 1),
        t.spans_not_survey,
        t.flagged_spans,
        t.gnss_rejected,
        num(t.lost_pct, 2),
        t.seconds
    );
}
