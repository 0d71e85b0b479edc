//! Renders the report of synthetic data into a directory (default `target/synthetic-report`):
//! `report.html`, `report.md` and one `figN-K.svg` per panel, to look at the figures.
//!
//! `cargo run -p fuzzymap-report --example synthetic_report -- /tmp/report`

#[path = "../tests/synthetic/mod.rs"]
#[allow(unreachable_pub, dead_code)]
mod synthetic;

use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "target/synthetic-report".into()),
    );
    std::fs::create_dir_all(&dir)?;
    let r = fuzzymap_report::render(&synthetic::data())?;
    std::fs::write(dir.join("report.html"), &r.html)?;
    std::fs::write(dir.join("report.md"), &r.markdown)?;
    for f in &r.figures {
        for (k, svg) in f.svgs.iter().enumerate() {
            std::fs::write(dir.join(format!("{}-{k}.svg", f.id)), svg)?;
        }
    }
    println!(
        "{} ({} bytes)",
        dir.join("report.html").display(),
        r.html.len()
    );
    Ok(())
}
