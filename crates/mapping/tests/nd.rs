//! The n-joint maps (issue 14 item 4) on the reference arms of fuzzymap-chain's tests
//! (`crates/chain/tests/data`, Pinocchio-verified there; see its README for provenance).

use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_mapping::nd::{
    base_rotation, factorisation_residual, train_nd_maps, BaseRotation, ChainModel, JointBox,
    MapInput, NdBudget, NdElementValue, NdMapConfig, NdMatrix, NdModel, NdTask, NdTrainedMaps,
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

fn ur5_arm3() -> ChainModel<3> {
    let spec = ["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
        .iter()
        .fold(ChainSpec::new("tool0"), |s, j| s.lock(j, 0.0));
    let c = UrdfChain::<f64, 3>::from_str_named(UR5, "ur5_robot.urdf", &spec).expect("UR5 reads");
    ChainModel::new(c.chain, NdTask::Position).expect("square task")
}

fn so100_arm3() -> ChainModel<3> {
    let spec = ["wrist_flex", "wrist_roll", "gripper"]
        .iter()
        .fold(ChainSpec::new("jaw"), |s, j| s.lock(j, 0.0));
    let c = UrdfChain::<f64, 3>::from_str_named(SO100, "so100.urdf", &spec).expect("SO-100 reads");
    ChainModel::new(c.chain, NdTask::Position).expect("square task")
}

/// Deterministic states in [−1.2, 1.2] rad per joint, joint 2 kept away from 0 and ±π
/// (splitmix64).
fn states(n: usize, count: usize) -> Vec<Vec<f64>> {
    let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..count)
        .map(|_| {
            (0..n)
                .map(|k| {
                    if k == 1 {
                        0.4 + 1.2 * next()
                    } else {
                        2.4 * next() - 1.2
                    }
                })
                .collect()
        })
        .collect()
}

#[test]
fn jacobian_and_b_jinv_factor_through_the_first_joint() {
    let cases: [(&str, &dyn NdModel, bool); 3] = [
        ("planar3", &planar3(), false),
        ("ur5_arm3", &ur5_arm3(), true),
        ("so100_arm3", &so100_arm3(), false),
    ];
    for (name, model, gravity_too) in cases {
        for q in states(3, 50) {
            let r = factorisation_residual(model, &q, gravity_too).expect("regular state");
            assert!(r < 1e-12, "{name} at {q:?}: residual {r:e}");
        }
    }
    // The UR5's first axis is z; the SO-100's is tilted by 2.7e-6 rad (its URDF's rpy 1.57079).
    assert_eq!(
        base_rotation(&ur5_arm3()),
        Ok(BaseRotation::AboutZ { sign: 1.0 })
    );
    assert!(matches!(
        base_rotation(&so100_arm3()),
        Ok(BaseRotation::Axis { .. })
    ));
}

#[test]
fn gravity_depends_on_q1_only_when_the_first_axis_is_not_vertical() {
    let so100 = so100_arm3();
    let worst = states(3, 50)
        .iter()
        .map(|q| factorisation_residual(&so100, q, true).expect("regular state"))
        .fold(0.0, f64::max);
    // The tilt of 2.7e-6 rad shows in g: it is not exactly a function of q2, q3.
    assert!(worst > 1e-9 && worst < 1e-4, "{worst:e}");
    // The planar arm has no gravity torque at all (vertical axes).
    let p = planar3();
    assert!(states(3, 10)
        .iter()
        .all(|q| p.exact(q).unwrap().g.iter().all(|g| g.abs() < 1e-12)));
}

fn config(structured: bool) -> NdMapConfig {
    let inputs: Vec<MapInput> = if structured {
        vec![MapInput::Joint(1), MapInput::Joint(2)]
    } else {
        (0..3).map(MapInput::Joint).collect()
    };
    NdMapConfig {
        mfs: vec![3; inputs.len()],
        inputs,
        mf_type: MfType::Gbellmf,
        output_type: OutputType::Linear,
        epochs: 8,
        step_size: 0.01,
        structured,
        gravity: false,
        prune: true,
        joint_sums: false,
        domain: JointBox {
            ranges: vec![[-0.5, 0.5], [0.6, 1.8], [0.3, 1.5]],
            points: vec![4, 6, 6],
        },
        budget: NdBudget::default(),
    }
}

fn trained(structured: bool) -> NdTrainedMaps {
    train_nd_maps(&planar3(), &config(structured), &states(3, 20), &()).expect("trains")
}

#[test]
fn planar3_maps_reproduce_exact_values_within_their_stated_error() {
    let model = planar3();
    let t = trained(true);
    assert_eq!(t.check_points, 3 * 5 * 5);
    let mut checked = 0;
    for q in config(true).domain.check_grid() {
        let e = model.exact(&q).unwrap();
        let m = t.maps.mapped(&q, &e.p).unwrap();
        for (el, stats) in &t.errors {
            let k = el.row * 3 + el.col;
            let (mapped, exact) = match el.matrix {
                NdMatrix::Jt => (m.jt[k], e.jt[(el.row, el.col)]),
                NdMatrix::BJinv => (m.bjinv[k], e.bjinv[(el.row, el.col)]),
                _ => continue,
            };
            assert!(
                (mapped - exact).abs() <= stats.max_abs_error,
                "{el} at {q:?}"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 75 * 18);
    for (el, s) in &t.errors {
        // Within 3 % of each element's range after 8 epochs on a 4 × 6 × 6 grid (the example
        // nd_planar3, 50 epochs on 7 × 9 × 9, gives ≤ 0.25 %).
        assert!(
            s.max_rel_error.is_nan() || s.max_rel_error < 0.03,
            "{el}: {s:?}"
        );
    }
    assert!(
        t.margins.iter().all(|m| m.holds() && m.min_eig > 0.9),
        "{:?}",
        t.margins
    );
    assert_eq!(t.trajectory_margins.len(), 2);
    assert!(t.factorisation_residual.unwrap() < 1e-12);
    let j = t.to_json();
    assert_eq!(j["elements"]["kt_13"]["constant"], 1.0);
    assert_eq!(
        j["elements"]["kt_11"]["inputs"],
        serde_json::json!(["q2", "q3"])
    );
    assert_eq!(
        j["errors"]["jt_13"]["max_rel_error"],
        serde_json::Value::Null
    );
    assert_eq!(j["margins"]["bjinv"]["holds"], true);
    assert_eq!(j["step_cost"]["flops"], t.step_cost.flops);
}

#[test]
fn structure_saves_rules_parameters_and_operations() {
    let (plain, structured) = (trained(false), trained(true));
    // Constants (the ωz row of J is (1, 1, 1); B K⁻¹'s 33 is link 3's constant) cost nothing.
    for t in [&plain, &structured] {
        for (e, m) in t.elements.iter().zip(&t.maps.elements) {
            match m.value {
                NdElementValue::Constant(_) => assert_eq!((e.cost.flops, e.cost.rules), (0, 0)),
                NdElementValue::Map(_) => assert!(e.cost.flops > 0 && e.cost.rules > 0),
            }
        }
        let maps: u64 = t.elements.iter().map(|e| e.cost.flops).sum();
        assert!(
            t.step_cost.flops >= maps,
            "the step adds the inputs and the rotation"
        );
    }
    assert!(structured.step_cost.rules < plain.step_cost.rules);
    assert!(structured.step_cost.params < plain.step_cost.params);
    assert!(structured.step_cost.flops < plain.step_cost.flops);
    let kt: Vec<_> = structured.maps.of(NdMatrix::Kt).collect();
    assert_eq!(
        kt.iter()
            .filter(|m| matches!(m.value, NdElementValue::Constant(_)))
            .count(),
        3
    );
}

#[test]
fn training_is_deterministic() {
    let (a, b) = (trained(true), trained(true));
    // Debug text compares NaN (constant elements' relative errors) as equal and floats exactly.
    assert_eq!(format!("{:?}", a.errors), format!("{:?}", b.errors));
    assert_eq!(a.step_cost, b.step_cost);
    assert_eq!(a.margins, b.margins);
}

#[test]
fn sizes_above_the_budget_are_refused_before_training() {
    let model = planar3();
    let mut c = config(false);
    c.mfs = vec![17, 17, 17];
    assert!(matches!(
        train_nd_maps(&model, &c, &[], &()),
        Err(MappingError::Budget {
            value: 4913,
            limit: 4096,
            ..
        })
    ));
    let mut c = config(false);
    c.domain.points = vec![100, 100, 100];
    assert!(matches!(
        train_nd_maps(&model, &c, &[], &()),
        Err(MappingError::Budget {
            value: 1_000_000,
            ..
        })
    ));
    let mut c = config(false);
    c.inputs[0] = MapInput::Task(3);
    assert!(matches!(
        train_nd_maps(&model, &c, &[], &()),
        Err(MappingError::Config { .. })
    ));
    let mut c = config(true);
    c.inputs[0] = MapInput::Joint(0);
    assert!(matches!(
        train_nd_maps(&model, &c, &[], &()),
        Err(MappingError::Config { .. })
    ));
}

#[test]
fn a_task_chain_is_a_mapping_model_with_the_same_terms() {
    use fuzzymap_manipulator::{TaskChain, TaskKind};
    let cases = [
        (planar3(), TaskKind::Planar),
        (ur5_arm3(), TaskKind::Position),
    ];
    for (model, kind) in cases {
        let tc = TaskChain::<f64, 3, 3>::new(model.chain.clone(), kind).expect("task chain");
        assert_eq!(NdModel::task(&tc), model.task);
        assert_eq!(tc.base_axis(), model.base_axis());
        for q in states(3, 20) {
            let (a, b) = (model.exact(&q).unwrap(), NdModel::exact(&tc, &q).unwrap());
            let close = |x: &[f64], y: &[f64]| {
                x.iter()
                    .zip(y)
                    .all(|(u, v)| (u - v).abs() <= 1e-12 * (1.0 + u.abs()))
            };
            assert!(close(&a.p, &b.p), "{kind:?} p at {q:?}");
            assert!(
                close(a.jt.as_slice(), b.jt.as_slice()),
                "{kind:?} Jᵀ at {q:?}"
            );
            assert!(
                close(a.bjinv.as_slice(), b.bjinv.as_slice()),
                "{kind:?} B J⁻¹ at {q:?}"
            );
            assert!(close(a.g.as_slice(), b.g.as_slice()), "{kind:?} g at {q:?}");
        }
    }
}

/// The full UR5 with the pose task (position and rotation vector; ω rows), 6 joints.
fn ur5_pose() -> fuzzymap_manipulator::TaskChain<f64, 6, 6> {
    let c = UrdfChain::<f64, 6>::from_str_named(UR5, "ur5_robot.urdf", &ChainSpec::new("tool0"))
        .expect("UR5 reads");
    fuzzymap_manipulator::TaskChain::new(c.chain, fuzzymap_manipulator::TaskKind::Pose)
        .expect("square pose task")
}

#[test]
fn the_six_joint_pose_task_factors_through_the_first_joint_too() {
    let model = ur5_pose();
    assert_eq!(NdModel::task(&model), NdTask::Pose);
    for q in states(6, 30) {
        let r = factorisation_residual(&model, &q, true).expect("regular state");
        assert!(r < 1e-12, "at {q:?}: residual {r:e}");
    }
}

#[test]
fn six_joint_structured_maps_train_within_budget_and_are_costed() {
    let model = ur5_pose();
    let config = NdMapConfig {
        inputs: (1..6).map(MapInput::Joint).collect(),
        mfs: vec![2; 5],
        mf_type: MfType::Trimf,
        output_type: OutputType::Constant,
        epochs: 2,
        step_size: 0.01,
        structured: true,
        gravity: true,
        prune: true,
        joint_sums: false,
        domain: JointBox {
            ranges: vec![
                [-0.3, 0.3],
                [-1.6, -1.2],
                [1.0, 1.4],
                [-1.7, -1.3],
                [1.0, 1.4],
                [-0.2, 0.2],
            ],
            points: vec![2, 3, 3, 3, 3, 3],
        },
        budget: NdBudget::default(),
    };
    let t = train_nd_maps(&model, &config, &[], &()).expect("trains");
    assert_eq!(t.elements.len(), 36 + 36 + 6);
    assert!(t.factorisation_residual.unwrap() < 1e-12);
    assert_eq!(t.gravity_q1_residual, Some(0.0));
    // Each trained map has at most 2⁵ = 32 rules; pruning leaves some with fewer inputs.
    assert!(t.elements.iter().all(|e| e.cost.rules <= 32));
    assert!(t.step_cost.flops > 0 && t.margins.len() == 2);
    // The bigger task costs more than the 3-joint one.
    assert!(t.step_cost.params > trained(true).step_cost.params);
    let maps = t
        .maps
        .to_fmt_maps::<f64, 6>()
        .expect("6 × 6 controller maps");
    assert!(maps.rotation.is_some());
    assert!(t.maps.to_fmt_maps::<f64, 3>().is_err());
    // A bigger grid partition is refused before training.
    let mut big = config.clone();
    big.mfs = vec![6; 5];
    assert!(matches!(
        train_nd_maps(&model, &big, &[], &()),
        Err(MappingError::Budget { value: 7776, .. })
    ));
}
