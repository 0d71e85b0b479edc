//! The paper's published numbers, kept as data to print beside ours.

/// The "calculated error" of Tables 3–5 for `setup` and `element`, as printed (the paper does
/// not define it; spec/experiment.md reports max abs and RMS errors instead).
///
/// | Setup | 11 | 12 | 21 | 22 |
/// |---|---|---|---|---|
/// | `jt` (Table 3) | 0.040 | 0.040 | 0.024 | 0.046 |
/// | `bjinv_accurate` (Table 4) | 0.098 | 0.070 | 0.050 | 0.066 |
/// | `bjinv_lowcost` (Table 5) | 0.563 | 0.575 | 0.424 | 0.646 |
pub fn paper_error(setup: &str, element: &str) -> Option<f64> {
    let row = match setup {
        "jt" => [0.040, 0.040, 0.024, 0.046],
        "bjinv_accurate" => [0.098, 0.070, 0.050, 0.066],
        "bjinv_lowcost" => [0.563, 0.575, 0.424, 0.646],
        _ => return None,
    };
    let k = match element {
        "11" => 0,
        "12" => 1,
        "21" => 2,
        "22" => 3,
        _ => return None,
    };
    Some(row[k])
}

/// The paper's table for `setup` (`"Table 3"`, …), if it has one.
pub fn paper_table(setup: &str) -> Option<&'static str> {
    match setup {
        "jt" => Some("Table 3"),
        "bjinv_accurate" => Some("Table 4"),
        "bjinv_lowcost" => Some("Table 5"),
        _ => None,
    }
}
