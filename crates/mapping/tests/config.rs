//! The `[mapping]` table: partial tables keep the paper's values, bad values name their key.

use fuzzymap_mapping::{Algorithm, InputVar, MappingConfig, MfShape, OutputShape};

#[test]
fn empty_table_is_the_paper() {
    let c: MappingConfig = toml::from_str("").unwrap();
    assert_eq!(c, MappingConfig::default());
    assert_eq!(c.jt.inputs, [InputVar::Angle]);
    assert_eq!(c.jt.mfs, [3]);
    assert_eq!(c.jt.mf_type, MfShape::Trimf);
    assert_eq!(c.jt.output_type, OutputShape::Constant);
    assert_eq!(c.bjinv_accurate.mfs, [3, 3]);
    assert_eq!(c.bjinv_accurate.mf_type, MfShape::Gbellmf);
    assert_eq!(c.bjinv_lowcost.element("11").mfs, [3, 2]);
    assert_eq!(c.bjinv_lowcost.element("12").mfs, [2, 2]);
    assert_eq!(c.structured.inputs, [InputVar::Radius]);
}

#[test]
fn partial_tables_change_one_key() {
    let c: MappingConfig = toml::from_str(
        "[jt]\nalgorithm = \"editor\"\nepochs = 7\n[domain]\ntrain_points = [5, 4]\n\
         [bjinv_lowcost.elements.22]\nmfs = [3, 3]\n",
    )
    .unwrap();
    assert_eq!(c.jt.algorithm, Algorithm::Editor);
    assert_eq!(c.jt.epochs, 7);
    assert_eq!(c.jt.mfs, [3]);
    assert_eq!(c.domain.train_points, [5, 4]);
    assert_eq!(c.domain.eval_points, [91, 51]);
    // An `elements` table replaces the default overrides.
    assert_eq!(c.bjinv_lowcost.element("22").mfs, [3, 3]);
    assert_eq!(c.bjinv_lowcost.element("11").mfs, [2, 2]);
}

fn err(text: &str) -> String {
    toml::from_str::<MappingConfig>(text)
        .unwrap_err()
        .to_string()
}

#[test]
fn bad_values_name_their_key() {
    assert!(err("[jt]\nmfs = [3, 3]\n").contains("jt.elements.11.mfs"));
    assert!(err("[jt]\nmfs = [1]\n").contains("mfs"));
    assert!(err("[structured]\ninputs = [\"angle\"]\n").contains("structured.inputs"));
    assert!(err("[jt_2d]\ninputs = [\"radius\", \"angle\"]\n").contains("jt_2d.inputs"));
    assert!(err("[jt]\nepochs = 0\n").contains("jt.epochs"));
    assert!(err("[jt]\nstep_size = -1.0\n").contains("jt.step_size"));
    assert!(err("[jt.elements.13]\nmfs = [3]\n").contains("jt.elements"));
    assert!(err("[domain]\nradius_min_m = 0.6\n").contains("domain.radius"));
    assert!(err("[domain]\neval_points = [1, 5]\n").contains("domain.eval_points"));
    assert!(err("[jt]\nmf_type = \"bell\"\n").contains("unknown variant"));
    assert!(err("[jt]\nepoch = 3\n").contains("unknown field"));
    assert!(err("[other]\n").contains("unknown field"));
}

#[test]
fn the_experiment_file_holds_the_defaults() {
    // experiments/paper.toml is the repository's own file (embedded in the binary).
    let text = include_str!("../../../experiments/paper.toml");
    let table: toml::Table = toml::from_str(text).unwrap();
    let c: MappingConfig = table["mapping"].clone().try_into().unwrap();
    assert_eq!(c, MappingConfig::default());
}
