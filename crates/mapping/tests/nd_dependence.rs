//! Per-element dependence on the planar 3-link arm (issue 14 item 4), where it is known in
//! closed form, and the input rules of structured maps on the UR5 and the SO-100 (arms of
//! `crates/chain/tests/data`, Pinocchio-verified there; see its README for provenance).
//!
//! planar3: l1 = l2 = 0.25 m, l3 = 0.16 m, all axes z, task (x, y, φ). With s12 = sin(q1 + q2)
//! and so on,
//!
//! ```text
//! J = | −(l1 s1 + l2 s12 + l3 s123)  −(l2 s12 + l3 s123)  −l3 s123 |
//!     |   l1 c1 + l2 c12 + l3 c123     l2 c12 + l3 c123     l3 c123 |
//!     |   1                            1                    1       |
//! ```
//!
//! so in Jᵀ (jt_ij = J_ji): jt_i3 = 1 (constant); jt_11, jt_12 see q1, q2, q3 apart; jt_21,
//! jt_22 see q1 + q2 and q3 (f(q1 + q2, q1 + q2 + q3)); jt_31, jt_32 see only q1 + q2 + q3.
//! B(q) depends on q2, q3 and B J⁻¹ = B K⁻¹ S(q1)ᵀ, whose φ column S leaves alone: bjinv_13
//! and bjinv_23 do not see q1. Row 3 of B J⁻¹ is joint 3's torque for a task acceleration
//! at rest; link 3 is rigid with the tool, so its motion, and that torque, depend only on the
//! task acceleration and link 3's heading q1 + q2 + q3: bjinv_31, bjinv_32 see only that sum,
//! and bjinv_33 (unit φ̈, tool point at rest) is link 3's inertia about the tool point, a
//! constant. Structured (q1 = 0): kt_i3 = 1; kt_11, kt_12, kt_21, kt_22 see q2, q3 apart;
//! kt_31 = −l3 sin(q2 + q3) and kt_32 = l3 cos(q2 + q3) see only q2 + q3, as do bk_31, bk_32;
//! bk_33 is constant; rows 1 and 2 of B K⁻¹ see q2, q3.

use std::collections::BTreeMap;

use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_mapping::nd::{
    train_nd_maps, ChainModel, JointBox, MapInput, NdBudget, NdElementValue, NdMapConfig, NdModel,
    NdTask, NdTrainedMaps,
};
use fuzzymap_mapping::{MappingError, MfType, OutputType};

const PLANAR3: &str = include_str!("../../chain/tests/data/planar3.urdf");
const UR5: &str = include_str!("../../chain/tests/data/ur5_robot.urdf");
const SO100: &str = include_str!("../../chain/tests/data/so100.urdf");

fn planar3() -> ChainModel<3> {
    let c = UrdfChain::<f64, 3>::from_str_named(PLANAR3, "planar3.urdf", &ChainSpec::new("tool"))
        .expect("planar3 reads");
    ChainModel::new(c.chain, NdTask::Planar).expect("square task")
}

fn locked(urdf: &str, name: &str, tool: &str, joints: [&str; 3]) -> ChainModel<3> {
    let spec = joints
        .iter()
        .fold(ChainSpec::new(tool), |s, j| s.lock(j, 0.0));
    let c = UrdfChain::<f64, 3>::from_str_named(urdf, name, &spec).expect("reads");
    ChainModel::new(c.chain, NdTask::Position).expect("square task")
}

fn config(inputs: Vec<MapInput>, structured: bool) -> NdMapConfig {
    NdMapConfig {
        mfs: vec![3; inputs.len()],
        inputs,
        mf_type: MfType::Trimf,
        output_type: OutputType::Linear,
        epochs: 5,
        step_size: 0.01,
        structured,
        gravity: false,
        prune: true,
        joint_sums: true,
        domain: JointBox {
            ranges: vec![[-0.4, 0.4], [0.6, 1.6], [0.4, 1.4]],
            points: vec![4, 6, 6],
        },
        budget: NdBudget::default(),
    }
}

/// Element name → its map's inputs ("const" for a constant).
fn inputs_of(t: &NdTrainedMaps) -> BTreeMap<String, String> {
    t.elements
        .iter()
        .zip(&t.maps.elements)
        .map(|(e, m)| {
            let v = match m.value {
                NdElementValue::Constant(_) => "const".to_string(),
                NdElementValue::Map(_) => e.inputs.join(","),
            };
            (e.element.to_string(), v)
        })
        .collect()
}

fn expect(t: &NdTrainedMaps, want: &[(&str, &str)]) {
    let got = inputs_of(t);
    for (element, inputs) in want {
        assert_eq!(
            got.get(*element).map(String::as_str),
            Some(*inputs),
            "{element}"
        );
    }
}

