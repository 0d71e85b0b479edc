//! The `[mapping]` table (moved from fuzzymap-mapping with the TOML side of the schema):
//! partial tables keep the paper's values, bad values name their key.

use fuzzymap_experiment::parse;
use fuzzymap_mapping::{Algorithm, ElementId, InputVar, MappingConfig, MfType, OutputType};

fn mapping(text: &str) -> MappingConfig {
    parse(text, "m.toml", None).unwrap().mapping
}

fn err(text: &str) -> String {
    parse(text, "m.toml", None).unwrap_err().to_string()
}

#[test]
fn empty_table_is_the_paper() {
    let c = mapping("[mapping]\n");
    assert_eq!(c, MappingConfig::default());
    assert_eq!(c.jt.inputs, [InputVar::Angle]);
    assert_eq!(c.jt.mfs, [3]);
    assert_eq!(c.jt.mf_type, MfType::Trimf);
    assert_eq!(c.jt.output_type, OutputType::Constant);
    assert_eq!(c.bjinv_accurate.mfs, [3, 3]);
    assert_eq!(c.bjinv_accurate.mf_type, MfType::Gbellmf);
    assert_eq!(c.bjinv_lowcost.element(ElementId::MATRIX[0]).mfs, [3, 2]);
    assert_eq!(c.bjinv_lowcost.element(ElementId::MATRIX[1]).mfs, [2, 2]);
    assert_eq!(c.structured.inputs, [InputVar::Radius]);
}

#[test]
fn partial_tables_change_one_key() {
    let c = mapping(
        "[mapping.jt]\nalgorithm = \"editor\"\nepochs = 7\n[mapping.domain]\ntrain_points = [7, 4]\n\
         [mapping.bjinv_lowcost.elements.22]\nmfs = [2, 2]\n",
    );
    assert_eq!(c.jt.algorithm, Algorithm::Editor);
    assert_eq!(c.jt.epochs, 7);
    assert_eq!(c.jt.mfs, [3]);
    assert_eq!(c.domain.train_points, [7, 4]);
    assert_eq!(c.domain.eval_points, [91, 51]);
    // An `elements` table replaces the default overrides.
    assert_eq!(c.bjinv_lowcost.element(ElementId::MATRIX[3]).mfs, [2, 2]);
    assert_eq!(c.bjinv_lowcost.element(ElementId::MATRIX[0]).mfs, [2, 2]);
}

#[test]
fn bad_values_name_their_key() {
    for (text, key) in [
        ("[mapping.jt]\nmfs = [3, 3]\n", "mapping.jt.elements.11.mfs"),
        ("[mapping.jt]\nmfs = [1]\n", "mapping.jt.elements.11.mfs"),
        (
            "[mapping.structured]\ninputs = [\"angle\"]\n",
            "mapping.structured.inputs",
        ),
        (
            "[mapping.jt_2d]\ninputs = [\"radius\", \"angle\"]\n",
            "mapping.jt_2d.inputs",
        ),
        ("[mapping.jt]\nepochs = 0\n", "mapping.jt.epochs"),
        ("[mapping.jt]\nstep_size = -1.0\n", "mapping.jt.step_size"),
        (
            "[mapping.jt.elements.13]\nmfs = [3]\n",
            "mapping.jt.elements",
        ),
        (
            "[mapping.domain]\nradius_min_m = 0.6\n",
            "mapping.domain.radius",
        ),
        (
            "[mapping.domain]\neval_points = [1, 5]\n",
            "mapping.domain.eval_points",
        ),
        ("[mapping.jt]\nmf_type = \"bell\"\n", "unknown variant"),
        ("[mapping.jt]\nepoch = 3\n", "unknown field"),
        ("[mapping.other]\n", "unknown field"),
    ] {
        let e = err(text);
        assert!(
            e.contains(key) && e.starts_with("m.toml: "),
            "{text:?}: {e}"
        );
    }
}

#[test]
fn the_experiment_file_holds_the_defaults() {
    // experiments/paper.toml is the repository's own file (embedded in the binary).
    let c = fuzzymap_experiment::load(None).unwrap().mapping;
    assert_eq!(c, MappingConfig::default());
    assert!(fuzzymap_experiment::PAPER_TOML.contains("[mapping.jt]"));
}
