//! Evaluates a MATLAB `.fis` Sugeno system at one input vector, like MATLAB's
//! `evalfis(fis, [x1 x2 …])`.
//!
//! `cargo run -p fuzzymap-fis --example evalfis -- MODEL.fis x1 x2 …`

use fuzzymap_fis::{read_fis_file, Evaluator, NoFirePolicy};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: evalfis MODEL.fis x1 x2 …")?;
    let inputs = args
        .map(|a| a.parse::<f64>())
        .collect::<Result<Vec<_>, _>>()?;

    let (fis, warnings) = read_fis_file(&path)?;
    for w in &warnings {
        eprintln!("warning: {path}: {w}");
    }
    let evaluator = Evaluator::new(fis)?;
    let mut outputs = vec![0.0; evaluator.num_outputs()];
    let firing = evaluator.evaluate(&inputs, &mut outputs, NoFirePolicy::Midpoint)?;
    if !firing.fired {
        eprintln!("warning: no rule fired; outputs are the midpoints of the output ranges");
    }
    let text: Vec<String> = outputs.iter().map(|y| format!("{y}")).collect();
    println!("{}  ({} path)", text.join(", "), evaluator.path());
    Ok(())
}
