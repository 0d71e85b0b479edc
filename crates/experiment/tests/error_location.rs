//! `ExperimentError::location`: the file, key path, line and column of an error, through the
//! `InFile` and `Context` wrappers (what the Python binding's `ExperimentError` carries).

use fuzzymap_experiment::{parse, ErrorLocation};

fn location_of(text: &str) -> (String, Option<String>, Option<usize>, Option<usize>) {
    let e = parse(text, "x.toml", None).unwrap_err();
    let ErrorLocation {
        file,
        key,
        line,
        column,
    } = e.location();
    (
        file.unwrap_or_default().to_owned(),
        key.map(str::to_owned),
        line,
        column,
    )
}

#[test]
fn a_toml_syntax_error_has_its_line_and_column() {
    let (file, _, line, column) = location_of("[simulation]\nduration_s = = 1\n");
    assert_eq!((file.as_str(), line, column), ("x.toml", Some(2), Some(14)));
}

#[test]
fn an_unknown_key_has_its_key_path_and_line() {
    let (_, key, line, _) = location_of("[arm]\n\nm9 = 1.0\n");
    assert_eq!((key.as_deref(), line), (Some("arm.m9"), Some(3)));
}

#[test]
fn an_invalid_value_has_its_key_and_no_line() {
    let (file, key, line, column) = location_of("[arm]\nm1 = -1.0\n");
    assert_eq!(
        (file.as_str(), key.as_deref(), line, column),
        ("x.toml", Some("arm.m1"), None, None)
    );
}

#[test]
fn a_budget_error_has_its_key() {
    let (_, key, _, _) = location_of("[simulation]\nduration_s = 1e9\n");
    assert!(key.is_some_and(|k| k.contains("duration_s")));
}