#[test]
fn planar3_structured_elements_depend_on_what_the_closed_form_says() {
    let joints = vec![MapInput::Joint(1), MapInput::Joint(2)];
    let t = train_nd_maps(&planar3(), &config(joints, true), &[], &()).expect("trains");
    let both = "q2,q3";
    expect(
        &t,
        &[
            ("kt_11", both),
            ("kt_12", both),
            ("kt_13", "const"),
            ("kt_21", both),
            ("kt_22", both),
            ("kt_23", "const"),
            ("kt_31", "q2+q3"),
            ("kt_32", "q2+q3"),
            ("kt_33", "const"),
        ],
    );
    for r in 1..=2 {
        for c in 1..=3 {
            expect(&t, &[(&format!("bk_{r}{c}"), both)]);
        }
    }
    expect(
        &t,
        &[("bk_31", "q2+q3"), ("bk_32", "q2+q3"), ("bk_33", "const")],
    );
    // The constants of Kᵀ are the φ row's ones.
    for m in &t.maps.elements {
        if let (NdElementValue::Constant(v), "kt") = (&m.value, m.element.matrix.as_str()) {
            assert!((v - 1.0).abs() < 1e-12, "{}: {v}", m.element);
        }
    }
    let (s, u) = (&t.step_cost, &t.unreduced_step_cost);
    assert!(
        s.rules < u.rules && s.params < u.params && s.flops < u.flops,
        "{s:?} {u:?}"
    );
    // Kᵀ: 4 maps of q2, q3 (9 rules), 2 of q2 + q3 (3 rules), 3 constants; B K⁻¹: 6 of q2, q3,
    // 2 of q2 + q3, 1 constant; against 18 maps of 9 rules.
    assert_eq!((s.rules, u.rules), (10 * 9 + 4 * 3, 18 * 9));
}

#[test]
fn planar3_plain_elements_depend_on_what_the_closed_form_says() {
    let joints = (0..3).map(MapInput::Joint).collect();
    let t = train_nd_maps(&planar3(), &config(joints, false), &[], &()).expect("trains");
    let all = "q1,q2,q3";
    expect(
        &t,
        &[
            ("jt_11", all),
            ("jt_12", all),
            ("jt_13", "const"),
            ("jt_21", "q1+q2,q3"),
            ("jt_22", "q1+q2,q3"),
            ("jt_23", "const"),
            ("jt_31", "q1+q2+q3"),
            ("jt_32", "q1+q2+q3"),
            ("jt_33", "const"),
            ("bjinv_13", "q2,q3"),
            ("bjinv_23", "q2,q3"),
            ("bjinv_31", "q1+q2+q3"),
            ("bjinv_32", "q1+q2+q3"),
            ("bjinv_33", "const"),
            ("bjinv_11", all),
            ("bjinv_22", all),
        ],
    );
}

#[test]
fn fewer_input_maps_evaluate_to_the_model_within_their_reported_error() {
    let model = planar3();
    let joints = vec![MapInput::Joint(1), MapInput::Joint(2)];
    let c = config(joints, true);
    let t = train_nd_maps(&model, &c, &[], &()).expect("trains");
    let n = 3;
    for q in c.domain.check_grid() {
        let e = model.exact(&q).expect("regular");
        let m = t.maps.mapped(&q, &e.p).expect("evaluates");
        for (el, stats) in &t.errors {
            let k = el.row * n + el.col;
            let mapped = match el.matrix {
                fuzzymap_mapping::nd::NdMatrix::Jt => m.jt[k],
                _ => m.bjinv[k],
            };
            let err = (mapped - el.of(&e)).abs();
            assert!(err <= stats.max_abs_error + 1e-12, "{el} at {q:?}: {err:e}");
        }
    }
    // The one-input maps of sin and cos of q2 + q3 are good to a few per cent of their range.
    for name in ["jt_31", "jt_32"] {
        let (_, s) = t
            .errors
            .iter()
            .find(|(e, _)| e.to_string() == name)
            .expect("element");
        assert!(s.max_rel_error < 0.05, "{name}: {:e}", s.max_rel_error);
    }
}

#[test]
fn structured_maps_take_only_inputs_that_do_not_turn_with_joint_1() {
    let ur5 = locked(
        UR5,
        "ur5_robot.urdf",
        "tool0",
        ["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"],
    );
    let mut c = config(vec![MapInput::Joint(1), MapInput::Task(2)], true);
    c.domain = JointBox {
        ranges: vec![[-0.3, 0.3], [-1.6, -1.0], [1.0, 1.6]],
        points: vec![3, 7, 7],
    };
    c.epochs = 1;
    // z and rho do not turn with the UR5's vertical first axis through the base origin.
    train_nd_maps(&ur5, &c, &[], &()).expect("z is invariant");
    c.inputs = vec![MapInput::Radius, MapInput::Task(2)];
    train_nd_maps(&ur5, &c, &[], &()).expect("rho is invariant");
    // x turns with joint 1.
    c.inputs = vec![MapInput::Joint(1), MapInput::Task(0)];
    assert!(matches!(
        train_nd_maps(&ur5, &c, &[], &()),
        Err(MappingError::Config { ref key, .. }) if key == "inputs"
    ));
    // theta and q1 are refused before training.
    for i in [MapInput::Angle, MapInput::Joint(0)] {
        c.inputs = vec![MapInput::Joint(1), i];
        assert!(c.validate(3).is_err(), "{i:?}");
    }
    // The SO-100's first axis is tilted by 2.7e-6 rad: its z turns with q1.
    let so100 = locked(
        SO100,
        "so100.urdf",
        "jaw",
        ["wrist_flex", "wrist_roll", "gripper"],
    );
    c.inputs = vec![MapInput::Joint(1), MapInput::Task(2)];
    c.domain.ranges = vec![[-0.3, 0.3], [-1.0, -0.4], [0.6, 1.2]];
    assert!(matches!(
        train_nd_maps(&so100, &c, &[], &()),
        Err(MappingError::Structure { .. })
    ));
}
